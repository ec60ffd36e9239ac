// The final state of a run as a LAMMPS data file (final.data), so that the run can go on
// in LAMMPS (read_data; bench/lammps/in.pipe has the paper's contact model) as final.csv
// lets it go on in granpipe. docs/trajectories.md, "LAMMPS data file".
#pragma once

#include <filesystem>

#include "engine/simulation.hpp"
#include "io/lammps_data.hpp"
#include "scenario/config.hpp"

namespace granpipe {

/// The state of `sim` in atom_style sphere: the rows of final.csv (grains by identity,
/// then the wall grains) as atoms 1..n, type 1 for grains and 2 for wall grains; x
/// wrapped into [0, L) with image flags 0; each atom's density from its mass, m = 4/3 pi
/// r^3 rho (the scenario's density exactly where it gives that mass); the box [0, L)
/// along the periodic axis and, across it, the pipe [0, D] grown to enclose every
/// particle with its radius.
LammpsData final_lammps_data(const Simulation& sim, const Config& config);

/// Writes final_lammps_data() to `file` atomically.
void write_final_lammps_data(const std::filesystem::path& file, const Simulation& sim,
                             const Config& config);

}  // namespace granpipe
