// Slabs along the pipe axis: the unit of work of the parallel force sum, and the shape an
// MPI domain decomposition along the axis will take.
//
// The periodic length L is cut into S slabs of equal width w = L / S >= reach (the largest
// listed pair distance), so a listed pair joins grains of the same slab or of neighbouring
// slabs only. At every list rebuild the owned grains are sorted (stably) so that each slab
// is one contiguous index range, its "front" grains first: those within reach of the
// slab's lower edge, the only ones a pair of the slab below can touch.
//
// With the pair lists grouped by increasing i and j > i, every pair then belongs to the
// slab of its grain i, and its partner j lies in the same slab, in the next slab (a front
// grain), or is a ghost image across the seam (only the last slab has those). Forces are
// summed slab by slab: a slab writes its own grains directly, and the contributions of its
// pairs to front grains of the next slab into separate cross slots, added at the end.
// Because S depends only on the system (never on the thread count), and each grain's sum
// is "own contributions in pair order, then cross contributions in pair order", the bits
// are the same however the slabs are shared among threads (engine/force_field.cpp).
//
// A system of fewer than 2 * grains_per_slab grains is a single slab: nothing is sorted and
// the sum order is exactly the plain serial loop's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "neighbor/counting_sort.hpp"
#include "neighbor/pair_list.hpp"

namespace granpipe {

/// Grains per slab the partition aims at (about 1,000: a slab's motion history is some
/// 130 kB, so that the slabs a wavefront block keeps in flight stay within a core's L2
/// and L3 share (engine/wavefront.hpp); 2,048 was 5-30 % slower at 6e5 grains).
inline constexpr std::size_t kGrainsPerSlab = 1024;

struct SlabPartition {
    double width_m = 0.0;
    std::vector<std::uint32_t> grain_begin;      ///< S + 1: slab s holds grains [b[s], b[s+1])
    std::vector<std::uint32_t> front_end;        ///< S: front grains of s are [b[s], front_end[s])
    std::vector<std::uint32_t> pair_begin;       ///< S + 1: grain pairs of slab s
    std::vector<std::uint32_t> wall_pair_begin;  ///< S + 1: wall pairs (ghosts' in the last)
    std::vector<std::uint32_t> cross_begin;      ///< S + 1: cross slots of s's front grains

    std::size_t count() const { return grain_begin.empty() ? 0 : grain_begin.size() - 1; }
    std::size_t cross_size() const { return cross_begin.empty() ? 0 : cross_begin.back(); }
    /// Cross slot of front grain j of slab s: j + cross_shift(s).
    std::ptrdiff_t cross_shift(std::size_t s) const {
        return static_cast<std::ptrdiff_t>(cross_begin[s]) -
               static_cast<std::ptrdiff_t>(grain_begin[s]);
    }
};

/// The slab whose first grain is nearest to grain index `target` (0 <= target <= the number
/// of grains); never count(), so a share that starts there is not empty unless the slabs
/// run out.
std::size_t slab_nearest_grain(const SlabPartition& sp, std::uint64_t target);

/// The first slab of share t of `shares` (t = shares gives count()): the slabs shared out
/// in contiguous runs by their number of grains, each run cut at the slab boundary nearest
/// to an equal share. A run may be empty when there are more shares than slabs.
std::size_t first_slab_of_share(const SlabPartition& sp, std::size_t t, std::size_t shares);

/// Number of slabs for n_grains grains in a periodic length L: about n / grains_per_slab,
/// at least 1, at most L / reach (a slab must be at least `reach` wide), and 1 when fewer
/// than two slabs of grains_per_slab would result.
std::size_t slab_count(std::size_t n_grains, double length_m, double reach_m,
                       std::size_t grains_per_slab);

/// The slab of a position x in [0, L + overhang): past L, the last
/// (neighbor/neighbor_list.hpp).
inline std::size_t slab_of(double x, double width_m, std::size_t slabs) {
    const auto s = static_cast<std::size_t>(x / width_m);
    return s < slabs ? s : slabs - 1;
}

/// The stable order of the grains [0, n) by (slab, front before the rest): order[k] is the
/// index of the grain that belongs at k. Returns false when that order is the identity
/// (order is then left empty). key_start receives where each key's grains lie once
/// sorted: key_start[2 s] is the first grain of slab s, key_start[2 s + 1] the first that
/// is not a front grain, key_start[2 S] = n (for one slab: {0, n, n}, all front).
bool slab_sort_order(std::span<const double> x, std::size_t n, std::size_t slabs, double width_m,
                     double reach_m, std::vector<std::uint32_t>& order,
                     std::vector<std::uint32_t>& key_start, CountingSort& sort);

/// The ranges of `sp` from the key_start of slab_sort_order (grains sorted) and the pair
/// lists built for them (n_grains owned grains). Checks that every pair joins a slab to
/// itself, to a front grain of the next slab, or (last slab only) to a ghost
/// (std::logic_error otherwise).
void build_slab_ranges(SlabPartition& sp, std::span<const std::uint32_t> key_start,
                       std::size_t n_grains, double width_m, const PairList& grain_pairs,
                       const PairList& wall_pairs);

}  // namespace granpipe
