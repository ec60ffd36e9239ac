// Temporal blocking of the slab sweep: several steps of the slab ring at a time, each
// slab's state reused for all of them while it is in cache, instead of streaming the
// whole store from memory once per step.
//
// A step of the slab sum is two kinds of task per slab s of the S slabs of the ring
// (engine/force_field.hpp, SlabForceSum):
//   C(s) contacts: reads slabs s and s + 1 (for s = S - 1: the ghosts, copies of slab 0);
//   F(s) finish:   completes slab s's sums and moves slab s on to the next step.
// At level t (the t-th step of the block) the dependencies are
//   C_t(s) after F_{t-1}(s) and F_{t-1}(s + 1)     (the positions it reads),
//   F_t(s) after C_t(s - 1) and C_t(s)             (the sums it completes),
// slab indices modulo S, level -1 being the state before the block. Every other hazard
// (a slab moved while a contact still reads it, a cross slot or a ghost rewritten before
// it is read) is one of these edges, so any order that keeps them gives the bits of the
// plain sweep, step by step.
//
// The levels are cut into tiles: for shares b_0 < b_1 < ... < b_{P-1} of the ring, a
// shrinking trapezoid per share [b_k, b_{k+1}) (level t: C on [b_k + t, b_{k+1} - t),
// F on [b_k + t + 1, b_{k+1} - t)), then a growing one around each b_k (level t: C on
// [b_k - t, b_k + t), F on [b_k - t, b_k + t + 1)). The shrinking tiles need only the
// state before the block, the growing ones only the shrinking tiles and themselves, so
// each phase runs its P tiles in parallel, with one barrier between the phases: two
// barriers per block instead of two per step. A share must be at least 2 T - 1 slabs wide
// for T levels. Within a tile the tasks run along diagonals (slab + level constant, lower
// level first): the front of the sweep reads each slab from memory once, and the T levels
// behind it find it in cache.
#pragma once

#include <cstddef>
#include <span>

#include "core/function_ref.hpp"

namespace granpipe {

enum class SlabTask { Contacts, Finish };
using SlabTaskFn = FunctionRef<void(SlabTask task, std::size_t slab, std::size_t level)>;

/// The most levels the shares allow (each at least 2 T - 1 slabs wide): 0 when a share is
/// empty. share_begin holds b_0 = 0 < b_1 < ... < b_{P-1} < slabs.
std::size_t max_wavefront_levels(std::size_t slabs, std::span<const std::size_t> share_begin);

enum class WavefrontPhase { Shrinking, Growing };

/// Runs the tasks of one tile in their order: the shrinking tile of share k, or the
/// growing one around its first slab b_k (what sweep_wavefront runs, exposed for tests).
void run_wavefront_tile(std::size_t slabs, std::span<const std::size_t> share_begin,
                        std::size_t levels, WavefrontPhase phase, std::size_t share,
                        const SlabTaskFn& task);

/// Runs every task of `levels` levels of the ring of `slabs` slabs, tile by tile as above,
/// the tiles of a phase shared among the threads of an OpenMP team when `parallel` (the
/// order of the tasks of one tile is fixed; the tiles of a phase touch disjoint slabs).
/// Requires 1 <= levels <= max_wavefront_levels(slabs, share_begin). When
/// shrink_seconds is not empty (one entry per share), entry k receives the wall-clock time
/// of share k's shrinking tile (engine/share_balancer.hpp).
void sweep_wavefront(std::size_t slabs, std::span<const std::size_t> share_begin,
                     std::size_t levels, bool parallel, const SlabTaskFn& task,
                     std::span<double> shrink_seconds = {});

}  // namespace granpipe
