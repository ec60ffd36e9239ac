#include "run/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace granpipe {

Progress::Progress(std::int64_t first_step, std::int64_t last_step, bool quiet)
    : first_(first_step),
      last_(last_step),
      quiet_(quiet),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(Clock::now()),
      last_draw_(start_),
      last_look_(first_step) {}

void Progress::update(std::int64_t step, double e_kin_J) {
    if (quiet_ || step - last_look_ < 256) return;  // the clock is read every 256 steps
    last_look_ = step;
    const auto now = Clock::now();
    const auto interval = tty_ ? std::chrono::milliseconds(250) : std::chrono::milliseconds(10000);
    if (now - last_draw_ < interval) return;
    last_draw_ = now;
    draw(step, e_kin_J, false);
}

void Progress::finish(std::int64_t step, double e_kin_J) {
    if (quiet_) return;
    draw(step, e_kin_J, true);
}

void Progress::draw(std::int64_t step, double e_kin_J, bool final) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double done = static_cast<double>(step - first_);
    const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
    const double total = static_cast<double>(last_ - first_);
    const double fraction = total > 0.0 ? done / total : 1.0;
    const double eta = rate > 0.0 ? (total - done) / rate : 0.0;
    if (tty_) {
        constexpr int kWidth = 30;
        const int filled = static_cast<int>(fraction * kWidth + 0.5);
        const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
        std::fprintf(
            stderr, "\r[%s] %5.1f%%  step %lld/%lld  %.0f steps/s  ETA %s  e_kin %.3e J%s",
            bar.c_str(), 100.0 * fraction, static_cast<long long>(step),
            static_cast<long long>(last_), rate,
            fmt::format("{}:{:02d}", static_cast<long>(eta) / 60, static_cast<long>(eta) % 60)
                .c_str(),
            e_kin_J, final ? "\n" : "");
    } else {
        std::fprintf(stderr,
                     "granpipe: step %lld/%lld (%.1f%%), %.0f steps/s, ETA %.0f s, e_kin %.4e J\n",
                     static_cast<long long>(step), static_cast<long long>(last_), 100.0 * fraction,
                     rate, eta, e_kin_J);
    }
    std::fflush(stderr);
}

}  // namespace granpipe
