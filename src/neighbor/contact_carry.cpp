#include "neighbor/contact_carry.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/parallel_range.hpp"

namespace granpipe {

namespace {

/// The id of the grain at store index k (an owned grain or a grain ghost).
std::uint32_t grain_id(const Particles& p, std::uint32_t k) {
    return p.id[k < p.n_local() ? k : p.ghost_owner[k]];
}

/// The number of the wall grain at store index w (a wall grain or a wall image),
/// counted from the first wall grain: it does not depend on the grains.
std::uint32_t wall_number(const Particles& p, std::uint32_t w) {
    const std::size_t original = w < p.n_local() ? w : p.ghost_owner[w];
    return static_cast<std::uint32_t>(original - p.n_grains);
}

/// The identity of grain pair (i, j) and whether its orientation is the reverse of the
/// saved one (lower id first), which reverses psi (docs/model.md, H4).
struct GrainPairKey {
    std::uint32_t first, second;
    bool reversed;
};

GrainPairKey grain_pair_key(const Particles& p, std::uint32_t i, std::uint32_t j) {
    const std::uint32_t a = grain_id(p, i), b = grain_id(p, j);
    return a < b ? GrainPairKey{a, b, false} : GrainPairKey{b, a, true};
}

ContactMemory oriented(ContactMemory m, bool reversed) {
    if (reversed) m.roll_m = -m.roll_m;
    return m;
}

}  // namespace

void ContactIndex::build(const std::vector<ContactRecord>& records, std::size_t buckets) {
    begin_.assign(buckets + 1, 0);
    for (const ContactRecord& r : records) {
        if (r.first >= buckets)
            throw std::out_of_range("a saved contact names no grain of the system");
        ++begin_[r.first + 1];
    }
    for (std::size_t b = 0; b < buckets; ++b) begin_[b + 1] += begin_[b];
    entries_.resize(records.size());
    std::vector<std::uint32_t>& next = begin_;  // filled from the front, then shifted back
    for (const ContactRecord& r : records) entries_[next[r.first]++] = r;
    for (std::size_t b = buckets; b > 0; --b) next[b] = next[b - 1];
    next[0] = 0;
}

const ContactMemory* ContactIndex::find(std::uint32_t first, std::uint32_t second) const {
    if (first + 1 >= begin_.size()) return nullptr;
    for (std::uint32_t k = begin_[first]; k < begin_[first + 1]; ++k) {
        if (entries_[k].second == second) return &entries_[k].memory;
    }
    return nullptr;
}

void save_pair_contacts(const Particles& p, const PairList& grain_pairs, const PairList& wall_pairs,
                        const ContactHistory& history, SavedContacts& out) {
    out.grain_pairs.clear();
    out.wall_pairs.clear();
    for (std::size_t k = 0; k < grain_pairs.size(); ++k) {
        const ContactMemory& m = history.grain_pairs[k];
        if (m.is_zero()) continue;
        const GrainPairKey key = grain_pair_key(p, grain_pairs.i[k], grain_pairs.j[k]);
        out.grain_pairs.push_back({key.first, key.second, oriented(m, key.reversed)});
    }
    for (std::size_t k = 0; k < wall_pairs.size(); ++k) {
        const ContactMemory& m = history.wall_pairs[k];
        if (m.is_zero()) continue;
        out.wall_pairs.push_back(
            {grain_id(p, wall_pairs.i[k]), wall_number(p, wall_pairs.j[k]), m});
    }
}

void restore_pair_contacts(const Particles& p, const PairList& grain_pairs,
                           const PairList& wall_pairs, const SavedContacts& saved,
                           ContactHistory& history, ContactCarry& scratch) {
    scratch.grain.build(saved.grain_pairs, p.n_grains);
    scratch.wall.build(saved.wall_pairs, p.n_grains);
    history.grain_pairs.resize(grain_pairs.size());
    history.wall_pairs.resize(wall_pairs.size());
    history.flat_walls.resize(2 * p.n_grains);
    parallel_range(grain_pairs.size(), [&](std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k) {
            const GrainPairKey key = grain_pair_key(p, grain_pairs.i[k], grain_pairs.j[k]);
            const ContactMemory* m = scratch.grain.find(key.first, key.second);
            history.grain_pairs[k] = m ? oriented(*m, key.reversed) : ContactMemory{};
        }
    });
    parallel_range(wall_pairs.size(), [&](std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k) {
            const ContactMemory* m =
                scratch.wall.find(grain_id(p, wall_pairs.i[k]), wall_number(p, wall_pairs.j[k]));
            history.wall_pairs[k] = m ? *m : ContactMemory{};
        }
    });
}

}  // namespace granpipe
