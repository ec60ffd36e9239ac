#include "integrate/integrator.hpp"

#include <vector>

#include "core/parallel_range.hpp"

namespace granpipe {

void Integrator::predict(Particles& p) const {
    parallel_range(p.n_grains, [&](std::size_t b, std::size_t e) { predict_range(p, b, e); });
}

void Integrator::correct(Particles& p) const {
    parallel_range(p.n_grains, [&](std::size_t b, std::size_t e) {
        thread_local std::vector<double> next_x, next_y;  // capacity kept between calls
        next_x.resize(e - b);
        next_y.resize(e - b);
        correct_range(p, b, e, next_x.data(), next_y.data());
    });
}

}  // namespace granpipe
