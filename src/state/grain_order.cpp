#include "state/grain_order.hpp"

#include <algorithm>

namespace granpipe {

namespace {

template <typename T>
void permute(std::vector<T>& a, std::span<const std::uint32_t> order, std::vector<T>& scratch) {
    const std::size_t n = order.size();
    scratch.resize(n);
    for (std::size_t k = 0; k < n; ++k) scratch[k] = a[order[k]];
    std::copy(scratch.begin(), scratch.end(), a.begin());
}

}  // namespace

std::vector<std::size_t> grain_index_by_id(const Particles& p) {
    std::vector<std::size_t> at(p.n_grains, 0);
    for (std::size_t k = 0; k < p.n_grains; ++k) at[p.id[k]] = k;
    return at;
}

void reorder_array(std::vector<double>& a, std::span<const std::uint32_t> order,
                   std::vector<double>& scratch) {
    permute(a, order, scratch);
}

void reorder_grains(Particles& p, std::span<const std::uint32_t> order, ReorderScratch& scratch) {
    for (std::vector<double>* a :
         {&p.x,      &p.y,    &p.vx,    &p.vy,    &p.omega,  &p.fx,       &p.fy,         &p.torque,
          &p.radius, &p.mass, &p.ax,    &p.ay,    &p.x3,     &p.y3,       &p.x4,         &p.y4,
          &p.x5,     &p.y5,   &p.angle, &p.alpha, &p.angle3, &p.inv_mass, &p.inv_inertia}) {
        permute(*a, order, scratch.real);
    }
    permute(p.id, order, scratch.u32);
    permute(p.image, order, scratch.i64);
}

}  // namespace granpipe
