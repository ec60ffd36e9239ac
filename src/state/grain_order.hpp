// Reordering the owned grains of a particle store: every per-grain array moves together,
// so the grain that was at index order[k] is at index k afterwards. The neighbour search
// sorts the grains into slabs along the axis this way (neighbor/slab_partition.hpp);
// Particles::id keeps each grain's identity through it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "state/particles.hpp"

namespace granpipe {

/// Scratch memory of reorder_grains, kept by the caller so that repeated reorders reuse it.
struct ReorderScratch {
    std::vector<std::uint32_t> moved;  // the positions the order changes
    std::vector<double> real;
    std::vector<std::uint32_t> u32;
    std::vector<std::int64_t> i64;
};

/// Moves every per-grain entry (the first n_grains entries of the per-particle arrays and
/// the whole motion history) from index order[k] to index k. order is a permutation of
/// [0, n_grains). Wall grains and ghosts are not touched (ghosts are rebuilt after a sort).
/// Only the positions the order changes are read and written (time in proportion to
/// them, after one scan of order): a rebuild's slab sort changes well under 1 % of them
/// (nearly all only when the grains past the seam x = L are wrapped together, rarely:
/// neighbor/neighbor_list.hpp).
void reorder_grains(Particles& p, std::span<const std::uint32_t> order, ReorderScratch& scratch);

/// Index in the store of each grain id (ids are 0 .. n_grains - 1, a permutation).
std::vector<std::size_t> grain_index_by_id(const Particles& p);

/// The same permutation for one more per-grain array (at least order.size() long).
void reorder_array(std::vector<double>& a, std::span<const std::uint32_t> order,
                   std::vector<double>& scratch);

}  // namespace granpipe
