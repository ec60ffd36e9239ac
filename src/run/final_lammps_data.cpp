#include "run/final_lammps_data.hpp"

#include <numbers>

#include "physics/grain_mass.hpp"
#include "setup/system_builder.hpp"
#include "state/grain_order.hpp"

namespace granpipe {

namespace {

/// The density (kg/m^3) that gives a sphere of `radius_m` the mass `mass_kg`; the
/// scenario's own value where it does, so that the file reads back to the same bits.
double density_of(double mass_kg, double radius_m, double scenario_density_kg_m3) {
    if (sphere_mass(radius_m, scenario_density_kg_m3) == mass_kg) return scenario_density_kg_m3;
    return mass_kg / (4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m);
}

}  // namespace

LammpsData final_lammps_data(const Simulation& sim, const Config& config) {
    const Particles& p = sim.particles();
    const double length_m = sim.params().length_m;
    ParticleTable table = particles_to_table(p, length_m);
    // particles_to_table lists the grains by identity, then the walls in store order.
    const std::vector<std::size_t> at = grain_index_by_id(p);
    for (std::size_t r = 0; r < table.size(); ++r) {
        const std::size_t k = r < p.n_grains ? at[r] : r;
        table[r].density = density_of(p.mass[k], p.radius[k], config.grains.density_kg_m3);
    }
    const LammpsBox pipe{0.0, length_m, 0.0, config.pipe.width_m, 0.0, 0.0};
    return make_lammps_data(table, pipe, config.grains.density_kg_m3);
}

void write_final_lammps_data(const std::filesystem::path& file, const Simulation& sim,
                             const Config& config) {
    write_lammps_data(file, final_lammps_data(sim, config));
}

}  // namespace granpipe
