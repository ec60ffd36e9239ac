#include "engine/share_balancer.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace granpipe {

void ShareBalancer::reset(std::size_t shares) {
    levels_ = 0;
    first_.assign(shares, 0);
    seconds_.assign(shares, 0.0);
    speed_.assign(shares, 0.0);  // 0: not measured yet
    fraction_.assign(shares, shares > 0 ? 1.0 / static_cast<double>(shares) : 0.0);
}

std::span<const std::size_t> ShareBalancer::share_out(const SlabPartition& sp) {
    const std::size_t slabs = sp.count();
    const double grains = sp.grain_begin.empty() ? 0.0 : static_cast<double>(sp.grain_begin.back());
    // A shrinking tile of w slabs over T levels covers T w - T (T - 1) slab-levels: for
    // tiles in proportion to the speeds, each share gets T - 1 slabs, and the rest of the
    // ring in proportion.
    const double n = static_cast<double>(first_.size());
    const double per_share = slabs > 0 ? static_cast<double>(levels_ > 0 ? levels_ - 1 : 0) *
                                             grains / static_cast<double>(slabs)
                                       : 0.0;
    const double rest = grains - n * per_share;
    double before = 0.0;  // the grains of the shares below k
    for (std::size_t k = 0; k < first_.size(); ++k) {
        first_[k] = k == 0 ? 0 : slab_nearest_grain(sp, static_cast<std::uint64_t>(before + 0.5));
        before += rest > 0.0 ? per_share + rest * fraction_[k] : grains * fraction_[k];
    }
    return first_;
}

std::size_t shrinking_tile_grains(const SlabPartition& sp, std::size_t lo, std::size_t hi,
                                  std::size_t levels) {
    std::size_t grains = 0;
    for (std::size_t t = 0; t < levels && lo + 2 * t < hi; ++t) {
        grains += sp.grain_begin[hi - t] - sp.grain_begin[lo + t];
    }
    return grains;
}

void ShareBalancer::observe(const SlabPartition& sp, std::size_t levels) {
    const std::size_t n = speed_.size();
    if (n < 2) return;
    const std::span<const std::size_t> first = first_;
    const std::span<const double> seconds = seconds_;
    auto work = [&](std::size_t k) {
        const std::size_t end = k + 1 < n ? first[k + 1] : sp.count();
        return static_cast<double>(shrinking_tile_grains(sp, first[k], end, levels));
    };
    for (std::size_t k = 0; k < n; ++k) {
        if (!(seconds[k] > 0.0) || work(k) <= 0.0) return;  // nothing to learn from this block
    }
    for (std::size_t k = 0; k < n; ++k) {
        const double v = work(k) / seconds[k];
        speed_[k] = speed_[k] > 0.0 ? (1.0 - kSmoothing) * speed_[k] + kSmoothing * v : v;
    }
    levels_ = levels;
    update_fractions();
}

void ShareBalancer::update_fractions() {
    // In proportion to the speeds, those below the floor raised to it and the others
    // scaled down to make room (at most n rounds: each clamps one more share).
    const std::size_t n = speed_.size();
    const double least = kLeastOfEqual / static_cast<double>(n);
    std::vector<bool>& floored = floored_;
    floored.assign(n, false);
    for (std::size_t round = 0; round < n; ++round) {
        double free_speed = 0.0, free_part = 1.0;
        for (std::size_t k = 0; k < n; ++k) {
            if (floored[k]) {
                free_part -= least;
            } else {
                free_speed += speed_[k];
            }
        }
        bool clamped = false;
        for (std::size_t k = 0; k < n; ++k) {
            if (floored[k]) {
                fraction_[k] = least;
                continue;
            }
            fraction_[k] = free_part * speed_[k] / free_speed;
            if (fraction_[k] < least) floored[k] = clamped = true;
        }
        if (!clamped) return;
    }
}

}  // namespace granpipe
