// A plain table of particles, the exchange format between the particle store and files:
// initial states read from CSV, LAMMPS data or dump files (io/particle_file.hpp),
// final.csv, snapshots.
// Units: SI (m, m/s, rad, rad/s). Wall grains have fixed = true.
#pragma once

#include <vector>

namespace granpipe {

struct ParticleRecord {
    double x = 0.0;        ///< m, along the pipe axis
    double y = 0.0;        ///< m, across the pipe
    double radius = 0.0;   ///< m
    double vx = 0.0;       ///< m/s
    double vy = 0.0;       ///< m/s
    double omega = 0.0;    ///< rad/s, counter-clockwise positive
    double angle = 0.0;    ///< rad, rotation angle since the start (for drawing)
    bool fixed = false;    ///< true for wall grains
    double density = 0.0;  ///< kg/m^3; 0: the scenario's grains.density_kg_m3

    bool operator==(const ParticleRecord&) const = default;
};

using ParticleTable = std::vector<ParticleRecord>;

}  // namespace granpipe
