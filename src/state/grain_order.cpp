#include "state/grain_order.hpp"

#include <algorithm>
#include <type_traits>

#include "core/parallel_range.hpp"

namespace granpipe {

namespace {

/// The positions k with order[k] != k, in increasing order. A slab sort between two
/// rebuilds moves a few grains across slab edges: order is the identity but for short
/// runs behind each of them (0.2-0.5 % of the positions in the bench's pipes).
void moved_positions(std::span<const std::uint32_t> order, std::vector<std::uint32_t>& moved) {
    moved.clear();
    for (std::size_t k = 0; k < order.size(); ++k) {
        if (order[k] != k) moved.push_back(static_cast<std::uint32_t>(k));
    }
}

/// a[k] = a[order[k]] at the moved positions (the others keep their entry): every entry
/// gathered before any is written, each element on its own, so the result is the same on
/// any number of threads.
template <typename T>
void permute(std::vector<T>& a, std::span<const std::uint32_t> order,
             std::span<const std::uint32_t> moved, std::vector<T>& scratch) {
    const std::size_t n = moved.size();
    scratch.resize(n);
    parallel_range(n, [&](std::size_t b, std::size_t e) {
        for (std::size_t m = b; m < e; ++m) scratch[m] = a[order[moved[m]]];
    });
    parallel_range(n, [&](std::size_t b, std::size_t e) {
        for (std::size_t m = b; m < e; ++m) a[moved[m]] = scratch[m];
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
    std::vector<std::uint32_t> moved;
    moved_positions(order, moved);
    permute(a, order, moved, scratch);
}

void reorder_grains(Particles& p, std::span<const std::uint32_t> order, ReorderScratch& scratch) {
    moved_positions(order, scratch.moved);
    const std::span<const std::uint32_t> moved = scratch.moved;
    auto move = [&](auto& a) {
        using T = typename std::decay_t<decltype(a)>::value_type;
        if constexpr (std::is_same_v<T, double>) {
            permute(a, order, moved, scratch.real);
        } else if constexpr (std::is_same_v<T, std::uint32_t>) {
            permute(a, order, moved, scratch.u32);
        } else {
            permute(a, order, moved, scratch.i64);
        }
    };
    p.for_each_particle_array(move);
    p.for_each_grain_array(move);
}

}  // namespace granpipe
