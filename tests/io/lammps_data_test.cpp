// LAMMPS data files (atom_style sphere): reading write_data output, image flags,
// wall types, round trips and located errors.
#include "io/lammps_data.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "core/random.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

using test::input_error;

LammpsData parse(const std::string& text, const std::set<int>& walls = kDefaultLammpsWallTypes) {
    std::istringstream in(text);
    return parse_lammps_data(in, "in.data", walls);
}

// As LAMMPS' write_data writes it: atoms out of id order, image flags, Velocities.
const std::string kWithVelocities =
    R"(LAMMPS data file via write_data, version 2 Aug 2023, timestep = 1000, units = si

3 atoms
2 atom types

0 6.66 xlo xhi
-0.01 0.06 ylo yhi
-0.005 0.005 zlo zhi

Atoms # sphere

2 1 0.02 1 0.5 0.025 0 1 0 0
1 2 0.006 2.5 0.1 0 0 0 0 0
3 1 0.02 1 6.5 0.03 0 -1 0 0

Velocities

1 0 0 0 0 0 0
3 0.1 -0.2 0 0 0 3.5
2 1.25 0.5 0 0 0 -2
)";

TEST(LammpsData, ReadsWriteDataOutput) {
    const LammpsData d = parse(kWithVelocities);
    EXPECT_EQ(d.box, (LammpsBox{0, 6.66, -0.01, 0.06, -0.005, 0.005}));
    ASSERT_EQ(d.particles.size(), 3u);
    EXPECT_EQ(d.ids, (std::vector<std::int64_t>{1, 2, 3}));
    EXPECT_EQ(d.types, (std::vector<int>{2, 1, 1}));
    EXPECT_EQ(d.particles[0].density, 2.5);
    EXPECT_EQ(d.particles[1].density, 1.0);

    const auto& wall = d.particles[0];
    EXPECT_TRUE(wall.fixed);
    EXPECT_EQ(wall.radius, 0.003);
    EXPECT_EQ(wall.x, 0.1);

    const auto& a = d.particles[1];
    EXPECT_FALSE(a.fixed);
    EXPECT_EQ(a.radius, 0.01);
    EXPECT_EQ(a.x, 0.5 + 6.66);  // image flag ix = 1 unwrapped
    EXPECT_EQ(a.y, 0.025);
    EXPECT_EQ(a.vx, 1.25);
    EXPECT_EQ(a.vy, 0.5);
    EXPECT_EQ(a.omega, -2.0);  // wz

    const auto& b = d.particles[2];
    EXPECT_EQ(b.x, 6.5 - 6.66);  // ix = -1
    EXPECT_EQ(b.vx, 0.1);
    EXPECT_EQ(b.vy, -0.2);
    EXPECT_EQ(b.omega, 3.5);
}

TEST(LammpsData, WithoutVelocitiesOrImageFlags) {
    const LammpsData d = parse(
        "title\n2 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n-0.1 0.1 zlo zhi\n\nMasses\n\n1 1.0\n\n"
        "Atoms # sphere\n\n1 1 0.1 1 0.25 0.5 0\n2 1 0.1 1 0.75 0.5 0\n");
    ASSERT_EQ(d.particles.size(), 2u);
    for (const auto& p : d.particles) {
        EXPECT_EQ(p.vx, 0.0);
        EXPECT_EQ(p.vy, 0.0);
        EXPECT_EQ(p.omega, 0.0);
        EXPECT_FALSE(p.fixed);
    }
    EXPECT_EQ(d.particles[1].x, 0.75);
}

TEST(LammpsData, WallTypesAreTheCallersChoice) {
    const LammpsData d = parse(kWithVelocities, {1});
    EXPECT_FALSE(d.particles[0].fixed);
    EXPECT_TRUE(d.particles[1].fixed);
    EXPECT_TRUE(d.particles[2].fixed);
    for (const auto& p : parse(kWithVelocities, {}).particles) EXPECT_FALSE(p.fixed);
}

TEST(LammpsData, RoundTripIsExact) {
    Random rng(5);
    ParticleTable t(100);
    for (auto& p : t) {
        p.x = rng.uniform(0, 6.66);
        p.y = rng.uniform(0, 0.05);
        p.radius = rng.uniform(0.003, 0.013);
        p.vx = rng.normal();
        p.vy = rng.normal() * 1e-3;
        p.omega = rng.normal() * 10;
        p.fixed = rng.uniform() < 0.2;
        p.density = rng.uniform() < 0.5 ? 0.0 : rng.uniform(0.5, 3.0);
    }
    const LammpsData data = make_lammps_data(t, {0, 6.66, -0.01, 0.06, -0.5, 0.5}, 1.0);
    for (std::size_t i = 0; i < t.size(); ++i) {
        EXPECT_EQ(data.types[i], t[i].fixed ? 2 : 1);
        EXPECT_EQ(data.particles[i].density, t[i].density == 0.0 ? 1.0 : t[i].density);
    }
    const test::ScratchDir dir;
    const auto path = dir.path() / "state.data";
    write_lammps_data(path, data);
    EXPECT_EQ(read_lammps_data(path), data);
}

TEST(LammpsData, Errors) {
    const std::string head = "title\n1 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n-1 1 zlo zhi\n\n";
    EXPECT_EQ(input_error([&] { parse(head); }),
              "in.data: no 'Atoms # sphere' section (is this a LAMMPS data file?)");
    EXPECT_EQ(input_error([&] { parse(head + "Atoms # atomic\n\n1 1 0 0 0\n"); }),
              "in.data:7: Atoms section of atom_style 'atomic': only atom_style sphere (id type "
              "diameter density x y z) is supported");
    EXPECT_EQ(input_error([&] { parse(head + "Atoms # sphere\n\n1 1 0.1 1 x 0 0\n"); }),
              "in.data:9: x: not a number: 'x'");
    EXPECT_EQ(input_error([&] { parse(head + "Atoms # sphere\n\n1 1 0.1 1 0 0\n"); }),
              "in.data:9: Atoms (sphere): expected 7 or 10 columns 'id type diameter density x "
              "y z [ix iy iz]', found 6");
    EXPECT_EQ(input_error([&] { parse(head + "Atoms # sphere\n\n1 1 0 1 0 0 0\n"); }),
              "in.data:9: atom 1: diameter must be > 0 (got 0)");
    EXPECT_EQ(input_error([&] { parse(head + "Atoms # sphere\n\n1 1 0.1 1 0 0 0.5\n"); }),
              "in.data:9: atom 1: z must be 0 in a 2d state (got 0.5)");
    EXPECT_EQ(
        input_error([&] { parse(head + "Atoms # sphere\n\n1 1 0.1 1 0 0 0\n1 1 0.1 1 0 0 0\n"); }),
        "in.data:10: atom id 1 appears twice");
    EXPECT_EQ(
        input_error([&] { parse(head + "Atoms # sphere\n\n1 1 0.1 1 0 0 0\n2 1 0.1 1 0 0 0\n"); }),
        "in.data: header says 1 atoms, the Atoms section has 2");
    EXPECT_EQ(
        input_error([&] {
            parse(head + "Atoms # sphere\n\n1 1 0.1 1 0 0 0\n\nVelocities\n\n7 0 0 0 0 0 0\n");
        }),
        "in.data:13: Velocities: no atom with id 7");
    EXPECT_EQ(input_error([&] { parse("title\n0 1 xlo xhi\n0 1 ylo yhi\n0.1 0 0 xy xz yz\n"); }),
              "in.data:4: triclinic boxes (non-zero xy xz yz) are not supported");
    const std::string missing = input_error([] { read_lammps_data("/no/such.data"); });
    EXPECT_EQ(missing.rfind("/no/such.data: cannot read LAMMPS data file", 0), 0u) << missing;
}

}  // namespace
}  // namespace granpipe
