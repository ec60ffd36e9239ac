#include "engine/system_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/random.hpp"
#include "geometry/grain_placement.hpp"
#include "geometry/rough_wall.hpp"
#include "physics/grain_mass.hpp"
#include "state/grain_order.hpp"

namespace granpipe {

namespace {

double inertia_factor(InertiaShape shape) {
    return shape == InertiaShape::Disc ? 0.5 : 0.4;
}

/// Radii of the mobile grains: all R, or Gaussian (mean R, sigma) truncated to 3 sigma
/// by redrawing.
std::vector<double> draw_radii(const GrainConfig& g, Random& rng) {
    std::vector<double> radii(static_cast<std::size_t>(g.count), g.radius_m);
    if (g.distribution == RadiusDistribution::Gaussian && g.radius_sigma_rel > 0.0) {
        const double sigma = g.radius_sigma_rel * g.radius_m;
        for (double& r : radii) {
            double z = rng.normal();
            while (std::fabs(z) > 3.0) z = rng.normal();
            r = g.radius_m + sigma * z;
        }
    }
    return radii;
}

void set_grain(Particles& p, std::size_t i, const ParticleRecord& rec, const GrainConfig& g) {
    const double density = rec.density > 0.0 ? rec.density : g.density_kg_m3;
    p.x[i] = rec.x;
    p.y[i] = rec.y;
    p.vx[i] = rec.vx;
    p.vy[i] = rec.vy;
    p.omega[i] = rec.omega;
    p.angle[i] = rec.angle;
    p.radius[i] = rec.radius;
    p.mass[i] = sphere_mass(rec.radius, density);
    p.inv_mass[i] = 1.0 / p.mass[i];
    p.inv_inertia[i] = 1.0 / (inertia_factor(g.inertia) * p.mass[i] * rec.radius * rec.radius);
    p.id[i] = static_cast<std::uint32_t>(i);
    p.image[i] = 0;
}

void set_wall(Particles& p, std::size_t k, double x, double y, double radius, double density) {
    p.x[k] = x;
    p.y[k] = y;
    p.vx[k] = p.vy[k] = p.omega[k] = 0.0;
    p.radius[k] = radius;
    p.mass[k] = sphere_mass(radius, density);
}

}  // namespace

SimulationParams simulation_params(const Config& c) {
    SimulationParams s;
    s.dt_s = c.integration.dt_s;
    s.length_m = c.pipe.length_m;
    s.skin_m = c.integration.skin_rel * c.grains.radius_m;
    s.integrator = c.integration.integrator;
    s.forces.law = {c.contact.k_n, c.contact.gamma_n_per_s, c.contact.gamma_s_per_s,
                    c.contact.mu,  c.contact.clamp_normal,  c.contact.contact_point_arm};
    s.forces.gravity_x = c.integration.gravity_m_s2;
    s.forces.gravity_y = 0.0;
    s.forces.wall_mass_infinite = c.pipe.wall_mass == WallMass::Infinite;
    s.forces.flat_walls = c.pipe.wall == WallKind::Flat;
    s.forces.flat_wall_lo = 0.0;
    s.forces.flat_wall_hi = c.pipe.width_m;
    return s;
}

Particles generate_particles(const Config& c) {
    Random rng(c.scenario.seed);
    std::vector<double> lower, upper;
    if (c.pipe.wall == WallKind::Rough) {
        lower = rough_wall_positions(c.pipe.length_m, c.pipe.wall_spacing_min_m,
                                     c.pipe.wall_spacing_max_m, rng);
        upper = c.pipe.wall_rows_aligned
                    ? lower
                    : rough_wall_positions(c.pipe.length_m, c.pipe.wall_spacing_min_m,
                                           c.pipe.wall_spacing_max_m, rng);
    }
    const std::vector<double> radii = draw_radii(c.grains, rng);

    const double wall_surface = c.pipe.wall == WallKind::Rough ? c.pipe.wall_radius_m : 0.0;
    const Placement placed =
        place_grains(radii, {c.pipe.length_m, wall_surface, c.pipe.width_m - wall_surface});

    Particles p;
    p.resize(radii.size(), lower.size() + upper.size());
    const double v_t = c.grains.transverse_speed_m_s, w = c.grains.angular_speed_rad_s;
    for (std::size_t i = 0; i < radii.size(); ++i) {
        ParticleRecord rec;
        rec.x = placed.x[i];
        rec.y = placed.y[i];
        rec.radius = radii[i];
        rec.vy = v_t > 0.0 ? rng.uniform(-v_t, v_t) : 0.0;
        rec.omega = w > 0.0 ? rng.uniform(-w, w) : 0.0;
        set_grain(p, i, rec, c.grains);
    }
    std::size_t k = p.n_grains;
    for (double x : lower) set_wall(p, k++, x, 0.0, c.pipe.wall_radius_m, c.grains.density_kg_m3);
    for (double x : upper) {
        set_wall(p, k++, x, c.pipe.width_m, c.pipe.wall_radius_m, c.grains.density_kg_m3);
    }
    return p;
}

Particles particles_from_table(const Config& c, const ParticleTable& table) {
    std::size_t grains = 0;
    for (const auto& rec : table) grains += rec.fixed ? 0 : 1;
    Particles p;
    p.resize(grains, table.size() - grains);
    std::size_t gi = 0, wi = grains;
    for (const auto& rec : table) {
        if (rec.fixed) {
            const double density = rec.density > 0.0 ? rec.density : c.grains.density_kg_m3;
            const double x = rec.x - c.pipe.length_m * std::floor(rec.x / c.pipe.length_m);
            set_wall(p, wi++, x, rec.y, rec.radius, density);
        } else {
            set_grain(p, gi, rec, c.grains);
            p.id[gi] = static_cast<std::uint32_t>(gi);
            ++gi;
        }
    }
    return p;
}

ParticleTable particles_to_table(const Particles& p, double length_m) {
    // Grains in identity order (the store keeps them in slab order, which changes as they
    // move), then the walls.
    const std::vector<std::size_t> at = grain_index_by_id(p);
    ParticleTable table;
    table.reserve(p.n_local());
    for (std::size_t r = 0; r < p.n_local(); ++r) {
        const std::size_t k = r < p.n_grains ? at[r] : r;
        ParticleRecord rec;
        rec.x = p.x[k] - length_m * std::floor(p.x[k] / length_m);
        rec.y = p.y[k];
        rec.radius = p.radius[k];
        rec.vx = p.vx[k];
        rec.vy = p.vy[k];
        rec.omega = p.omega[k];
        rec.fixed = k >= p.n_grains;
        rec.angle = rec.fixed ? 0.0 : p.angle[k];
        table.push_back(rec);
    }
    return table;
}

Simulation make_simulation(const Config& c, const ParticleTable* initial) {
    Particles p = initial ? particles_from_table(c, *initial) : generate_particles(c);
    if (p.n_grains == 0) throw InputError("the initial state has no mobile grains");
    return Simulation(std::move(p), simulation_params(c));
}

}  // namespace granpipe
