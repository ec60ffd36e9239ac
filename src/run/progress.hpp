// Progress of a run on stderr: a bar with steps/s, ETA and e_kin on a terminal; one
// plain line about every 10 s otherwise (logs, CI); nothing when quiet.
#pragma once

#include <chrono>
#include <cstdint>

namespace granpipe {

class Progress {
  public:
    Progress(std::int64_t first_step, std::int64_t last_step, bool quiet);
    /// Cheap to call every step; redraws at most a few times per second.
    void update(std::int64_t step, double e_kin_J);
    void finish(std::int64_t step, double e_kin_J);

  private:
    void draw(std::int64_t step, double e_kin_J, bool final);
    using Clock = std::chrono::steady_clock;
    std::int64_t first_, last_;
    bool quiet_, tty_;
    Clock::time_point start_, last_draw_;
    std::int64_t last_look_;  // step at which the clock was last read
};

}  // namespace granpipe
