#include "geometry/initial_state_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace granpipe {

namespace {

[[noreturn]] void refuse(const std::string& where, const std::string& message) {
    throw InputError(fmt::format("{}: {}", where, message));
}

/// x wrapped into [0, L).
double wrapped(double x, double length) {
    double w = x - length * std::floor(x / length);
    return w >= length ? w - length : w;
}

/// The rules each particle must keep on its own.
void check_particle(const ParticleRecord& p, const PipeShape& pipe, double r_max,
                    const std::string& where) {
    const double L = pipe.length_m, D = pipe.width_m;
    if (!(std::fabs(p.x) <= kMaxPeriodsFromPipe * L))
        refuse(where, fmt::format("x = {} m is more than {:g} pipe lengths (pipe.length_m = {} "
                                  "m) from the pipe",
                                  p.x, kMaxPeriodsFromPipe, L));
    if (!(r_max <= kMaxRadiusRatio * p.radius))
        refuse(where, fmt::format("radius {} m is more than {:g} times smaller than the largest "
                                  "radius in the state, {} m",
                                  p.radius, kMaxRadiusRatio, r_max));
    if (!(4.0 * p.radius < L))
        refuse(where, fmt::format("radius {} m does not fit the pipe's period: it must be below "
                                  "pipe.length_m / 4 = {} m",
                                  p.radius, L / 4.0));
    const double density = p.density > 0.0 ? p.density : pipe.density_kg_m3;
    const double mass = 4.0 / 3.0 * std::numbers::pi * p.radius * p.radius * p.radius * density;
    const double inertia = pipe.inertia_factor * mass * p.radius * p.radius;
    if (!std::isnormal(mass) || !std::isnormal(inertia) || !std::isfinite(1.0 / inertia))
        refuse(where, fmt::format("radius {} m and density {} kg/m^3 give a mass of {} kg and a "
                                  "moment of inertia {} kg m^2 that no double can hold",
                                  p.radius, density, mass, inertia));
    if (p.fixed) {
        if (!(p.y > -D && p.y < 2.0 * D))
            refuse(where, fmt::format("wall grain at y = {} m is more than a pipe width "
                                      "(pipe.width_m = {} m) away from the pipe",
                                      p.y, D));
        return;
    }
    if (!(p.y > 0.0 && p.y < D))
        refuse(where, fmt::format("grain at y = {} m lies outside the pipe: its centre must be "
                                  "between the wall lines y = 0 and y = pipe.width_m = {} m",
                                  p.y, D));
    if (!(2.0 * p.radius < pipe.free_width_m))
        refuse(where, fmt::format("radius {} m: the grain does not fit across the pipe, whose "
                                  "free width is {} m",
                                  p.radius, pipe.free_width_m));
    if (pipe.flat_walls) {
        const double overlap = p.radius - std::min(p.y, D - p.y);
        if (overlap > kMaxInitialOverlapRel * p.radius)
            refuse(where, fmt::format("grain at y = {} m overlaps a flat wall by {:.3g} of its "
                                      "radius (at most {:g})",
                                      p.y, overlap / p.radius, kMaxInitialOverlapRel));
    }
    const double step = pipe.dt_s;
    if (!(std::fabs(p.vx) * step <= p.radius && std::fabs(p.vy) * step <= p.radius))
        refuse(where, fmt::format("velocity ({}, {}) m/s moves the grain by more than its radius "
                                  "in one time step (integration.dt_s = {} s)",
                                  p.vx, p.vy, step));
    if (!(std::fabs(p.omega) * step <= 1.0))
        refuse(where, fmt::format("omega = {} rad/s turns the grain by more than 1 rad in one "
                                  "time step (integration.dt_s = {} s)",
                                  p.omega, step));
}

/// The cells of the overlap search: at least 2 r_max wide, so that two overlapping
/// particles lie in the same or neighbouring cells (periodic in x).
struct Cells {
    double width_x, width_y, y_lo;
    std::uint64_t nx, ny;

    std::uint64_t column(double x) const {
        return std::min(nx - 1, static_cast<std::uint64_t>(x / width_x));
    }
    std::uint64_t row(double y) const {
        const double u = (y - y_lo) / width_y;
        return u <= 0.0 ? 0 : std::min(ny - 1, static_cast<std::uint64_t>(u));
    }
};

Cells make_cells(std::span<const ParticleRecord> ps, double length, double r_max) {
    double y_lo = ps[0].y, y_hi = ps[0].y;
    for (const ParticleRecord& p : ps) {
        y_lo = std::min(y_lo, p.y);
        y_hi = std::max(y_hi, p.y);
    }
    const double cell = 2.0 * r_max;
    // At most about as many cells as particles along each axis: memory stays O(N).
    const auto count = [&](double extent) {
        const double fit = std::floor(extent / cell);
        const double most = static_cast<double>(ps.size()) + 1.0;
        return fit >= 1.0 ? static_cast<std::uint64_t>(std::min(fit, most)) : std::uint64_t{1};
    };
    Cells c{0.0, 0.0, y_lo, count(length), count(y_hi - y_lo)};
    c.width_x = length / static_cast<double>(c.nx);
    c.width_y = std::max(cell, (y_hi - y_lo) / static_cast<double>(c.ny));
    return c;
}

/// The first pair (i, j), i < j, lowest i then lowest j, overlapping by more than the
/// tolerance; walls with walls are not compared (a wall may be built of touching grains).
std::optional<std::pair<std::size_t, std::size_t>> first_overlap(std::span<const ParticleRecord> ps,
                                                                 double length, double r_max) {
    const Cells cells = make_cells(ps, length, r_max);
    std::vector<double> xw(ps.size());
    std::vector<std::pair<std::uint64_t, std::uint32_t>> by_cell(ps.size());
    for (std::size_t k = 0; k < ps.size(); ++k) {
        xw[k] = wrapped(ps[k].x, length);
        by_cell[k] = {cells.column(xw[k]) * cells.ny + cells.row(ps[k].y),
                      static_cast<std::uint32_t>(k)};
    }
    std::sort(by_cell.begin(), by_cell.end());
    std::optional<std::pair<std::size_t, std::size_t>> found;
    for (std::size_t i = 0; i < ps.size() && !found; ++i) {
        const std::uint64_t cx = cells.column(xw[i]), cy = cells.row(ps[i].y);
        std::uint64_t columns[3] = {(cx + cells.nx - 1) % cells.nx, cx, (cx + 1) % cells.nx};
        const std::size_t n_columns = cells.nx >= 3 ? 3 : static_cast<std::size_t>(cells.nx);
        if (cells.nx < 3) columns[0] = 0, columns[1] = 1;
        std::size_t best = ps.size();
        for (std::size_t q = 0; q < n_columns; ++q) {
            const std::uint64_t row_lo = cy > 0 ? cy - 1 : 0;
            const std::uint64_t row_hi = std::min(cells.ny - 1, cy + 1);
            const std::uint64_t key_lo = columns[q] * cells.ny + row_lo;
            const std::uint64_t key_hi = columns[q] * cells.ny + row_hi;
            auto it = std::lower_bound(by_cell.begin(), by_cell.end(),
                                       std::pair<std::uint64_t, std::uint32_t>{key_lo, 0});
            for (; it != by_cell.end() && it->first <= key_hi; ++it) {
                const std::size_t j = it->second;
                if (j <= i || j >= best || (ps[i].fixed && ps[j].fixed)) continue;
                double dx = xw[i] - xw[j];
                dx -= length * std::round(dx / length);
                const double dy = ps[i].y - ps[j].y;
                const double overlap = ps[i].radius + ps[j].radius - std::hypot(dx, dy);
                if (overlap > kMaxInitialOverlapRel * std::min(ps[i].radius, ps[j].radius))
                    best = j;
            }
        }
        if (best < ps.size()) found = std::pair{i, best};
    }
    return found;
}

}  // namespace

void check_initial_state(std::span<const ParticleRecord> particles, const PipeShape& pipe,
                         FunctionRef<std::string(std::size_t)> where) {
    if (particles.empty()) return;
    double r_max = 0.0;
    for (const ParticleRecord& p : particles) r_max = std::max(r_max, p.radius);
    for (std::size_t k = 0; k < particles.size(); ++k)
        check_particle(particles[k], pipe, r_max, where(k));
    if (const auto pair = first_overlap(particles, pipe.length_m, r_max)) {
        const auto [i, j] = *pair;
        const ParticleRecord &a = particles[i], &b = particles[j];
        double dx = wrapped(a.x, pipe.length_m) - wrapped(b.x, pipe.length_m);
        dx -= pipe.length_m * std::round(dx / pipe.length_m);
        const double overlap = a.radius + b.radius - std::hypot(dx, a.y - b.y);
        refuse(
            where(i),
            fmt::format(
                "overlaps the particle at {} by {:.3g} of the smaller radius ({:.3g} m; at most "
                "{:g} of it)",
                where(j), overlap / std::min(a.radius, b.radius), overlap, kMaxInitialOverlapRel));
    }
}

}  // namespace granpipe
