// What the host gives a second (third, ...) thread, timed next to the bench's windows so
// that a thread speedup can be read against the machine's own. A shared or throttled
// host gives less than n times one thread even to work that shares nothing:
//   arithmetic: every thread runs the same register-only floating-point loop (no memory
//               traffic at all: what the cores themselves give);
//   streaming:  the threads read the timed system's own store (its grains' motion arrays,
//               Particles::for_each_motion_array), each its share of every pass: the memory
//               level that system lives in, cache for small systems, DRAM for large ones.
// Rates are work per second of wall-clock time, so rate(n) / rate(1) is the host's speedup.
#pragma once

#include "state/particles.hpp"

namespace granpipe {

/// Floating-point operations per second of `threads` threads each running the same
/// register-only loop (a few tens of milliseconds).
double host_arithmetic_rate(int threads);

/// Bytes per second read by `threads` threads streaming the motion arrays of p's grains,
/// each thread its contiguous share, several passes (at least about 256 MB in all).
double host_streaming_rate(const Particles& p, int threads);

}  // namespace granpipe
