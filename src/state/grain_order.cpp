#include "state/grain_order.hpp"

#include <algorithm>
#include <type_traits>

#include "core/parallel_range.hpp"

namespace granpipe {

namespace {

template <typename T>
void permute(std::vector<T>& a, std::span<const std::uint32_t> order, std::vector<T>& scratch) {
    const std::size_t n = order.size();
    scratch.resize(n);
    // Element-wise: the same result on any number of threads.
    parallel_range(n, [&](std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k) scratch[k] = a[order[k]];
    });
    parallel_range(n, [&](std::size_t b, std::size_t e) {
        std::copy(scratch.begin() + static_cast<std::ptrdiff_t>(b),
                  scratch.begin() + static_cast<std::ptrdiff_t>(e),
                  a.begin() + static_cast<std::ptrdiff_t>(b));
    });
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
