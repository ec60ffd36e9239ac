// Splits an element-wise loop over [0, n) into one contiguous chunk per OpenMP thread,
// or runs it inline when n is small (a parallel region costs microseconds, more than a
// short loop). Only for loops whose elements are independent: the result is then the
// same for any thread count and any chunking. An exception thrown by the body on any
// thread is rethrown on the calling thread after the region (core/parallel_errors.hpp).
#pragma once

#include <omp.h>

#include <cstddef>

#include "core/parallel_errors.hpp"

namespace granpipe {

/// Below this many elements a loop runs on the calling thread.
inline constexpr std::size_t kParallelMinElements = 4096;

template <typename Body>
void parallel_range(std::size_t n, Body&& body) {
    if (n < kParallelMinElements || omp_get_max_threads() == 1) {
        body(std::size_t{0}, n);
        return;
    }
    ParallelErrors errors;
#pragma omp parallel
    {
        const auto threads = static_cast<std::size_t>(omp_get_num_threads());
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        errors.run([&] { body(n * t / threads, n * (t + 1) / threads); });
    }
    errors.rethrow_first();
}

}  // namespace granpipe
