// The history of the contacts, for a contact law with springs (docs/model.md, "Contact
// history"): passive arrays, one entry per listed pair, aligned with the neighbour lists
// (neighbor/contact_carry.hpp keeps them aligned through rebuilds), and two per grain for
// the flat walls, indexed by grain id. A law without history keeps none: the arrays stay
// empty and nothing reads or copies them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace granpipe {

/// One contact's history: the tangential spring's elongation s and the rolling
/// displacement psi, both along the contact's tangent t (m).
struct ContactMemory {
    double spring_m = 0.0;
    double roll_m = 0.0;
    bool operator==(const ContactMemory&) const = default;
    bool is_zero() const { return spring_m == 0.0 && roll_m == 0.0; }
};

struct ContactHistory {
    std::vector<ContactMemory> grain_pairs;  ///< aligned with NeighborList::grain_pairs()
    std::vector<ContactMemory> wall_pairs;   ///< aligned with NeighborList::wall_pairs()
    /// [2 id]: the lower flat wall (y = lo), [2 id + 1]: the upper one, by grain id.
    std::vector<ContactMemory> flat_walls;
    bool kept = false;  ///< a law keeps history: sized and carried through rebuilds
    /// The next force evaluation reads the history without advancing it (H1: the initial
    /// forces of a system, Simulation::reinitialise); that evaluation clears it.
    bool hold_next = false;
    /// False while an evaluation that holds runs (set by the force sum).
    bool advancing = true;

    /// Starts keeping history for lists of these sizes, all zero; a no-op when kept
    /// already (then the sizes must be those of the lists).
    void keep(std::size_t grain_pair_count, std::size_t wall_pair_count, std::size_t grains) {
        if (kept) {
            if (grain_pairs.size() != grain_pair_count || wall_pairs.size() != wall_pair_count) {
                throw std::logic_error("contact history out of step with the pair lists");
            }
            return;
        }
        kept = true;
        grain_pairs.assign(grain_pair_count, {});
        wall_pairs.assign(wall_pair_count, {});
        flat_walls.assign(2 * grains, {});
    }
};

/// One saved contact: its pair's identity and its history. A grain pair is (lower id,
/// higher id), its psi that of the orientation lower -> higher; a wall pair is (grain id,
/// wall grain number counted from the first wall grain).
struct ContactRecord {
    std::uint32_t first = 0, second = 0;
    ContactMemory memory;
    bool operator==(const ContactRecord&) const = default;
    /// The canonical order of a saved form: by pair.
    static bool by_pair(const ContactRecord& a, const ContactRecord& b) {
        return a.first != b.first ? a.first < b.first : a.second < b.second;
    }
};

/// The history in a form independent of the store's order and of the lists: what a list
/// rebuild carries over and what a checkpoint stores. Only nonzero histories are listed;
/// NeighborList::saved_contacts() lists them by pair (ContactRecord::by_pair).
struct SavedContacts {
    std::vector<ContactRecord> grain_pairs, wall_pairs;
    std::vector<ContactMemory> flat_walls;  ///< as ContactHistory::flat_walls
    bool operator==(const SavedContacts&) const = default;
};

}  // namespace granpipe
