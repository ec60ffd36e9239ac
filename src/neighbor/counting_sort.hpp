// A stable counting sort of items [0, n) by small integer keys, on all OpenMP threads:
// the cell grid and the slab order of every list rebuild are two of them, and serial they
// were a third of a rebuild's time on two threads.
//
// Each thread counts the keys of its run of items, the runs' counts are laid out key by
// key and, within a key, run by run, and each thread places its run's items in order. An
// item goes where the serial sort would put it (after every item of a lower key, and after
// the items of its own key with lower indices), so the output is the same for any thread
// count.
#pragma once

#include <omp.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/parallel_errors.hpp"
#include "core/parallel_range.hpp"

namespace granpipe {

class CountingSort {
  public:
    /// Counts the keys of items [0, n): key(i) < keys. start() then holds keys + 1 offsets:
    /// the items of key k will fill [start[k], start[k + 1]). Returns whether the keys are
    /// already in order (nondecreasing in i).
    template <typename KeyFn>
    bool count(std::size_t n, std::size_t keys, KeyFn&& key) {
        n_ = n;
        keys_ = keys;
        runs_ = n < kParallelMinElements ? 1 : static_cast<std::size_t>(omp_get_max_threads());
        key_.resize(n);
        counts_.assign(runs_ * keys, 0);
        sorted_.assign(runs_, 1);
        start_.resize(keys + 1);
        for_each_run([&](std::size_t r) {
            std::uint32_t* c = counts_.data() + r * keys;
            std::uint32_t previous = 0;
            bool in_order = true;
            for (std::size_t i = begin(r); i < begin(r + 1); ++i) {
                const std::uint32_t k = key(i);
                key_[i] = k;
                in_order = in_order && k >= previous;
                previous = k;
                ++c[k];
            }
            sorted_[r] = in_order ? 1 : 0;
        });
        bool sorted = true;  // every run in order, and each run's first key after the last
        for (std::size_t r = 0; r < runs_; ++r) {
            sorted = sorted && sorted_[r] != 0;
            if (r > 0 && begin(r) < n) sorted = sorted && key_[begin(r)] >= key_[begin(r) - 1];
        }
        // Offsets key by key, and within a key run by run: counts_ becomes the first slot
        // of each run's items of each key.
        std::uint32_t at = 0;
        for (std::size_t k = 0; k < keys; ++k) {
            start_[k] = at;
            for (std::size_t r = 0; r < runs_; ++r) {
                const std::uint32_t c = counts_[r * keys + k];
                counts_[r * keys + k] = at;
                at += c;
            }
        }
        start_[keys] = at;
        return sorted;
    }

    /// After count(): out[slot] = value(i) for every item, in key order, stable.
    template <typename ValueFn>
    void place(std::span<std::uint32_t> out, ValueFn&& value) {
        for_each_run([&](std::size_t r) {
            std::uint32_t* next = counts_.data() + r * keys_;
            for (std::size_t i = begin(r); i < begin(r + 1); ++i) out[next[key_[i]]++] = value(i);
        });
    }

    /// keys + 1 offsets of the last count().
    const std::vector<std::uint32_t>& start() const { return start_; }

  private:
    std::size_t begin(std::size_t r) const { return n_ * r / runs_; }
    /// body(r) for every run r, one thread per run; the runs are fixed by the item count,
    /// so a team smaller than asked still does every run.
    template <typename Body>
    void for_each_run(Body&& body) const {
        ParallelErrors errors;
#pragma omp parallel num_threads(static_cast <int>(runs_)) if (runs_ > 1)
        {
            const auto team = static_cast<std::size_t>(omp_get_num_threads());
            for (auto r = static_cast<std::size_t>(omp_get_thread_num()); r < runs_; r += team) {
                errors.run([&] { body(r); });
            }
        }
        errors.rethrow_first();
    }

    std::size_t n_ = 0, keys_ = 0, runs_ = 1;
    std::vector<std::uint32_t> key_;     // of each item
    std::vector<std::uint32_t> counts_;  // runs x keys: counts, then each run's next slot
    std::vector<std::uint8_t> sorted_;   // of each run: its keys in order
    std::vector<std::uint32_t> start_;
};

}  // namespace granpipe
