// LAMMPS data files as granpipe writes them: the box encloses every particle with its
// radius (LAMMPS' read_data refuses atoms outside a fixed boundary), the rest of the
// file reads back exactly.
#include <gtest/gtest.h>

#include <sstream>

#include "io/lammps_data.hpp"
#include "support/pipe_table.hpp"

namespace granpipe {
namespace {

void expect_inside(const LammpsBox& box, const ParticleTable& particles) {
    for (const ParticleRecord& p : particles) {
        EXPECT_LE(box.ylo, p.y - p.radius) << "y = " << p.y;
        EXPECT_GE(box.yhi, p.y + p.radius) << "y = " << p.y;
        EXPECT_LE(box.zlo, -p.radius);
        EXPECT_GE(box.zhi, p.radius);
        EXPECT_LE(box.xlo, p.x);
        EXPECT_LT(p.x, box.xhi);
    }
}

TEST(LammpsDataWriter, TheBoxEnclosesEveryParticleWithItsRadius) {
    const ParticleTable t = test::pipe_table();
    // The pipe's wall lines as the box: the wall grains sit on the boundary.
    const LammpsData data = make_lammps_data(t, {0.0, 0.1, 0.0, 0.05, -1e-3, 1e-3}, 2500.0);
    std::stringstream text;
    write_lammps_data(text, data);
    const LammpsData back = parse_lammps_data(text, "final.data");
    EXPECT_EQ(back.box, data.box);
    expect_inside(back.box, back.particles);
    EXPECT_EQ(back.box.ylo, -0.01 / 3);
    EXPECT_EQ(back.box.yhi, 0.05 + 0.01 / 3);
    EXPECT_EQ(back.box.zlo, -0.01);
    EXPECT_EQ(back.box.xhi, 0.1);  // the periodic axis keeps its period
}

TEST(LammpsDataWriter, AWideEnoughBoxIsKept) {
    const LammpsBox wide{0.0, 0.1, -0.5, 0.6, -0.5, 0.5};
    EXPECT_EQ(enclose_particles(wide, test::pipe_table()), wide);
}

TEST(LammpsDataWriter, CentresStayStrictlyInsideEvenForPoints) {
    ParticleTable t(1);
    t[0].y = 0.05;  // radius 0: the box edge must still lie beyond the centre
    const LammpsBox box = enclose_particles({0.0, 1.0, 0.0, 0.05, -0.5, 0.5}, t);
    EXPECT_GT(box.yhi, 0.05);
}

}  // namespace
}  // namespace granpipe
