#include "setup/system_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <utility>

#include "core/error.hpp"
#include "core/random.hpp"
#include "geometry/grain_placement.hpp"
#include "geometry/initial_state_check.hpp"
#include "geometry/rough_wall.hpp"
#include "io/initial_state.hpp"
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

ContactLaw contact_law(const ContactConfig& k, double dt_s) {
    ContactLaw law;
    law.k_n = k.k_n;
    law.gamma_n = k.gamma_n_per_s;
    law.gamma_s = k.gamma_s_per_s;
    law.mu = k.mu;
    law.clamp_normal = k.clamp_normal;
    law.contact_point_arm = k.contact_point_arm;
    law.normal_model = k.normal_model;
    law.k_n_linear = k.k_n_linear;
    if (k.normal_model == NormalModel::Linear && k.restitution > 0) {
        const LinearFromRestitution timed =
            linear_from_restitution(k.restitution, k.contact_time_s);
        law.k_n_per_mass = timed.k_m;
        law.gamma_n = timed.gamma_n;
    }
    law.tangential_model = k.tangential_model;
    law.k_t_ratio = k.k_t_ratio;
    law.rolling_model = k.rolling_model;
    law.k_roll = k.k_roll;
    law.gamma_roll = k.gamma_roll_per_s;
    law.mu_roll = k.mu_roll;
    law.dt_s = dt_s;
    return law;
}

SimulationParams simulation_params(const Config& c) {
    SimulationParams s;
    s.dt_s = c.integration.dt_s;
    s.length_m = c.pipe.length_m;
    s.skin_m = c.integration.skin_rel * c.grains.radius_m;
    s.integrator = c.integration.integrator;
    s.forces.law = contact_law(c.contact, c.integration.dt_s);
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

    const Placement placed = place_grains(radii, initial_channel(c));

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

namespace {

/// Wall grain rows as records: the scenario's rough wall around a state that has none.
ParticleTable generated_wall(const Config& c) {
    Random rng(c.scenario.seed);
    const std::vector<double> lower = rough_wall_positions(
        c.pipe.length_m, c.pipe.wall_spacing_min_m, c.pipe.wall_spacing_max_m, rng);
    const std::vector<double> upper =
        c.pipe.wall_rows_aligned ? lower
                                 : rough_wall_positions(c.pipe.length_m, c.pipe.wall_spacing_min_m,
                                                        c.pipe.wall_spacing_max_m, rng);
    ParticleTable wall;
    wall.reserve(lower.size() + upper.size());
    for (const auto& [row, y] : {std::pair{&lower, 0.0}, std::pair{&upper, c.pipe.width_m}}) {
        for (const double x : *row) {
            ParticleRecord w;
            w.x = x;
            w.y = y;
            w.radius = c.pipe.wall_radius_m;
            w.fixed = true;
            wall.push_back(w);
        }
    }
    return wall;
}

void check_box(const Config& c, const ParticleFile& file) {
    if (!file.box) return;
    const double lx = (*file.box)[1] - (*file.box)[0];
    const double L = c.pipe.length_m;
    if (std::fabs(lx - L) > 1e-9 * L) {
        throw InputError(
            fmt::format("{}: the box is {} m long along x (xlo {} to xhi {}), the pipe {} m "
                        "(pipe.length_m, from {}): a periodic box must be the pipe's period; set "
                        "pipe.length_m = {}",
                        file.source, lx, (*file.box)[0], (*file.box)[1], L,
                        c.sources.origin("pipe.length_m"), lx));
    }
}

/// Granpipe ids of the file's mobile grains: their rank among the file's ids (so that a
/// state written with ids 0..n-1, or LAMMPS ids 1..n, keeps every grain's identity), or
/// the row order when the file has no ids.
std::vector<std::uint32_t> grain_ids(const ParticleFile& file) {
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < file.particles.size(); ++k)
        if (!file.particles[k].fixed) rows.push_back(k);
    std::vector<std::uint32_t> id(rows.size());
    std::iota(id.begin(), id.end(), 0u);
    if (file.ids.empty()) return id;
    std::vector<std::uint32_t> by_file_id(rows.size());
    std::iota(by_file_id.begin(), by_file_id.end(), 0u);
    std::sort(by_file_id.begin(), by_file_id.end(), [&](std::uint32_t a, std::uint32_t b) {
        return file.ids[rows[a]] < file.ids[rows[b]];
    });
    for (std::uint32_t rank = 0; rank < by_file_id.size(); ++rank) id[by_file_id[rank]] = rank;
    return id;
}

PipeShape pipe_shape(const Config& c) {
    const double wall = c.pipe.wall == WallKind::Rough ? c.pipe.wall_radius_m : 0.0;
    return {c.pipe.length_m,
            c.pipe.width_m,
            c.pipe.width_m - 2 * wall,
            c.pipe.wall == WallKind::Flat,
            c.integration.dt_s,
            c.grains.density_kg_m3,
            inertia_factor(c.grains.inertia)};
}

}  // namespace

BuiltSystem build_system(const Config& config, const ParticleFile* file,
                         const AvailableMemory& memory) {
    BuiltSystem built{config, {}, {}};
    Config& c = built.config;
    if (file == nullptr) {
        check_run_memory(fmt::format("grains.count = {}", c.grains.count),
                         static_cast<std::uint64_t>(c.grains.count), expected_wall_grains(c), 0,
                         memory);
        built.particles = generate_particles(c);
        return built;
    }
    check_box(c, *file);
    std::size_t grains = 0;
    for (const auto& rec : file->particles) grains += rec.fixed ? 0 : 1;
    const std::size_t file_walls = file->particles.size() - grains;
    if (grains == 0)
        throw InputError(
            fmt::format("{}: the initial state has no mobile grains (every row has "
                        "fixed = 1)",
                        file->source));
    // The file's wall grains are the wall; a state without any gets the scenario's wall
    // built around its grains (pipe.wall: rough rows, flat lines, or "none").
    const bool build_rough = file_walls == 0 && c.pipe.wall == WallKind::Rough;
    check_run_memory(file->source, grains, build_rough ? expected_wall_grains(c) : file_walls,
                     file->particles.size(), memory);
    ParticleTable table = file->particles;
    if (build_rough) {
        const ParticleTable wall = generated_wall(c);
        table.insert(table.end(), wall.begin(), wall.end());
    }
    const std::size_t in_file = file->particles.size();
    check_initial_state(table, pipe_shape(c), [&](std::size_t k) {
        if (k < in_file) return file->where(k);
        return fmt::format("the wall grain the scenario builds at x = {} m, y = {} m", table[k].x,
                           table[k].y);
    });

    built.particles = particles_from_table(c, table);
    const std::vector<std::uint32_t> ids = grain_ids(*file);
    std::copy(ids.begin(), ids.end(), built.particles.id.begin());
    for (const auto& w : file->warnings) built.warnings.push_back(w);
    if (static_cast<std::size_t>(c.grains.count) != grains) {
        built.warnings.push_back(fmt::format(
            "{}: {} mobile grains; grains.count = {} ({}) is replaced by the file's count",
            file->source, grains, c.grains.count, c.sources.origin("grains.count")));
        c.grains.count = static_cast<int>(grains);
    }
    return built;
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

BuiltSystem build_run_system(const Config& config, const AvailableMemory& memory) {
    if (config.grains.initial_state.empty()) return build_system(config, nullptr, memory);
    const ParticleFile file = read_initial_state(config.grains.initial_state, memory);
    return build_system(config, &file, memory);
}

Simulation make_simulation(BuiltSystem&& built) {
    return Simulation(std::move(built.particles), simulation_params(built.config));
}

}  // namespace granpipe
