// Carrying the contact history (state/contact_history.hpp) through changes of the pair
// lists (docs/model.md, "Contact history"). A pair is identified by its grains' ids (a
// ghost by its original's) and, for a wall pair, the wall grain's number (a wall image
// by its original's), never by its slot: before a rebuild the nonzero histories are saved
// under those keys, after it each listed pair takes the history saved under its key
// (zero if none). A checkpoint stores the same saved form.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "neighbor/pair_list.hpp"
#include "state/contact_history.hpp"
#include "state/particles.hpp"

namespace granpipe {

/// Saved contacts bucketed by their first id, for lookup by pair.
class ContactIndex {
  public:
    /// Buckets `records` (each first < buckets); the capacity is kept between builds.
    void build(const std::vector<ContactRecord>& records, std::size_t buckets);
    /// The saved history of the pair (first, second), or null.
    const ContactMemory* find(std::uint32_t first, std::uint32_t second) const;

  private:
    std::vector<std::uint32_t> begin_;    // bucket b holds entries_[begin_[b], begin_[b + 1])
    std::vector<ContactRecord> entries_;  // by first id, in the records' order within one
};

/// The scratch of a carry, kept by the caller so that rebuilds reuse its capacity.
struct ContactCarry {
    SavedContacts saved;
    ContactIndex grain, wall;
};

/// The nonzero histories of the pairs listed in (grain_pairs, wall_pairs), keyed by
/// their pairs' identities, into out.grain_pairs and out.wall_pairs (flat walls are
/// indexed by id and need no carrying: out.flat_walls is left alone).
void save_pair_contacts(const Particles& p, const PairList& grain_pairs, const PairList& wall_pairs,
                        const ContactHistory& history, SavedContacts& out);

/// Sizes history's pair entries to the lists and gives each listed pair the history
/// saved under its identity, zero if none; the flat-wall entries are sized to the grains
/// (new grains start at zero). Runs on the OpenMP threads: each pair is looked up alone.
void restore_pair_contacts(const Particles& p, const PairList& grain_pairs,
                           const PairList& wall_pairs, const SavedContacts& saved,
                           ContactHistory& history, ContactCarry& scratch);

}  // namespace granpipe
