// Exceptions out of OpenMP regions. An exception that leaves the structured block of a
// parallel region calls std::terminate (a bad_alloc in one thread aborts the process), so
// every region runs its work through a ParallelErrors: the first exception any thread
// throws is kept, the other threads skip their remaining work, and the thread that
// opened the region rethrows it after the region, where the caller can catch it.
//
//   ParallelErrors errors;
//   #pragma omp parallel
//   {
//       errors.run([&] { first_phase(); });
//   #pragma omp barrier
//       errors.run([&] { second_phase(); });  // skipped by all once one has thrown
//   }
//   errors.rethrow_first();
//
// A region with barriers guards each stretch between two barriers separately, so every
// thread still meets every barrier (a thread that left the region early would leave the
// others waiting). No allocation and no lock unless something is thrown.
#pragma once

#include <atomic>
#include <exception>
#include <mutex>
#include <utility>

namespace granpipe {

class ParallelErrors {
  public:
    /// Runs `work()` unless a thread has already failed; keeps what it throws.
    template <typename Work>
    void run(Work&& work) noexcept {
        if (failed()) return;
        try {
            std::forward<Work>(work)();
        } catch (...) {
            keep(std::current_exception());
        }
    }

    /// Whether any thread has thrown (its work, and later work, is skipped).
    bool failed() const noexcept { return failed_.load(std::memory_order_acquire); }

    /// On the thread that opened the region, after it: throws the first exception kept.
    void rethrow_first() {
        if (failed()) std::rethrow_exception(first_);
    }

  private:
    void keep(std::exception_ptr e) noexcept {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!first_) first_ = std::move(e);
        failed_.store(true, std::memory_order_release);
    }

    std::atomic<bool> failed_{false};
    std::mutex mutex_;
    std::exception_ptr first_;
};

}  // namespace granpipe
