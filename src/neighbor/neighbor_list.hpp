// Verlet lists with a skin over a cell grid, periodic along x through ghost particles.
//
// A rebuild (i) wraps the grains into [0, L), (ii) makes a ghost at x + L of every grain
// with x < reach (reach = largest contact distance + skin), (iii) lists every pair closer
// than r_i + r_j + skin, each exactly once:
//   grain pairs: owned grain i with owned grain j > i, or with any grain ghost;
//   wall pairs:  owned grain with wall grain or wall ghost; grain ghost with wall grain.
// Between rebuilds, ghosts follow their originals and the lists stay valid until some
// grain has moved more than skin / 2 since the last rebuild.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "neighbor/cell_grid.hpp"
#include "state/particles.hpp"

namespace granpipe {

/// A list of index pairs (i, j), grouped by increasing i.
struct PairList {
    std::vector<std::uint32_t> i, j;
    std::size_t size() const { return i.size(); }
    void clear() {
        i.clear();
        j.clear();
    }
    void push(std::uint32_t a, std::uint32_t b) {
        i.push_back(a);
        j.push_back(b);
    }
};

/// The pair lists indexed per particle, for the deterministic gather of contact forces
/// (engine/force_field.cpp): for particle m, its grain pairs as i are
/// [own_begin[m], own_begin[m + 1]), its grain pairs as j are incoming[incoming_begin[m] ..
/// incoming_begin[m + 1]) in increasing pair order, its wall pairs are [wall_begin[m],
/// wall_begin[m + 1]); ghost_of[i] is the grain ghost of owned grain i, or kNoGhost.
/// Rebuilt with the lists; indices cover [0, n_total).
struct ContactIndex {
    static constexpr std::uint32_t kNoGhost = 0xffffffffu;
    std::vector<std::uint32_t> own_begin, incoming_begin, incoming, wall_begin, ghost_of;
};

class NeighborList {
  public:
    /// length_m: periodic length L; skin_m: Verlet skin; max_radius_m: largest radius of
    /// any particle, which sets the ghost reach and the cell size.
    NeighborList(double length_m, double skin_m, double max_radius_m);

    /// Makes the static ghosts of the wall grains. Call once, before the first rebuild.
    void setup_walls(Particles& p);

    /// After the particles moved (the predictor): rebuilds if needed, else refreshes the
    /// ghosts. Returns true when it rebuilt.
    bool update(Particles& p);
    /// Unconditional rebuild at the current positions.
    void rebuild(Particles& p);
    /// Rebuild from saved reference positions (a restart): the same lists, pair order and
    /// ghosts as the run that saved them. Positions must be those at the saved step.
    void rebuild_from_reference(Particles& p, const std::vector<double>& x_ref,
                                const std::vector<double>& y_ref);
    /// Copies positions and velocities of originals into their grain ghosts.
    void refresh_ghosts(Particles& p) const;
    /// Adds the forces and torques gathered on grain ghosts to their originals.
    void fold_ghost_forces(Particles& p) const;

    const PairList& grain_pairs() const { return grain_pairs_; }
    const PairList& wall_pairs() const { return wall_pairs_; }
    /// The gather index of the current lists (p: the particles they were built for),
    /// built on the first call after a rebuild (serial; call it outside parallel regions).
    const ContactIndex& contact_index(const Particles& p) const;
    const std::vector<double>& x_ref() const { return x_ref_; }
    const std::vector<double>& y_ref() const { return y_ref_; }
    std::int64_t rebuilds() const { return rebuilds_; }
    void set_rebuilds(std::int64_t n) { rebuilds_ = n; }
    double reach() const { return reach_; }
    double skin() const { return skin_; }

  private:
    bool needs_rebuild(const Particles& p) const;
    void wrap_grains(Particles& p) const;
    void make_grain_ghosts(Particles& p) const;
    void build_lists(const Particles& p);
    void build_contact_index(const Particles& p) const;

    double length_, skin_, reach_;
    PairList grain_pairs_, wall_pairs_;
    mutable ContactIndex index_;  // lazily built from the lists (contact_index)
    mutable bool index_valid_ = false;
    mutable std::vector<std::uint32_t> index_fill_;  // scratch of the index build
    CellGrid grid_;       // mobile grains and grain ghosts, rebuilt with the lists
    CellGrid wall_grid_;  // wall grains and wall ghosts: static, built once
    bool wall_grid_valid_ = false;
    std::pair<std::size_t, std::size_t> wall_grid_key_{0, 0};  // (n_local, ghost begin)
    std::vector<double> x_ref_, y_ref_;   // owned-grain positions at the last rebuild
    std::vector<std::uint32_t> scratch_;  // partners of one particle during a build
    std::int64_t rebuilds_ = 0;
};

}  // namespace granpipe
