#include "neighbor/slab_partition.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace granpipe {

std::size_t slab_count(std::size_t n_grains, double length_m, double reach_m,
                       std::size_t grains_per_slab) {
    const std::size_t by_grains = grains_per_slab == 0 ? 1 : n_grains / grains_per_slab;
    // In floating point: a pipe of 1e25 reaches (or a NaN) must not overflow the count.
    const double by_width = std::floor(length_m / reach_m);
    const std::size_t s = by_width >= static_cast<double>(by_grains)
                              ? by_grains
                              : (by_width >= 1.0 ? static_cast<std::size_t>(by_width) : 0);
    return s < 2 ? 1 : s;
}

namespace {

/// Sort key of a grain: 2 * slab, + 1 unless it is a front grain.
inline std::uint32_t slab_key(double x, std::size_t slabs, double width_m, double reach_m) {
    const std::size_t s = slab_of(x, width_m, slabs);
    const bool front = x - static_cast<double>(s) * width_m < reach_m;
    return static_cast<std::uint32_t>(2 * s + (front ? 0 : 1));
}

}  // namespace

bool slab_sort_order(std::span<const double> x, std::size_t n, std::size_t slabs, double width_m,
                     double reach_m, std::vector<std::uint32_t>& order,
                     std::vector<std::uint32_t>& key_start, CountingSort& sort) {
    order.clear();
    const auto all = static_cast<std::uint32_t>(n);
    if (slabs < 2) {
        key_start.assign({0, all, all});
        return false;
    }
    // Counting sort over the 2 S keys (stable: increasing index within a key).
    const bool sorted = sort.count(
        n, 2 * slabs, [&](std::size_t i) { return slab_key(x[i], slabs, width_m, reach_m); });
    key_start.assign(sort.start().begin(), sort.start().end());
    if (sorted) return false;
    order.resize(n);
    sort.place(order, [](std::size_t i) { return static_cast<std::uint32_t>(i); });
    return true;
}

void build_slab_ranges(SlabPartition& sp, std::span<const std::uint32_t> key_start,
                       std::size_t n_grains, double width_m, const PairList& grain_pairs,
                       const PairList& wall_pairs) {
    const std::size_t slabs = (key_start.size() - 1) / 2;
    if (key_start.size() != 2 * slabs + 1 || key_start.back() != n_grains) {
        throw std::logic_error("slab ranges: key_start does not describe these grains");
    }
    sp.width_m = width_m;
    sp.grain_begin.resize(slabs + 1);
    sp.front_end.resize(slabs);
    for (std::size_t s = 0; s < slabs; ++s) {
        sp.grain_begin[s] = key_start[2 * s];
        sp.front_end[s] = key_start[2 * s + 1];
    }
    sp.grain_begin[slabs] = static_cast<std::uint32_t>(n_grains);

    auto first_pair_of = [](const PairList& list, std::uint32_t grain) {
        return static_cast<std::uint32_t>(std::lower_bound(list.i.begin(), list.i.end(), grain) -
                                          list.i.begin());
    };
    sp.pair_begin.assign(slabs + 1, 0);
    sp.wall_pair_begin.assign(slabs + 1, 0);
    for (std::size_t s = 0; s < slabs; ++s) {
        sp.pair_begin[s] = first_pair_of(grain_pairs, sp.grain_begin[s]);
        sp.wall_pair_begin[s] = first_pair_of(wall_pairs, sp.grain_begin[s]);
    }
    sp.pair_begin[slabs] = static_cast<std::uint32_t>(grain_pairs.size());
    sp.wall_pair_begin[slabs] = static_cast<std::uint32_t>(wall_pairs.size());

    sp.cross_begin.assign(slabs + 1, 0);
    for (std::size_t s = 1; s < slabs; ++s) {
        sp.cross_begin[s + 1] = sp.cross_begin[s] + (sp.front_end[s] - sp.grain_begin[s]);
    }
    // The invariant the force sum relies on.
    for (std::size_t s = 0; s < slabs; ++s) {
        const std::uint32_t own_end = sp.grain_begin[s + 1];
        const std::uint32_t next_front = s + 1 < slabs ? sp.front_end[s + 1] : own_end;
        for (std::uint32_t k = sp.pair_begin[s]; k < sp.pair_begin[s + 1]; ++k) {
            const std::uint32_t j = grain_pairs.j[k];
            // Ghost partners (images across the seam) belong to the last slab only: it
            // alone sums into the ghosts' entries.
            const bool ghost = j >= n_grains;
            const bool ok = ghost ? s + 1 == slabs : (j < own_end || j < next_front);
            if (!ok || grain_pairs.i[k] < sp.grain_begin[s]) {
                throw std::logic_error(
                    "slab ranges: a pair reaches beyond the next slab's front, or a ghost "
                    "pairs with a slab other than the last");
            }
        }
    }
}

std::size_t slab_nearest_grain(const SlabPartition& sp, std::uint64_t target) {
    const std::size_t slabs = sp.count();
    const auto it = std::lower_bound(sp.grain_begin.begin(), sp.grain_begin.end() - 1, target);
    auto s = static_cast<std::size_t>(it - sp.grain_begin.begin());
    if (s > 0 && (s == slabs || target - sp.grain_begin[s - 1] < sp.grain_begin[s] - target)) --s;
    return s;
}

std::size_t first_slab_of_share(const SlabPartition& sp, std::size_t t, std::size_t shares) {
    const std::size_t slabs = sp.count();
    if (t >= shares) return slabs;
    return slab_nearest_grain(sp, static_cast<std::uint64_t>(sp.grain_begin[slabs]) * t / shares);
}

}  // namespace granpipe
