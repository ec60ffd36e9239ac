#include "neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace granpipe {

NeighborList::NeighborList(double length_m, double skin_m, double max_radius_m)
    : length_(length_m), skin_(skin_m), reach_(2.0 * max_radius_m + skin_m) {}

void NeighborList::setup_walls(Particles& p) const {
    std::vector<std::uint32_t> near_seam;
    for (std::size_t w = p.n_grains; w < p.n_local(); ++w) {
        if (p.x[w] < reach_) near_seam.push_back(static_cast<std::uint32_t>(w));
    }
    p.resize_ghosts(near_seam.size(), 0);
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

bool NeighborList::needs_rebuild(const Particles& p) const {
    if (x_ref_.size() != p.n_grains) return true;
    const double limit2 = 0.25 * skin_ * skin_;
    double max2 = 0.0;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        const double dx = p.x[i] - x_ref_[i];
        const double dy = p.y[i] - y_ref_[i];
        max2 = std::max(max2, dx * dx + dy * dy);
    }
    return max2 > limit2;
}

bool NeighborList::update(Particles& p) {
    if (needs_rebuild(p)) {
        rebuild(p);
        return true;
    }
    refresh_ghosts(p);
    return false;
}

void NeighborList::wrap_grains(Particles& p) const {
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        if (p.x[i] >= 0.0 && p.x[i] < length_) continue;
        const double turns = std::floor(p.x[i] / length_);
        p.x[i] -= turns * length_;
        if (p.x[i] >= length_) p.x[i] -= length_;  // round-off at the upper edge
        p.image[i] += static_cast<std::int64_t>(turns);
    }
}

void NeighborList::make_grain_ghosts(Particles& p) const {
    std::size_t count = 0;
    for (std::size_t i = 0; i < p.n_grains; ++i) count += p.x[i] < reach_ ? 1 : 0;
    p.resize_ghosts(p.n_wall_ghosts, count);
    std::size_t g = p.grain_ghost_begin();
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        if (p.x[i] >= reach_) continue;
        p.ghost_owner[g] = static_cast<std::uint32_t>(i);
        p.radius[g] = p.radius[i];
        p.mass[g] = p.mass[i];
        ++g;
    }
    refresh_ghosts(p);
}

void NeighborList::refresh_ghosts(Particles& p) const {
    for (std::size_t g = p.grain_ghost_begin(); g < p.n_total(); ++g) {
        const std::size_t o = p.ghost_owner[g];
        p.x[g] = p.x[o] + length_;
        p.y[g] = p.y[o];
        p.vx[g] = p.vx[o];
        p.vy[g] = p.vy[o];
        p.omega[g] = p.omega[o];
    }
}

void NeighborList::fold_ghost_forces(Particles& p) const {
    for (std::size_t g = p.grain_ghost_begin(); g < p.n_total(); ++g) {
        const std::size_t o = p.ghost_owner[g];
        p.fx[o] += p.fx[g];
        p.fy[o] += p.fy[g];
        p.torque[o] += p.torque[g];
    }
}

void NeighborList::rebuild(Particles& p) {
    wrap_grains(p);
    make_grain_ghosts(p);
    build_lists(p);
    x_ref_.assign(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(p.n_grains));
    y_ref_.assign(p.y.begin(), p.y.begin() + static_cast<std::ptrdiff_t>(p.n_grains));
    ++rebuilds_;
}

void NeighborList::rebuild_from_reference(Particles& p, const std::vector<double>& x_ref,
                                          const std::vector<double>& y_ref) {
    // The lists depend only on the positions at the rebuild; swap them in, build, swap back.
    std::vector<double> x_now(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(p.n_grains));
    std::vector<double> y_now(p.y.begin(), p.y.begin() + static_cast<std::ptrdiff_t>(p.n_grains));
    std::copy(x_ref.begin(), x_ref.end(), p.x.begin());
    std::copy(y_ref.begin(), y_ref.end(), p.y.begin());
    make_grain_ghosts(p);
    build_lists(p);
    std::copy(x_now.begin(), x_now.end(), p.x.begin());
    std::copy(y_now.begin(), y_now.end(), p.y.begin());
    refresh_ghosts(p);
    x_ref_ = x_ref;
    y_ref_ = y_ref;
}

void NeighborList::build_lists(const Particles& p) {
    const std::size_t n = p.n_total();
    double y_lo = 0.0, y_hi = 0.0;
    if (n > 0) {
        const auto [lo, hi] = std::minmax_element(p.y.begin(), p.y.begin() + static_cast<std::ptrdiff_t>(n));
        y_lo = *lo;
        y_hi = *hi + 1e-12;
    }
    grid_.build(p.x, p.y, n, -reach_, length_ + reach_, y_lo, y_hi, reach_);
    grain_pairs_.clear();
    wall_pairs_.clear();

    const std::size_t grains_end = p.n_grains, walls_end = p.n_local();
    const std::size_t wall_ghosts_end = p.grain_ghost_begin();
    auto close = [&](std::size_t a, std::size_t b) {
        const double dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b];
        const double reach = p.radius[a] + p.radius[b] + skin_;
        return dx * dx + dy * dy < reach * reach;
    };
    auto scan = [&](std::size_t a, auto&& accept) {
        const int cx = grid_.cell_x(p.x[a]), cy = grid_.cell_y(p.y[a]);
        for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, grid_.nx() - 1); ++ix) {
            for (int iy = std::max(cy - 1, 0); iy <= std::min(cy + 1, grid_.ny() - 1); ++iy) {
                for (std::uint32_t b : grid_.cell(ix, iy)) accept(b);
            }
        }
    };
    // The order of the pairs of one grain must not depend on the cell layout beyond the
    // positions, so that a restart rebuilds identical lists; cells are visited in a fixed
    // order and cell members are in index order, which is enough.
    std::vector<std::uint32_t>& found = scratch_;
    for (std::size_t i = 0; i < grains_end; ++i) {
        const auto ii = static_cast<std::uint32_t>(i);
        found.clear();
        scan(i, [&](std::uint32_t b) {
            const bool partner = (b > i && b < grains_end) || b >= wall_ghosts_end;
            if (partner && close(i, b)) found.push_back(b);
        });
        std::sort(found.begin(), found.end());
        for (std::uint32_t b : found) grain_pairs_.push(ii, b);
        found.clear();
        scan(i, [&](std::uint32_t b) {
            const bool wall = b >= grains_end && b < wall_ghosts_end;
            if (wall && close(i, b)) found.push_back(b);
        });
        std::sort(found.begin(), found.end());
        for (std::uint32_t b : found) wall_pairs_.push(ii, b);
    }
    for (std::size_t g = wall_ghosts_end; g < n; ++g) {
        found.clear();
        scan(g, [&](std::uint32_t b) {
            const bool wall = b >= grains_end && b < walls_end;
            if (wall && close(g, b)) found.push_back(b);
        });
        std::sort(found.begin(), found.end());
        for (std::uint32_t b : found) wall_pairs_.push(static_cast<std::uint32_t>(g), b);
    }
    build_contact_index(p);
}

void NeighborList::build_contact_index(const Particles& p) {
    const std::size_t n = p.n_total();
    // Offsets of rows in a list grouped by increasing i: counting, then a prefix sum.
    auto row_offsets = [n](const std::vector<std::uint32_t>& keys, std::vector<std::uint32_t>& begin) {
        begin.assign(n + 1, 0);
        for (std::uint32_t k : keys) ++begin[k + 1];
        for (std::size_t m = 0; m < n; ++m) begin[m + 1] += begin[m];
    };
    row_offsets(grain_pairs_.i, index_.own_begin);
    row_offsets(wall_pairs_.i, index_.wall_begin);
    row_offsets(grain_pairs_.j, index_.incoming_begin);
    // Pairs by partner j, in increasing pair order (a stable counting sort).
    index_.incoming.resize(grain_pairs_.size());
    scratch_.assign(index_.incoming_begin.begin(), index_.incoming_begin.end() - 1);
    for (std::size_t k = 0; k < grain_pairs_.size(); ++k) {
        index_.incoming[scratch_[grain_pairs_.j[k]]++] = static_cast<std::uint32_t>(k);
    }
    index_.ghost_of.assign(p.n_grains, ContactIndex::kNoGhost);
    for (std::size_t g = p.grain_ghost_begin(); g < n; ++g) {
        index_.ghost_of[p.ghost_owner[g]] = static_cast<std::uint32_t>(g);
    }
}

}  // namespace granpipe
