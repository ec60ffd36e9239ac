#include "run/health_check.hpp"

#include <fmt/format.h>

#include <cfloat>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "state/vector_clones.hpp"

namespace granpipe {

namespace {

/// A particle of a contact as the user knows it: a grain by its id, a wall grain by its
/// place among the walls (ghost images by their originals).
std::string describe_particle(const Particles& p, std::size_t k) {
    if (k >= p.n_local()) k = p.ghost_owner[k];
    if (k < p.n_grains) return fmt::format("grain {}", p.id[k]);
    return fmt::format("wall grain {}", k - p.n_grains);
}

/// The lowest id of the grains for which `bad(k)` holds (the grains are stored in slab
/// order; the id is the identity the outputs list them by), or n_grains if none.
template <typename Bad>
std::size_t lowest_id_where(const Particles& p, Bad&& bad) {
    std::size_t found = p.n_grains;
    for (std::size_t k = 0; k < p.n_grains; ++k) {
        if (bad(k) && (found == p.n_grains || p.id[k] < p.id[found])) found = k;
    }
    return found;
}

/// How many of the n grains have a position outside [x_lo, x_hi] x [y_lo, y_hi] or a
/// velocity or spin that is not finite. Comparisons only (NaN fails each), summed without
/// a branch, so the loop vectorises: the check of a healthy state costs a pass over five
/// arrays.
GRANPIPE_VECTOR_CLONES
std::size_t count_outside(const double* __restrict x, const double* __restrict y,
                          const double* __restrict vx, const double* __restrict vy,
                          const double* __restrict omega, std::size_t n, double x_lo, double x_hi,
                          double y_lo, double y_hi) {
    std::size_t bad = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const bool inside = (x[i] >= x_lo) & (x[i] <= x_hi) & (y[i] >= y_lo) & (y[i] <= y_hi) &
                            (std::fabs(vx[i]) <= DBL_MAX) & (std::fabs(vy[i]) <= DBL_MAX) &
                            (std::fabs(omega[i]) <= DBL_MAX);
        bad += inside ? 0 : 1;
    }
    return bad;
}

struct GrainEnergy {
    double total_J = 0.0;           // sum of 1/2 m v^2 + 1/2 I omega^2
    double mass_moment_kg_m = 0.0;  // sum of m X, X unwrapped
};

GrainEnergy grain_energy(const Particles& p, double length_m) {
    GrainEnergy e;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        e.total_J += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) +
                     0.5 * p.omega[i] * p.omega[i] / p.inv_inertia[i];
        e.mass_moment_kg_m += p.mass[i] * (p.x[i] + static_cast<double>(p.image[i]) * length_m);
    }
    return e;
}

}  // namespace

/// The contacts of a state: the deepest overlap relative to the smaller radius, and the
/// elastic energy stored in all of them.
struct HealthCheck::Overlaps {
    double worst_fraction = 0.0;
    double worst_m = 0.0;
    std::size_t a = 0, b = 0;  // the pair (b == a: a flat wall)
    bool worst_is_flat_wall = false;
    double elastic_J = 0.0;
};

HealthCheck::HealthCheck(const Config& config, EnergyReference reference)
    : length_m_(config.pipe.length_m),
      width_m_(config.pipe.width_m),
      walled_(config.pipe.wall == WallKind::Rough || config.pipe.wall == WallKind::Flat),
      k_n_(config.contact.k_n),
      gravity_m_s2_(config.integration.gravity_m_s2),
      flat_walls_(config.pipe.wall == WallKind::Flat),
      reference_(reference) {}

HealthCheck::Overlaps HealthCheck::overlaps(const Simulation& sim) const {
    const Particles& p = sim.particles();
    const NeighborList& lists = sim.neighbors();
    // Between calls of advance() the grains are corrected but their ghosts are not
    // refreshed: a ghost's position is its original's, shifted by L.
    const std::size_t ghosts = p.grain_ghost_begin();
    auto x_of = [&](std::size_t k) {
        return k >= ghosts ? p.x[p.ghost_owner[k]] + length_m_ : p.x[k];
    };
    auto y_of = [&](std::size_t k) { return k >= ghosts ? p.y[p.ghost_owner[k]] : p.y[k]; };
    Overlaps o;
    auto touch = [&](std::size_t a, std::size_t b, double overlap, double smaller_radius,
                     bool flat) {
        o.elastic_J += 0.4 * k_n_ * overlap * overlap * std::sqrt(overlap);
        const double fraction = overlap / smaller_radius;
        if (fraction > o.worst_fraction) o = {fraction, overlap, a, b, flat, o.elastic_J};
    };
    for (const PairList* pairs : {&lists.grain_pairs(), &lists.wall_pairs()}) {
        for (std::size_t k = 0; k < pairs->size(); ++k) {
            const std::size_t a = pairs->i[k], b = pairs->j[k];
            const double dx = x_of(a) - x_of(b), dy = y_of(a) - y_of(b);
            const double rsum = p.radius[a] + p.radius[b];
            const double d2 = dx * dx + dy * dy;
            if (!(d2 < rsum * rsum)) continue;  // apart (or not finite: check_grains says so)
            touch(a, b, rsum - std::sqrt(d2), std::min(p.radius[a], p.radius[b]), false);
        }
    }
    if (flat_walls_) {
        for (std::size_t i = 0; i < p.n_grains; ++i) {
            const double r = p.radius[i];
            for (const double gap : {p.y[i], width_m_ - p.y[i]}) {
                if (gap < r) touch(i, i, r - gap, r, true);
            }
        }
    }
    return o;
}

EnergyReference HealthCheck::reference_of(const Simulation& sim) const {
    const GrainEnergy e = grain_energy(sim.particles(), length_m_);
    return {e.total_J + overlaps(sim).elastic_J, e.mass_moment_kg_m};
}

void HealthCheck::check(const Simulation& sim) const {
    check_grains(sim.particles(), sim.step_count());
    const Overlaps o = overlaps(sim);
    check_overlaps(sim, o);
    check_energy(sim, o);
}

void HealthCheck::check_grains(const Particles& p, std::int64_t step) const {
    const double x_lo = -length_m_, x_hi = 2.0 * length_m_;
    const double y_lo = walled_ ? 0.0 : -DBL_MAX, y_hi = walled_ ? width_m_ : DBL_MAX;
    const std::size_t bad = count_outside(p.x.data(), p.y.data(), p.vx.data(), p.vy.data(),
                                          p.omega.data(), p.n_grains, x_lo, x_hi, y_lo, y_hi);
    if (bad == 0) return;
    auto outside = [&](std::size_t i) {
        return count_outside(&p.x[i], &p.y[i], &p.vx[i], &p.vy[i], &p.omega[i], 1, x_lo, x_hi, y_lo,
                             y_hi) != 0;
    };
    const std::size_t k = lowest_id_where(p, outside);
    const std::string where = fmt::format("step {}: grain {}", step, p.id[k]);
    auto not_finite = [](double v) { return !std::isfinite(v); };
    for (const auto& [name, value, unit] :
         {std::tuple{"x", p.x[k], "m"}, std::tuple{"y", p.y[k], "m"},
          std::tuple{"vx", p.vx[k], "m/s"}, std::tuple{"vy", p.vy[k], "m/s"},
          std::tuple{"omega", p.omega[k], "rad/s"}}) {
        if (not_finite(value))
            throw BlowUpError(
                fmt::format("{}: {} = {} {} is not a finite number", where, name, value, unit));
    }
    if (!(p.y[k] >= y_lo && p.y[k] <= y_hi))
        throw BlowUpError(fmt::format(
            "{}: y = {} m, outside the pipe (0 <= y <= {} m, between the wall centre lines)", where,
            p.y[k], width_m_));
    throw BlowUpError(fmt::format("{}: x = {} m, outside the pipe ({} <= x <= {} m: -L to 2 L)",
                                  where, p.x[k], x_lo, x_hi));
}

void HealthCheck::check_overlaps(const Simulation& sim, const Overlaps& o) const {
    if (o.worst_fraction <= kMaxOverlapFraction) return;
    const Particles& p = sim.particles();
    const std::string partner = o.worst_is_flat_wall ? "the flat wall" : describe_particle(p, o.b);
    throw BlowUpError(fmt::format(
        "step {}: {}: overlap with {} of {} m = {:.3g} times the smaller radius (at most {})",
        sim.step_count(), describe_particle(p, o.a), partner, o.worst_m, o.worst_fraction,
        kMaxOverlapFraction));
}

void HealthCheck::check_energy(const Simulation& sim, const Overlaps& o) const {
    const Particles& p = sim.particles();
    const GrainEnergy e = grain_energy(p, length_m_);
    const double energy = e.total_J + o.elastic_J;
    const double work = gravity_m_s2_ * (e.mass_moment_kg_m - reference_.mass_moment_kg_m);
    const double supplied = reference_.energy_J + work;
    const double allowed = supplied + kEnergyTolerance * (reference_.energy_J + std::fabs(work));
    if (energy <= allowed) return;
    auto energy_of = [&](std::size_t i) {
        return 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) +
               0.5 * p.omega[i] * p.omega[i] / p.inv_inertia[i];
    };
    std::size_t hottest = 0;
    for (std::size_t i = 1; i < p.n_grains; ++i) {
        if (energy_of(i) > energy_of(hottest)) hottest = i;
    }
    throw BlowUpError(fmt::format(
        "step {}: grain {} (kinetic + rotational energy {:.4g} J, the largest): the grains' energy "
        "E_kin + E_rot + E_el = {:.4g} J exceeds what the start and gravity can have supplied, "
        "E_0 + W_g = {:.4g} J + {:.4g} J (allowed with the integrator's tolerance: {:.4g} J)",
        sim.step_count(), p.id[hottest], energy_of(hottest), energy, reference_.energy_J, work,
        allowed));
}

}  // namespace granpipe
