// How the slab ring of a wavefront block is shared among the threads: in proportion to how
// fast each thread has been going, not in equal parts.
//
// The threads of one machine do not always run at one speed: a core shared with another
// virtual machine, a busy sibling hyperthread, a hybrid processor's efficiency cores, a
// core held back by its thermal budget. In equal shares the whole block then waits for the
// slowest thread at the barrier between the wavefront's two phases (on the 2-core VM of
// docs/performance.md one vCPU ran this workload about 25 % slower than the other, and the
// faster thread waited a fifth of every block). The balancer times each thread's
// shrinking tile, smooths each thread's speed over blocks, and cuts the next block's
// shares so that each thread's tile takes about as long.
//
// Which thread runs which slab never changes a result: the sums follow the slabs, whose
// order is fixed by the system (engine/wavefront.hpp), so balanced shares give the bits of
// equal ones.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "neighbor/slab_partition.hpp"

namespace granpipe {

class ShareBalancer {
  public:
    /// Equal speeds for `shares` threads (also when the count changes).
    void reset(std::size_t shares);
    std::size_t shares() const { return fraction_.size(); }

    /// Cuts the shares of the next block and returns the first slab of each (also first()
    /// until the next cut): at the slab boundaries nearest to shares whose shrinking
    /// tiles, at the levels of the last block, cover grains in the proportions
    /// fractions(); before any block, the equal shares of the grains (first_slab_of_share).
    std::span<const std::size_t> share_out(const SlabPartition& sp);
    std::span<const std::size_t> first() const { return first_; }

    /// Where the block run on first() writes the time of each share's shrinking tile
    /// (sweep_wavefront's shrink_seconds).
    std::span<double> tile_seconds() { return seconds_; }

    /// After a block of `levels` levels on first(), learns from tile_seconds(): share k's
    /// work is the grains its tile's contacts covered.
    void observe(const SlabPartition& sp, std::size_t levels);

    /// Each share's part of the work, in proportion to its thread's smoothed speed (they
    /// add up to 1).
    std::span<const double> fractions() const { return fraction_; }

    /// Weight of the newest block in the smoothed speeds.
    static constexpr double kSmoothing = 0.1;
    /// No share gets less than this part of an equal share (a thread stalled for one
    /// block must not lose its work for good).
    static constexpr double kLeastOfEqual = 0.25;

  private:
    void update_fractions();
    std::vector<std::size_t> first_;  // first slab of each share of the last cut
    std::vector<double> seconds_;     // time of each share's shrinking tile, last block
    std::vector<double> speed_;       // grains per second of each share's thread, smoothed
    std::vector<double> fraction_;    // of the work
    std::vector<bool> floored_;       // scratch of update_fractions
    std::size_t levels_ = 0;          // of the last block observed
};

/// Grains covered by the contacts of the shrinking tile of share [lo, hi) over `levels`
/// levels: at level t, slabs [lo + t, hi - t).
std::size_t shrinking_tile_grains(const SlabPartition& sp, std::size_t lo, std::size_t hi,
                                  std::size_t levels);

}  // namespace granpipe
