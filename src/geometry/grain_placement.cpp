#include "geometry/grain_placement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"

namespace granpipe {

namespace {

/// The sequential lane packing: grain k in lane k % lanes, as far left in its lane as it
/// goes without touching an earlier grain. Earlier grains that can touch are among the
/// last few placed, since every lane advances at the same pace. Grains are placed one by
/// one, and the length the first k need is known after the k-th: the same packing
/// places a state and counts how many grains fit.
class LanePacking {
  public:
    LanePacking(const Channel& channel, double r_mean, double r_max, bool equal_radii)
        : channel_(channel), r_mean_(r_mean), equal_radii_(equal_radii) {
        const double width = channel.y_hi_m - channel.y_lo_m;
        if (width < 2.0 * r_max) {
            throw InputError(fmt::format(
                "the pipe is too narrow: free width {} m between the walls, largest grain "
                "diameter {} m",
                width, 2.0 * r_max));
        }
        gap_ = 0.01 * r_mean;  // clearance between grains and from the walls
        lanes_ = std::max(1, static_cast<int>(std::floor(width / (2.0 * r_mean))));
        // Lanes share the spare width equally: the clearance between a wall and the next
        // lane equals the clearance between two lanes (for grains of the mean radius), so
        // no grain starts next to a wall and the first collisions come late.
        clearance_ = std::max(gap_, (width - 2.0 * r_mean * lanes_) / (lanes_ + 1));
        cursor_.resize(static_cast<std::size_t>(lanes_));
        for (int l = 0; l < lanes_; ++l) cursor_[l] = 2.0 * r_mean * l / lanes_;
        look_back_ = 4 * static_cast<std::size_t>(lanes_) + 4;
    }

    /// Places the next grain (radius r) at the returned (x, y), before stretching.
    std::pair<double, double> place(double r) {
        const int lane = static_cast<int>(count_++ % static_cast<std::size_t>(lanes_));
        const double y = lane_y(lane, r);
        double x = cursor_[lane];
        const std::size_t k = placed_.size();
        for (bool moved = true; moved;) {
            moved = false;
            for (std::size_t m = k > look_back_ ? k - look_back_ : 0; m < k; ++m) {
                const Placed& o = placed_[m];
                const double dy = y - o.y;
                const double reach = r + o.r + gap_;
                if (std::fabs(dy) >= reach) continue;
                const double dx_min = std::sqrt(reach * reach - dy * dy);
                if (std::fabs(x - o.x) < dx_min) {
                    x = o.x + dx_min * (1.0 + 1e-9);  // strictly past, despite round-off
                    moved = true;
                }
            }
        }
        cursor_[lane] = x + 2.0 * r + gap_;  // the lane's next grain starts past this one
        start_ = placed_.empty() ? x - r : std::min(start_, x - r);
        end_ = placed_.empty() ? x + r : std::max(end_, x + r);
        placed_.push_back({x, y, r});
        return {x, y};
    }

    /// Pipe length the grains placed so far need, from the first one's left edge to the
    /// last one's right edge and a gap.
    double needed() const { return end_ - start_ + gap_; }
    double start() const { return start_; }
    /// Forget grains that can no longer touch the next ones (counting only).
    void drop_old() {
        if (placed_.size() > 4 * look_back_)
            placed_.erase(placed_.begin(), placed_.end() - static_cast<std::ptrdiff_t>(look_back_));
    }

  private:
    // A grain in a wall lane keeps the clearance from its wall whatever its radius: a
    // large grain moves inward by r - r_mean, so no polydisperse grain starts touching a
    // wall (equal radii keep the lane centres exactly).
    double lane_y(int lane, double r) const {
        double centre = channel_.y_lo_m + clearance_ * (lane + 1) + r_mean_ * (2 * lane + 1);
        if (!equal_radii_ && lanes_ > 1 && lane == 0) centre += r - r_mean_;
        if (!equal_radii_ && lanes_ > 1 && lane == lanes_ - 1) centre -= r - r_mean_;
        const double lo = channel_.y_lo_m + r + gap_, hi = channel_.y_hi_m - r - gap_;
        return hi <= lo ? 0.5 * (channel_.y_lo_m + channel_.y_hi_m) : std::clamp(centre, lo, hi);
    }

    struct Placed {
        double x, y, r;
    };
    Channel channel_;
    double r_mean_;
    bool equal_radii_;
    double gap_ = 0.0, clearance_ = 0.0;
    int lanes_ = 1;
    std::size_t look_back_ = 0;
    std::size_t count_ = 0;  // grains placed (placed_ may have dropped the oldest)
    std::vector<double> cursor_;
    std::vector<Placed> placed_;
    double start_ = 0.0, end_ = 0.0;
};

}  // namespace

std::size_t lane_packing_capacity(double radius_m, const Channel& channel, std::size_t up_to) {
    LanePacking packing(channel, radius_m, radius_m, true);
    for (std::size_t k = 0; k < up_to; ++k) {
        packing.place(radius_m);
        if (packing.needed() > channel.length_m) return k;
        packing.drop_old();
    }
    return up_to;
}

Placement place_grains(const std::vector<double>& radii, const Channel& channel) {
    const std::size_t n = radii.size();
    Placement out;
    out.x.resize(n);
    out.y.resize(n);
    if (n == 0) return out;
    const double r_mean = std::accumulate(radii.begin(), radii.end(), 0.0) / n;
    const auto [r_min, r_max] = std::minmax_element(radii.begin(), radii.end());
    LanePacking packing(channel, r_mean, *r_max, *r_min == *r_max);
    std::size_t fit = n;  // grains whose packing fits the pipe
    for (std::size_t k = 0; k < n; ++k) {
        std::tie(out.x[k], out.y[k]) = packing.place(radii[k]);
        if (fit == n && packing.needed() > channel.length_m) fit = k;
    }
    if (fit < n) {
        throw InputError(
            fmt::format("grains.count = {}: more grains than the initial lane packing fits "
                        "into the pipe (pipe.length_m = {:.4g} m; the {} grains need {:.4g} m); "
                        "at most {} fit",
                        n, channel.length_m, n, packing.needed(), fit));
    }
    const double stretch = channel.length_m / packing.needed();
    for (double& x : out.x) x = (x - packing.start()) * stretch;
    return out;
}

}  // namespace granpipe
