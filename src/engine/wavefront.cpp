#include "engine/wavefront.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <stdexcept>

#include "core/parallel_errors.hpp"

namespace granpipe {

namespace {

using Index = std::int64_t;
using Clock = std::chrono::steady_clock;

/// One tile: at level t, contacts of the slabs [c_lo - grow t, c_hi + grow t) and
/// finishes of [f_lo - grow t, f_hi + grow t), in unwrapped slab coordinates (the growing
/// tile around b_0 = 0 reaches below 0; tasks get the slab modulo the ring).
struct Tile {
    Index c_lo, c_hi, f_lo, f_hi;  // at level 0
    Index grow;                    // +1: growing on both sides; -1: shrinking
};

Index wrap(Index u, Index slabs) {
    return ((u % slabs) + slabs) % slabs;
}

void run_tile(const Tile& tile, Index slabs, Index levels, const SlabTaskFn& task) {
    // Diagonals d = u + t over every slab u any level touches, lowest level first.
    const Index lowest =
        std::min(tile.c_lo, tile.f_lo) - std::max<Index>(tile.grow, 0) * (levels - 1);
    const Index highest =
        std::max(tile.c_hi, tile.f_hi) + std::max<Index>(tile.grow, 0) * (levels - 1);
    for (Index d = lowest; d < highest + levels - 1; ++d) {
        for (Index t = 0; t < levels; ++t) {
            const Index u = d - t;
            const auto level = static_cast<std::size_t>(t);
            const auto slab = static_cast<std::size_t>(wrap(u, slabs));
            if (u >= tile.c_lo - tile.grow * t && u < tile.c_hi + tile.grow * t) {
                task(SlabTask::Contacts, slab, level);
            }
            if (u >= tile.f_lo - tile.grow * t && u < tile.f_hi + tile.grow * t) {
                task(SlabTask::Finish, slab, level);
            }
        }
    }
}

/// The shrinking tile of share [lo, hi): C on [lo + t, hi - t), F on [lo + t + 1, hi - t).
Tile shrinking(Index lo, Index hi) {
    return {lo, hi, lo + 1, hi, -1};
}

/// The growing tile around b: C on [b - t, b + t), F on [b - t, b + t + 1).
Tile growing(Index b) {
    return {b, b, b, b + 1, +1};
}

}  // namespace

std::size_t max_wavefront_levels(std::size_t slabs, std::span<const std::size_t> share_begin) {
    std::size_t narrowest = slabs;
    for (std::size_t k = 0; k < share_begin.size(); ++k) {
        const std::size_t end = k + 1 < share_begin.size() ? share_begin[k + 1] : slabs;
        if (end <= share_begin[k]) return 0;
        narrowest = std::min(narrowest, end - share_begin[k]);
    }
    if (share_begin.empty() || share_begin.front() != 0) return 0;
    return (narrowest + 1) / 2;  // 2 T - 1 <= narrowest
}

void run_wavefront_tile(std::size_t slabs, std::span<const std::size_t> share_begin,
                        std::size_t levels, WavefrontPhase phase, std::size_t share,
                        const SlabTaskFn& task) {
    const auto s = static_cast<Index>(slabs);
    auto begin_of = [&](std::size_t k) {
        return k < share_begin.size() ? static_cast<Index>(share_begin[k]) : s;
    };
    const Tile tile = phase == WavefrontPhase::Growing
                          ? growing(begin_of(share))
                          : shrinking(begin_of(share), begin_of(share + 1));
    run_tile(tile, s, static_cast<Index>(levels), task);
}

void sweep_wavefront(std::size_t slabs, std::span<const std::size_t> share_begin,
                     std::size_t levels, bool parallel, const SlabTaskFn& task,
                     std::span<double> shrink_seconds) {
    if (levels == 0 || levels > max_wavefront_levels(slabs, share_begin)) {
        throw std::logic_error("sweep_wavefront: more levels than the shares allow");
    }
    const std::size_t shares = share_begin.size();
    const bool timed = shrink_seconds.size() == shares;
    auto phase = [&](WavefrontPhase which, std::size_t first, std::size_t stride) {
        for (std::size_t k = first; k < shares; k += stride) {
            const bool time_it = timed && which == WavefrontPhase::Shrinking;
            const auto t0 = time_it ? Clock::now() : Clock::time_point{};
            run_wavefront_tile(slabs, share_begin, levels, which, k, task);
            if (time_it)
                shrink_seconds[k] = std::chrono::duration<double>(Clock::now() - t0).count();
        }
    };
    if (!parallel || shares == 1) {
        phase(WavefrontPhase::Shrinking, 0, 1);
        phase(WavefrontPhase::Growing, 0, 1);
        return;
    }
    ParallelErrors errors;  // each phase guarded on its own: every thread meets the barrier
#pragma omp parallel
    {
        const auto team = static_cast<std::size_t>(omp_get_num_threads());
        const auto me = static_cast<std::size_t>(omp_get_thread_num());
        errors.run([&] { phase(WavefrontPhase::Shrinking, me, team); });
#pragma omp barrier
        errors.run([&] { phase(WavefrontPhase::Growing, me, team); });
    }
    errors.rethrow_first();
}

}  // namespace granpipe
