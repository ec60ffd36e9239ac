#include "integrate/integrator.hpp"

#include "core/parallel_range.hpp"

namespace granpipe {

void Integrator::predict(Particles& p) const {
    parallel_range(p.n_grains, [&](std::size_t b, std::size_t e) { predict_range(p, b, e); });
}

void Integrator::correct(Particles& p) const {
    parallel_range(p.n_grains, [&](std::size_t b, std::size_t e) { correct_range(p, b, e); });
}

void Integrator::correct_and_predict(Particles& p) const {
    parallel_range(p.n_grains,
                   [&](std::size_t b, std::size_t e) { correct_and_predict_range(p, b, e); });
}

}  // namespace granpipe
