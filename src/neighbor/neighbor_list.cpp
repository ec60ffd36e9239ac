#include "neighbor/neighbor_list.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <span>

#include "core/parallel_errors.hpp"
#include "core/parallel_range.hpp"
#include "state/vector_clones.hpp"

namespace granpipe {

namespace {
/// Most periods a grain may be wrapped by at once (far below the range of the image count).
constexpr double kMaxWrapTurns = 0x1p52;
}  // namespace

NeighborList::NeighborList(double length_m, double skin_m, double max_radius_m)
    : length_(length_m), skin_(skin_m), reach_(2.0 * max_radius_m + skin_m) {}

double NeighborList::overhang_allowance(std::size_t n_grains) const {
    const std::size_t slabs = slab_count(n_grains, length_, reach_, grains_per_slab_);
    if (slabs < 2) return 0.0;  // nothing to save: one slab is never reordered
    return 0.5 * (length_ / static_cast<double>(slabs) - reach_);
}

void NeighborList::setup_walls(Particles& p) {
    wall_grid_valid_ = false;
    wall_overhang_ = overhang_allowance(p.n_grains);
    // Wall images across the seam for the grain ghosts' and the overhanging grains' reach.
    std::vector<std::uint32_t> near_seam;
    for (std::size_t w = p.n_grains; w < p.n_local(); ++w) {
        if (p.x[w] < reach_ + wall_overhang_) near_seam.push_back(static_cast<std::uint32_t>(w));
    }
    p.resize_ghosts(near_seam.size(), 0);
    for (std::vector<double>* f : {&p.fx, &p.fy, &p.torque}) {
        std::fill(f->begin() + static_cast<std::ptrdiff_t>(p.n_grains), f->end(), 0.0);
    }
    for (std::size_t k = 0; k < near_seam.size(); ++k) {
        const std::size_t g = p.ghost_begin() + k, o = near_seam[k];
        p.x[g] = p.x[o] + length_;
        p.y[g] = p.y[o];
        p.vx[g] = p.vy[g] = p.omega[g] = 0.0;
        p.radius[g] = p.radius[o];
        p.mass[g] = p.mass[o];
        p.ghost_owner[g] = static_cast<std::uint32_t>(o);
    }
}

namespace {

/// Positions and velocities of the grain ghosts [b, e) from their originals.
GRANPIPE_VECTOR_CLONES
void copy_to_ghosts(std::size_t b, std::size_t e, const std::uint32_t* __restrict owner,
                    double length, double* x, double* y, double* vx, double* vy, double* omega) {
    for (std::size_t g = b; g < e; ++g) {
        const std::size_t o = owner[g];
        x[g] = x[o] + length;
        y[g] = y[o];
        vx[g] = vx[o];
        vy[g] = vy[o];
        omega[g] = omega[o];
    }
}

}  // namespace

DisplacementBounds NeighborList::displacement_since_rebuild(const double* x, const double* y,
                                                            std::size_t b, std::size_t e) const {
    return displacement_bounds(x, y, x_ref_.data() + b, y_ref_.data() + b, e - b);
}

DisplacementBounds NeighborList::displacement_since_rebuild(const Particles& p) {
    if (x_ref_.size() != p.n_grains) return {};
    // One slot per chunk of parallel_range (at most one chunk per thread).
    const auto threads = static_cast<std::size_t>(omp_get_max_threads());
    if (thread_moves_.size() < threads) thread_moves_.resize(threads);
    std::atomic<std::size_t> used{0};
    parallel_range(p.n_grains, [&](std::size_t b, std::size_t e) {
        thread_moves_[used.fetch_add(1)] =
            displacement_since_rebuild(p.x.data() + b, p.y.data() + b, b, e);
    });
    DisplacementBounds all;
    for (std::size_t k = 0; k < used.load(); ++k)
        all.merge(thread_moves_[k]);  // exact in any order
    return all;
}

void NeighborList::wrap_grains(Particles& p) const {
    // Grains past x = L stay in the last slab while they overhang by less than the
    // allowance; once one is past it, all of them are wrapped at once.
    const double overhang = std::min(wall_overhang_, overhang_allowance(p.n_grains));
    std::atomic<bool> beyond{false};
    if (overhang > 0.0) {
        parallel_range(p.n_grains, [&](std::size_t b, std::size_t e) {
            bool any = false;
            for (std::size_t i = b; i < e; ++i) any |= p.x[i] >= length_ + overhang;
            if (any) beyond.store(true, std::memory_order_relaxed);
        });
    }
    const double upper = beyond.load() ? length_ : length_ + overhang;
    parallel_range(p.n_grains, [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) {
            if (p.x[i] >= 0.0 && p.x[i] < upper) continue;
            const double turns = std::floor(p.x[i] / length_);
            // A NaN, or a position no image count can hold, is left for the run's checks
            // to report (converting it to an integer would be undefined).
            if (!(std::fabs(turns) < kMaxWrapTurns)) continue;
            p.x[i] -= turns * length_;
            if (p.x[i] >= length_) p.x[i] -= length_;  // round-off at the upper edge
            p.image[i] += static_cast<std::int64_t>(turns);
        }
    });
}

void NeighborList::save_reference(const Particles& p) {
    x_ref_.resize(p.n_grains);
    y_ref_.resize(p.n_grains);
    parallel_range(p.n_grains, [&](std::size_t b, std::size_t e) {
        const auto from = static_cast<std::ptrdiff_t>(b), to = static_cast<std::ptrdiff_t>(e);
        std::copy(p.x.begin() + from, p.x.begin() + to, x_ref_.begin() + from);
        std::copy(p.y.begin() + from, p.y.begin() + to, y_ref_.begin() + from);
    });
}

void NeighborList::make_grain_ghosts(Particles& p) {
    // Ghosts of the grains within reach of x = 0, and of the overhanging grains' reach.
    // The grains are sorted into slabs (key_start_): the overhanging ones are all in the
    // last slab, and the ghosts' originals all in slab 0 (ghost_reach_ is below the slab
    // width: overhang_allowance), so only the two ends of the ring are read.
    const std::size_t first_end = key_start_[2], last_begin = key_start_[key_start_.size() - 3];
    double beyond = 0.0;
    for (std::size_t i = last_begin; i < p.n_grains; ++i)
        beyond = std::max(beyond, p.x[i] - length_);
    ghost_reach_ = reach_ + beyond;
    // One predicate counts and fills: `!(x < reach)` is not `x >= reach` for a NaN, and a
    // count by one with a fill by the other wrote past the ghost slots.
    const auto has_ghost = [&](std::size_t i) { return p.x[i] < ghost_reach_; };
    std::size_t count = 0;
    for (std::size_t i = 0; i < first_end; ++i) count += has_ghost(i) ? 1 : 0;
    p.resize_ghosts(p.n_wall_ghosts, count);
    std::size_t g = p.grain_ghost_begin();
    for (std::size_t i = 0; i < first_end; ++i) {
        if (!has_ghost(i)) continue;
        p.ghost_owner[g] = static_cast<std::uint32_t>(i);
        p.radius[g] = p.radius[i];
        p.mass[g] = p.mass[i];
        ++g;
    }
    refresh_ghosts(p);
}

void NeighborList::refresh_ghosts(Particles& p) const {
    copy_to_ghosts(p.grain_ghost_begin(), p.n_total(), p.ghost_owner.data(), length_, p.x.data(),
                   p.y.data(), p.vx.data(), p.vy.data(), p.omega.data());
}

void NeighborList::fold_ghost_forces(Particles& p) const {
    for (std::size_t g = p.grain_ghost_begin(); g < p.n_total(); ++g) {
        const std::size_t o = p.ghost_owner[g];
        p.fx[o] += p.fx[g];
        p.fy[o] += p.fy[g];
        p.torque[o] += p.torque[g];
    }
}

void NeighborList::sort_into_slabs(Particles& p) {
    const std::size_t slabs = slab_count(p.n_grains, length_, reach_, grains_per_slab_);
    slab_width_ = length_ / static_cast<double>(slabs);
    if (slab_sort_order(p.x, p.n_grains, slabs, slab_width_, reach_, order_, key_start_,
                        slab_sort_)) {
        reorder_grains(p, order_, reorder_scratch_);
    }
}

void NeighborList::rebuild(Particles& p) {
    const auto t0 = rebuild_seconds_ ? std::chrono::steady_clock::now()
                                     : std::chrono::steady_clock::time_point{};
    if (history_.kept) save_pair_contacts(p, grain_pairs_, wall_pairs_, history_, carry_.saved);
    wrap_grains(p);
    sort_into_slabs(p);
    make_grain_ghosts(p);
    build_lists(p);
    if (history_.kept) {
        restore_pair_contacts(p, grain_pairs_, wall_pairs_, carry_.saved, history_, carry_);
    }
    save_reference(p);
    ++rebuilds_;
    if (rebuild_seconds_) {
        *rebuild_seconds_ +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
}

void NeighborList::rebuild_from_reference(Particles& p, const std::vector<double>& x_ref,
                                          const std::vector<double>& y_ref) {
    if (history_.kept) save_pair_contacts(p, grain_pairs_, wall_pairs_, history_, carry_.saved);
    // The lists depend only on the positions at the rebuild; swap them in, build, swap back.
    std::vector<double> x_now(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(p.n_grains));
    std::vector<double> y_now(p.y.begin(), p.y.begin() + static_cast<std::ptrdiff_t>(p.n_grains));
    std::copy(x_ref.begin(), x_ref.end(), p.x.begin());
    std::copy(y_ref.begin(), y_ref.end(), p.y.begin());
    // The saved state is in the slab order of its reference positions: no reordering,
    // unless the state was written by another build (then grains and x_now move together).
    sort_into_slabs(p);
    if (!order_.empty()) {
        std::vector<double> scratch;
        reorder_array(x_now, order_, scratch);
        reorder_array(y_now, order_, scratch);
    }
    make_grain_ghosts(p);
    build_lists(p);
    if (history_.kept) {
        restore_pair_contacts(p, grain_pairs_, wall_pairs_, carry_.saved, history_, carry_);
    }
    save_reference(p);
    std::copy(x_now.begin(), x_now.end(), p.x.begin());
    std::copy(y_now.begin(), y_now.end(), p.y.begin());
    refresh_ghosts(p);
}

SavedContacts NeighborList::saved_contacts(const Particles& p) const {
    SavedContacts saved;
    if (!history_.kept) return saved;
    save_pair_contacts(p, grain_pairs_, wall_pairs_, history_, saved);
    // By pair: the form does not depend on the order of the grains in the store.
    std::sort(saved.grain_pairs.begin(), saved.grain_pairs.end(), ContactRecord::by_pair);
    std::sort(saved.wall_pairs.begin(), saved.wall_pairs.end(), ContactRecord::by_pair);
    saved.flat_walls = history_.flat_walls;
    return saved;
}

void NeighborList::load_contacts(const Particles& p, const SavedContacts& saved) const {
    // Nothing saved: a law without history keeps none (one with history starts at zero).
    if (saved.grain_pairs.empty() && saved.wall_pairs.empty() && saved.flat_walls.empty()) return;
    history_.kept = true;
    restore_pair_contacts(p, grain_pairs_, wall_pairs_, saved, history_, carry_);
    if (!saved.flat_walls.empty()) history_.flat_walls = saved.flat_walls;
}

namespace {

/// Lowest and highest y of the particles in [a.begin, a.end) and [b.begin, b.end).
std::pair<double, double> y_extent(const Particles& p, CellGrid::Range a, CellGrid::Range b) {
    double lo = 0.0, hi = 0.0;
    bool any = false;
    for (const CellGrid::Range& r : {a, b}) {
        for (std::size_t k = r.begin; k < r.end; ++k) {
            lo = any ? std::min(lo, p.y[k]) : p.y[k];
            hi = any ? std::max(hi, p.y[k]) : p.y[k];
            any = true;
        }
    }
    return {lo, hi + 1e-12};
}

/// The store's centres and radii, read by the search.
struct Centres {
    const double* __restrict x, * __restrict y, * __restrict radius;
};

/// The members k of `grid` in the 3 x 3 cells around particle a with keep(k) that are
/// closer to it than r_a + r_k + skin, in increasing index order, in found[0, count);
/// returns count. Branch-free: every candidate is written, and the count advances when it
/// qualifies (about a third do, in no predictable pattern).
template <class Keep>
std::size_t near_members(const CellGrid& grid, const Centres& c, std::size_t a, double skin,
                         std::vector<std::uint32_t>& found, Keep keep) {
    const double ax = c.x[a], ay = c.y[a], ar = c.radius[a];
    CellGrid::Slots runs[3];
    const int n_runs = grid.neighbourhood(grid.cell_x(ax), grid.cell_y(ay), runs);
    std::size_t candidates = 0;
    for (int r = 0; r < n_runs; ++r) candidates += runs[r].end - runs[r].begin;
    if (found.size() < candidates) found.resize(candidates);  // grows to the densest spot, once
    const std::uint32_t* __restrict member = grid.members();
    std::uint32_t* __restrict out = found.data();
    std::size_t count = 0;
    for (int r = 0; r < n_runs; ++r) {
        for (std::uint32_t slot = runs[r].begin; slot < runs[r].end; ++slot) {
            const std::uint32_t k = member[slot];
            const double dx = ax - c.x[k], dy = ay - c.y[k];
            const double reach = ar + c.radius[k] + skin;
            out[count] = k;
            count += static_cast<std::size_t>((dx * dx + dy * dy < reach * reach) & keep(k));
        }
    }
    // Insertion sort: a handful of partners, most of them already in order.
    for (std::size_t q = 1; q < count; ++q) {
        const std::uint32_t v = out[q];
        std::size_t r = q;
        for (; r > 0 && out[r - 1] > v; --r) out[r] = out[r - 1];
        out[r] = v;
    }
    return count;
}

/// Appends the pairs (i, found[k]) for k < count.
void append_partners(PairList& list, std::uint32_t i, const std::vector<std::uint32_t>& found,
                     std::size_t count) {
    list.i.insert(list.i.end(), count, i);
    list.j.insert(list.j.end(), found.begin(), found.begin() + static_cast<std::ptrdiff_t>(count));
}

}  // namespace

void NeighborList::build_lists(const Particles& p) {
    // Two grids with cells at least `reach` wide: one of the mobile grains and their
    // ghosts (rebuilt every time), one of the wall grains and their images (built once:
    // walls never move, and in a rough pipe they are two thirds of the particles). A pair
    // is listed when it is closer than r_a + r_b + skin, whichever grid found it, so the
    // lists are exactly those of a single grid over all particles.
    const std::size_t n = p.n_total();
    const std::size_t grains_end = p.n_grains, walls_end = p.n_local();
    const std::size_t wall_ghosts_end = p.grain_ghost_begin();
    const CellGrid::Range grains{0, grains_end}, grain_ghosts{wall_ghosts_end, n};
    const CellGrid::Range walls{grains_end, walls_end}, wall_ghosts{walls_end, wall_ghosts_end};
    {
        const auto [y_lo, y_hi] = y_extent(p, grains, grain_ghosts);
        grid_.build(p.x, p.y, grains, grain_ghosts, -reach_, length_ + ghost_reach_, y_lo, y_hi,
                    reach_);
    }
    if (!wall_grid_valid_ || wall_grid_key_ != std::pair{walls_end, wall_ghosts_end}) {
        const auto [y_lo, y_hi] = y_extent(p, walls, wall_ghosts);
        wall_grid_.build(p.x, p.y, walls, wall_ghosts, -reach_, length_ + reach_ + wall_overhang_,
                         y_lo, y_hi, reach_);
        wall_grid_key_ = {walls_end, wall_ghosts_end};
        wall_grid_valid_ = true;
    }
    // The pairs of particles [b, e), appended to `grain` and `wall` (both grouped by
    // increasing i). The order of the pairs of one particle must not depend on the cell
    // layout: its partners are sorted by index, so a restart (or another grid) rebuilds
    // identical lists.
    const Centres centres{p.x.data(), p.y.data(), p.radius.data()};
    const auto ghosts = static_cast<std::uint32_t>(wall_ghosts_end);
    auto list_range = [&](std::size_t b, std::size_t e, PairList& grain, PairList& wall,
                          std::vector<std::uint32_t>& found) {
        for (std::size_t i = b; i < e; ++i) {
            const auto ii = static_cast<std::uint32_t>(i);
            if (i < grains_end) {
                // Each grain pair once (from its lower index), every pair with a ghost.
                const std::size_t count =
                    near_members(grid_, centres, i, skin_, found,
                                 [=](std::uint32_t k) { return (k > ii) | (k >= ghosts); });
                append_partners(grain, ii, found, count);
            }
            // A grain ghost meets wall grains only (wall images meet its original).
            const std::uint32_t wall_limit =
                i < grains_end ? UINT32_MAX : static_cast<std::uint32_t>(walls_end);
            const std::size_t count = near_members(wall_grid_, centres, i, skin_, found,
                                                   [=](std::uint32_t k) { return k < wall_limit; });
            append_partners(wall, ii, found, count);
        }
    };
    // The owned grains cut into chunks, the grain ghosts (few: those within reach of
    // x = 0) appended to the last. The threads take the chunks as they come free, so a
    // thread slowed down by the machine takes fewer; the chunks' lists concatenated in
    // order are the same lists for any thread count and any assignment.
    const int threads = grains_end < kParallelMinElements ? 1 : omp_get_max_threads();
    const std::size_t chunks = threads == 1
                                   ? 1
                                   : std::max(kChunksPerThread * static_cast<std::size_t>(threads),
                                              grains_end / kGrainsPerChunk);
    chunks_.resize(chunks);
    chunk_begin_.resize(chunks + 1);
    ParallelErrors errors;  // a list that cannot grow (bad_alloc) is rethrown here
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (threads > 1)
    for (std::size_t k = 0; k < chunks; ++k) {
        errors.run([&] {
            Chunk& c = chunks_[k];
            c.grain.clear();
            c.wall.clear();
            list_range(grains_end * k / chunks, grains_end * (k + 1) / chunks, c.grain, c.wall,
                       c.found);
            if (k + 1 == chunks) list_range(wall_ghosts_end, n, c.grain, c.wall, c.found);
        });
    }
    errors.rethrow_first();
    // The chunks' lists concatenated in order, in parallel (at 6e5 grains the lists are
    // about 9 MB).
    chunk_begin_[0] = {0, 0};
    for (std::size_t k = 0; k < chunks; ++k) {
        chunk_begin_[k + 1] = {chunk_begin_[k][0] + chunks_[k].grain.size(),
                               chunk_begin_[k][1] + chunks_[k].wall.size()};
    }
    grain_pairs_.resize_with_headroom(chunk_begin_[chunks][0]);
    wall_pairs_.resize_with_headroom(chunk_begin_[chunks][1]);
    auto copy_list = [](const PairList& from, PairList& to, std::size_t at) {
        std::copy(from.i.begin(), from.i.end(), to.i.begin() + static_cast<std::ptrdiff_t>(at));
        std::copy(from.j.begin(), from.j.end(), to.j.begin() + static_cast<std::ptrdiff_t>(at));
    };
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (threads > 1)
    for (std::size_t k = 0; k < chunks; ++k) {
        errors.run([&] {
            copy_list(chunks_[k].grain, grain_pairs_, chunk_begin_[k][0]);
            copy_list(chunks_[k].wall, wall_pairs_, chunk_begin_[k][1]);
        });
    }
    errors.rethrow_first();
    build_slab_ranges(slabs_, key_start_, p.n_grains, slab_width_, grain_pairs_, wall_pairs_);
}

}  // namespace granpipe
