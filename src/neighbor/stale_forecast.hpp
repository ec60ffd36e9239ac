// How many more steps the Verlet lists will probably hold: the extent of the grains'
// displacements since the last rebuild (DisplacementBounds::extent) grows by at most a
// few per cent of the skin per step, at a rate that changes slowly. The forecast lets a
// block of steps run ahead (engine/simulation.cpp) stop short of the next rebuild; it
// decides nothing about the physics (a block that guessed wrong is run again step by
// step), so a poor guess costs time, never bits.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>

#include "neighbor/displacement_bounds.hpp"

namespace granpipe {

class StaleForecast {
  public:
    /// After each step: the bounds of the next step's positions since the last rebuild,
    /// and the count of rebuilds so far.
    void observe(const DisplacementBounds& next, std::int64_t rebuilds) {
        const double e = next.extent();
        if (rebuilds != rebuilds_) {  // a new reference: its extent started from 0
            rebuilds_ = rebuilds;
            previous_rate_ = rate_;
            rate_ = 0.0;
            extent_ = 0.0;
        }
        rate_ = std::max(rate_, e - extent_);
        extent_ = e;
    }
    /// The most steps from now whose lists (at the positions of those steps) will hold,
    /// with the displacements growing at 1.25 times the fastest rate seen over this and
    /// the previous rebuild interval; at least 1 when the present lists hold.
    std::int64_t steps_holding(double skin) const { return steps_for(skin - extent_); }
    /// The same for lists rebuilt now (no displacement yet).
    std::int64_t steps_holding_after_rebuild(double skin) const { return steps_for(skin); }

  private:
    /// Steps until the extent has grown by `room` at the margined rate (this one counted).
    std::int64_t steps_for(double room) const {
        const double rate = 1.25 * std::max(rate_, previous_rate_);
        if (room <= 0.0) return 0;
        if (rate <= 0.0) return std::numeric_limits<std::int32_t>::max();
        return 1 + static_cast<std::int64_t>(std::min(room / rate, 1e9));
    }

    std::int64_t rebuilds_ = -1;
    double extent_ = 0.0, rate_ = 0.0, previous_rate_ = 0.0;
};

}  // namespace granpipe
