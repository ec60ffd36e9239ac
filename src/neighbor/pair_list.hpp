// A list of particle index pairs (i, j), grouped by increasing i: the Verlet lists.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace granpipe {

struct PairList {
    std::vector<std::uint32_t> i, j;
    std::size_t size() const { return i.size(); }
    void clear() {
        i.clear();
        j.clear();
    }
};

}  // namespace granpipe
