#include "state/grain_order.hpp"

#include <algorithm>
#include <type_traits>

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
    auto move = [&](auto& a) {
        using T = typename std::decay_t<decltype(a)>::value_type;
        if constexpr (std::is_same_v<T, double>) {
            permute(a, order, scratch.real);
        } else if constexpr (std::is_same_v<T, std::uint32_t>) {
            permute(a, order, scratch.u32);
        } else {
            permute(a, order, scratch.i64);
        }
    };
    p.for_each_particle_array(move);
    p.for_each_grain_array(move);
}

}  // namespace granpipe
