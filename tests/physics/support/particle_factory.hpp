// Builds Particles by hand for the physics tests, independently of system_builder:
// masses from m = 4/3 pi r^3 rho (docs/model.md), inertia I = f m r^2 with f = 2/5 (sphere)
// or 1/2 (disc), and small lookup helpers that match grains by their stable id (the
// engine may reorder its arrays).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "engine/simulation.hpp"
#include "state/particles.hpp"

namespace granpipe::test {

inline constexpr double kSphere = 0.4;  ///< I / (m r^2) of a sphere
inline constexpr double kDisc = 0.5;    ///< I / (m r^2) of a disc

inline double sphere_mass(double radius_m, double density = 1.0) {
    return 4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m * density;
}

struct GrainSpec {
    double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0, omega = 0.0;
    double radius = 0.01;
    double density = 1.0;
    double inertia_factor = kSphere;
};

struct WallSpec {
    double x = 0.0, y = 0.0;
    double radius = 0.01 / 3.0;
    double density = 1.0;
};

inline Particles make_particles(const std::vector<GrainSpec>& grains,
                                const std::vector<WallSpec>& walls = {}) {
    Particles p;
    p.resize(grains.size(), walls.size());
    for (std::size_t i = 0; i < grains.size(); ++i) {
        const GrainSpec& g = grains[i];
        p.x[i] = g.x;
        p.y[i] = g.y;
        p.vx[i] = g.vx;
        p.vy[i] = g.vy;
        p.omega[i] = g.omega;
        p.fx[i] = p.fy[i] = p.torque[i] = 0.0;
        p.radius[i] = g.radius;
        p.mass[i] = sphere_mass(g.radius, g.density);
        p.inv_mass[i] = 1.0 / p.mass[i];
        p.inv_inertia[i] = 1.0 / (g.inertia_factor * p.mass[i] * g.radius * g.radius);
        p.ax[i] = p.ay[i] = p.x3[i] = p.y3[i] = p.x4[i] = p.y4[i] = p.x5[i] = p.y5[i] = 0.0;
        p.angle[i] = p.alpha[i] = p.angle3[i] = 0.0;
        p.id[i] = static_cast<std::uint32_t>(i);
        p.image[i] = 0;
    }
    for (std::size_t k = 0; k < walls.size(); ++k) {
        const std::size_t w = grains.size() + k;
        p.x[w] = walls[k].x;
        p.y[w] = walls[k].y;
        p.vx[w] = p.vy[w] = p.omega[w] = 0.0;
        p.fx[w] = p.fy[w] = p.torque[w] = 0.0;
        p.radius[w] = walls[k].radius;
        p.mass[w] = sphere_mass(walls[k].radius, walls[k].density);
    }
    return p;
}

/// Parameters of a bare run: no gravity, no walls, the contact law as given.
inline SimulationParams bare_params(double dt_s, double length_m, double skin_m = 0.002) {
    SimulationParams s;
    s.dt_s = dt_s;
    s.length_m = length_m;
    s.skin_m = skin_m;
    s.forces.gravity_x = 0.0;
    s.forces.gravity_y = 0.0;
    return s;
}

/// Index of the owned grain with stable id `id`.
inline std::size_t index_of(const Particles& p, std::uint32_t id) {
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        if (p.id[i] == id) return i;
    }
    throw std::logic_error("no grain with that id");
}

/// Unwrapped axial position of owned grain i (x + image L).
inline double unwrapped_x(const Particles& p, std::size_t i, double length_m) {
    return p.x[i] + static_cast<double>(p.image[i]) * length_m;
}

/// Owner (a local index) of any particle index, ghost or not.
inline std::size_t owner_of(const Particles& p, std::size_t k) {
    return k < p.n_local() ? k : p.ghost_owner[k];
}

}  // namespace granpipe::test
