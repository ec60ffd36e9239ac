// Verlet lists with a skin over a cell grid, periodic along x through ghost particles.
//
// A rebuild (i) wraps the grains into [0, L), (ii) sorts them into slabs along the axis
// (neighbor/slab_partition.hpp; large systems only), (iii) makes a ghost at x + L of every
// grain with x < reach (reach = largest contact distance + skin), (iv) lists every pair
// closer than r_i + r_j + skin, each exactly once:
//   grain pairs: owned grain i with owned grain j > i, or with any grain ghost;
//   wall pairs:  owned grain with wall grain or wall ghost; grain ghost with wall grain.
// With several slabs, a grain that crossed x = L is not wrapped at once: wrapped, it would
// move from the last slab to the first, and every grain between would move up one place
// in the store (the reorder would then move nearly all of them). It stays in the last
// slab, at x in [L, L + seam_overhang()), until one grain is past the allowance; then all
// of them are wrapped together. The ghosts then cover x < reach + the deepest overhang,
// and the wall images the allowance (half a slab less reach: ghosts stay in slab 0).
// Between rebuilds, ghosts follow their originals and the lists stay valid while the
// grains' displacements since the rebuild stay within the bounds of
// neighbor/displacement_bounds.hpp (relative to the walls and to each other).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "neighbor/cell_grid.hpp"
#include "neighbor/contact_carry.hpp"
#include "neighbor/displacement_bounds.hpp"
#include "neighbor/pair_list.hpp"
#include "neighbor/slab_partition.hpp"
#include "state/contact_history.hpp"
#include "state/grain_order.hpp"
#include "state/particles.hpp"

namespace granpipe {

class NeighborList {
  public:
    /// length_m: periodic length L; skin_m: Verlet skin; max_radius_m: largest radius of
    /// any particle, which sets the ghost reach and the cell size.
    NeighborList(double length_m, double skin_m, double max_radius_m);

    /// Makes the static ghosts of the wall grains, and sets the force entries of the wall
    /// grains and their images to zero (no force sum writes them). Call before the first
    /// rebuild, and again whenever the walls or the store were changed from outside.
    void setup_walls(Particles& p);

    /// True when the lists may miss a contact once the grains have moved by displacements
    /// within `moved` since the last rebuild (or the grains changed in number).
    bool stale(const Particles& p, const DisplacementBounds& moved) const {
        return x_ref_.size() != p.n_grains || moved.stale(skin_);
    }
    /// Bounds of the displacements since the last rebuild of the grains [b, e), grain
    /// b + k being at (x[k], y[k]).
    DisplacementBounds displacement_since_rebuild(const double* x, const double* y, std::size_t b,
                                                  std::size_t e) const;
    /// The same for every owned grain at its position in the store (in parallel for large
    /// systems; allocates only when the thread count grows). Empty when the grains changed
    /// in number since the last rebuild (stale() then says so).
    DisplacementBounds displacement_since_rebuild(const Particles& p);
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

    /// The history of the listed contacts (docs/model.md, "Contact history"), aligned with
    /// the lists and carried by every rebuild once a law keeps it. The force sum, which
    /// reads the lists const, advances it: it is the contacts' state, not the lists'.
    ContactHistory& contact_history() const { return history_; }
    /// The nonzero histories keyed by their pairs' identities, and the flat walls' (a
    /// checkpoint's form); empty for a law without history.
    SavedContacts saved_contacts(const Particles& p) const;
    /// Puts saved histories back onto the current lists (a restart, after
    /// rebuild_from_reference); the history is kept from then on.
    void load_contacts(const Particles& p, const SavedContacts& saved) const;

    const PairList& grain_pairs() const { return grain_pairs_; }
    const PairList& wall_pairs() const { return wall_pairs_; }
    /// The slabs of the current lists: grain ranges and pair ranges per slab.
    const SlabPartition& slabs() const { return slabs_; }
    /// The reordering of the owned grains done by the last rebuild: the grain now at k was
    /// at last_order()[k]. Empty when the last rebuild kept the order. A caller keeping
    /// per-grain arrays outside the store applies it too.
    std::span<const std::uint32_t> last_order() const { return order_; }
    /// Grains per slab aimed at (default kGrainsPerSlab); takes effect at the next rebuild.
    /// It sets the sum order of the forces, so it belongs to the system, never to the
    /// thread count.
    void set_grains_per_slab(std::size_t n) { grains_per_slab_ = n; }
    const std::vector<double>& x_ref() const { return x_ref_; }
    const std::vector<double>& y_ref() const { return y_ref_; }
    std::int64_t rebuilds() const { return rebuilds_; }
    void set_rebuilds(std::int64_t n) { rebuilds_ = n; }
    /// Adds the wall-clock seconds of every rebuild to *seconds from now on (the bench's
    /// time split, engine/step_probe.hpp); nullptr: no clock is read.
    void time_rebuilds(double* seconds) { rebuild_seconds_ = seconds; }
    double reach() const { return reach_; }
    /// How far past x = L a grain may stay unwrapped, in the last slab (0 for one slab).
    double seam_overhang() const { return wall_overhang_; }
    double skin() const { return skin_; }

  private:
    void wrap_grains(Particles& p) const;
    void make_grain_ghosts(Particles& p);
    /// How far past x = L a grain may stay in the last slab (0 for one slab).
    double overhang_allowance(std::size_t n_grains) const;
    void sort_into_slabs(Particles& p);
    void build_lists(const Particles& p);
    void save_reference(const Particles& p);  // x_ref_, y_ref_ = the grains' positions

    double length_, skin_, reach_;
    double wall_overhang_ = 0.0;  // the allowance the wall images cover (setup_walls)
    double ghost_reach_ = 0.0;    // grain ghosts are made of the grains with x below this
    PairList grain_pairs_, wall_pairs_;
    std::size_t grains_per_slab_ = kGrainsPerSlab;
    double slab_width_ = 0.0;               // set by sort_into_slabs
    std::vector<std::uint32_t> key_start_;  // slab ranges found by the sort (slab_sort_order)
    SlabPartition slabs_;
    std::vector<std::uint32_t> order_;  // reordering of the last rebuild (last_order)
    CountingSort slab_sort_;            // of the grains into slabs
    ReorderScratch reorder_scratch_;
    CellGrid grid_;       // mobile grains and grain ghosts, rebuilt with the lists
    CellGrid wall_grid_;  // wall grains and wall ghosts: static, built once
    bool wall_grid_valid_ = false;
    std::pair<std::size_t, std::size_t> wall_grid_key_{0, 0};  // (n_local, ghost begin)
    std::vector<double> x_ref_, y_ref_;  // owned-grain positions at the last rebuild
    // A run of grains of a list build, taken by whichever thread comes free first, on
    // cache lines of its own: a thread appends to its chunk's lists at every pair (two
    // chunks on one line made two threads no faster than one).
    struct alignas(128) Chunk {
        PairList grain, wall;
        std::vector<std::uint32_t> found;  // partners of one particle
    };
    // With several threads: at least this many chunks per thread, and chunks of at most
    // about this many grains (enough chunks to even out threads of unequal speed).
    static constexpr std::size_t kChunksPerThread = 4;
    static constexpr std::size_t kGrainsPerChunk = 8192;
    std::vector<Chunk> chunks_;
    std::vector<std::array<std::size_t, 2>> chunk_begin_;  // first grain pair, wall pair
    std::vector<DisplacementBounds> thread_moves_;  // per thread, of displacement_since_rebuild
    std::int64_t rebuilds_ = 0;
    double* rebuild_seconds_ = nullptr;  // time_rebuilds
    mutable ContactHistory history_;     // contact_history()
    mutable ContactCarry carry_;         // the scratch of carrying history_ through a rebuild
};

}  // namespace granpipe
