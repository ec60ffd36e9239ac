// Writes the benchmark's system as a LAMMPS data file (atom_style sphere), so that LAMMPS
// can time the same work (bench/lammps/compare.sh, docs/performance.md): the paper's
// plug-flow state after 40,000 steps, copied `tiles` times along the axis as in
// `granpipe bench`. Usage: granpipe_lammps_state OUT.data [tiles]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/bench_suite.hpp"
#include "io/lammps_data.hpp"
#include "scenario/config.hpp"
#include "setup/system_builder.hpp"

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: granpipe_lammps_state OUT.data [tiles]\n");
        return 2;
    }
    const long tiles = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 1;
    if (tiles < 1) {
        std::fprintf(stderr, "granpipe_lammps_state: tiles must be >= 1\n");
        return 2;
    }
    using namespace granpipe;
    const Config c;
    Simulation base = make_plug_flow_paper_system(40000);
    const Simulation sim = tiles == 1 ? std::move(base) : tile_along_axis(base, tiles);
    const double length = sim.params().length_m;
    const ParticleTable table = particles_to_table(sim.particles(), length);
    double ylo = 0.0, yhi = 0.0;
    for (const ParticleRecord& r : table) {
        ylo = std::min(ylo, r.y - r.radius);
        yhi = std::max(yhi, r.y + r.radius);
    }
    LammpsBox box;
    box.xlo = 0.0;
    box.xhi = length;
    box.ylo = ylo - 1e-3;
    box.yhi = yhi + 1e-3;
    write_lammps_data(argv[1], make_lammps_data(table, box, c.grains.density_kg_m3));
    std::printf("%s: %zu grains, %zu wall grains, L = %.10g m\n", argv[1], sim.particles().n_grains,
                sim.particles().n_walls, length);
    return 0;
}
