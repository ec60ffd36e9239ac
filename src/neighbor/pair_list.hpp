// A list of particle index pairs (i, j), grouped by increasing i: the Verlet lists.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "state/huge_pages.hpp"

namespace granpipe {

struct PairList {
    std::vector<std::uint32_t> i, j;
    std::size_t size() const { return i.size(); }
    void clear() {
        i.clear();
        j.clear();
    }
    /// Sets the size to n pairs (entries beyond the old size are then overwritten). When n
    /// outgrows the capacity, it reserves an eighth more: the pair count of a flowing
    /// system wanders by a per cent or so between rebuilds, and each new high would
    /// otherwise reallocate (and fault in) the lists again, or double them.
    void resize_with_headroom(std::size_t n) {
        if (n > i.capacity()) {
            i.reserve(n + n / 8);
            j.reserve(n + n / 8);
            prefer_huge_pages(i);
            prefer_huge_pages(j);
        }
        i.resize(n);
        j.resize(n);
    }
};

}  // namespace granpipe
