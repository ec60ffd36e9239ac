// A copy of the owned grains' motion (Particles::for_each_motion_array), saved range by
// range and restored whole, and of the contact history (state/contact_history.hpp),
// saved and restored whole: what a block of steps run ahead (engine/simulation.cpp) falls
// back to when it turns out that one of its steps needed a list rebuild. The capacity is
// kept, so saving allocates only when the number of grains or contacts grows.
// The motion's copies are taken inside the step loop (a slab at a time, on the thread
// that steps it), restore() only when a block falls back.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "state/contact_history.hpp"
#include "state/huge_pages.hpp"
#include "state/particles.hpp"

namespace granpipe {

class MotionSnapshot {
  public:
    /// Makes room for the grains of p (call before saving ranges of it).
    void reserve_for(Particles& p) {
        std::size_t arrays = 0;
        p.for_each_motion_array([&](const std::vector<double>&) { ++arrays; });
        grains_ = p.n_grains;
        if (data_.capacity() < arrays * grains_) {
            data_.reserve(arrays * grains_);
            prefer_huge_pages(data_);
        }
        data_.resize(arrays * grains_);
    }
    /// Saves the motion of the grains [b, e). The copy bypasses the caches (streaming
    /// stores): it is read back only in the rare fallback, and a cached copy would evict
    /// the state the block is about to reuse, and cost a read of every line it writes.
    void save(Particles& p, std::size_t b, std::size_t e) {
        std::size_t k = 0;
        p.for_each_motion_array([&](const std::vector<double>& a) {
            stream_copy(a.data() + b, a.data() + e, data_.data() + k++ * grains_ + b);
        });
        stream_fence();
    }
    /// Puts back the saved motion of every grain.
    void restore(Particles& p) const {
        std::size_t k = 0;
        p.for_each_motion_array([&](std::vector<double>& a) {
            const auto from = data_.begin() + static_cast<std::ptrdiff_t>(k++ * grains_);
            std::copy(from, from + static_cast<std::ptrdiff_t>(grains_), a.begin());
        });
    }

    /// Saves the contact history as it is before the block's first step advances it (a
    /// law without history has none: nothing is copied).
    void save_history(const ContactHistory& h) {
        history_saved_ = h.kept;
        if (!h.kept) return;
        history_.grain_pairs = h.grain_pairs;
        history_.wall_pairs = h.wall_pairs;
        history_.flat_walls = h.flat_walls;
    }
    /// Puts back the saved contact history (the lists are those of the save: a rebuild
    /// makes the saved motion useless anyway).
    void restore_history(ContactHistory& h) const {
        if (!history_saved_) return;
        h.grain_pairs = history_.grain_pairs;
        h.wall_pairs = history_.wall_pairs;
        h.flat_walls = history_.flat_walls;
    }

  private:
    static void stream_copy(const double* from, const double* to, double* out);
    static void stream_fence();

    std::size_t grains_ = 0;
    std::vector<double> data_;
    ContactHistory history_;
    bool history_saved_ = false;
};

}  // namespace granpipe
