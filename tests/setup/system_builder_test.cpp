// Building a run from a state file (setup/system_builder.hpp, build_system): the file's
// count wins, its walls are used or the scenario's wall is built around its grains, its
// ids keep the grains' identities, its box must be the pipe's period, and its particles
// are checked as geometry, each refusal naming the row (and the other particle of an
// overlap).
#include "setup/system_builder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/initial_state_check.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

using test::input_error;

const AvailableMemory kPlenty{std::uint64_t{1} << 40, "test"};

/// A state file of mobile grains at (x, y), radius R, rows on lines 2, 3, ...
ParticleFile grains_file(const std::vector<std::pair<double, double>>& at, double r = 0.01) {
    ParticleFile f;
    f.source = "state.csv";
    for (const auto& [x, y] : at) {
        ParticleRecord p;
        p.x = x;
        p.y = y;
        p.radius = r;
        f.particles.push_back(p);
        f.lines.push_back(f.lines.size() + 2);
    }
    return f;
}

/// Three well separated grains in the middle of the default pipe.
ParticleFile three_grains() {
    return grains_file({{0.5, 0.025}, {1.5, 0.02}, {2.5, 0.03}});
}

BuiltSystem build(const Config& c, const ParticleFile& f) {
    return build_system(c, &f, kPlenty);
}

std::string build_error(const Config& c, const ParticleFile& f) {
    return input_error([&] { build_system(c, &f, kPlenty); });
}

TEST(InitialStateWalls, AStateWithoutWallsGetsTheScenariosRoughWall) {
    const Config c;
    const BuiltSystem built = build(c, three_grains());
    const Particles generated = generate_particles(c);
    ASSERT_EQ(built.particles.n_grains, 3u);
    // The same rows as a generated state of this seed (the wall is drawn first).
    ASSERT_EQ(built.particles.n_walls, generated.n_walls);
    for (std::size_t k = 0; k < generated.n_walls; ++k) {
        EXPECT_EQ(built.particles.x[3 + k], generated.x[generated.n_grains + k]);
        EXPECT_EQ(built.particles.y[3 + k], generated.y[generated.n_grains + k]);
    }
}

TEST(InitialStateWalls, FlatOrNoneAsTheScenarioSays) {
    Config flat;
    flat.pipe.wall = WallKind::Flat;
    const BuiltSystem f = build(flat, three_grains());
    EXPECT_EQ(f.particles.n_walls, 0u);
    EXPECT_TRUE(simulation_params(f.config).forces.flat_walls);
    Config none;
    none.pipe.wall = WallKind::None;
    const BuiltSystem n = build(none, three_grains());
    EXPECT_EQ(n.particles.n_walls, 0u);
    EXPECT_FALSE(simulation_params(n.config).forces.flat_walls);
}

TEST(InitialStateWalls, TheFilesWallGrainsAreTheWall) {
    ParticleFile f = three_grains();
    for (const double x : {0.0, 0.01, 0.02}) {
        ParticleRecord w;
        w.x = x;
        w.y = 0.0;
        w.radius = 0.01 / 3;
        w.fixed = true;
        f.particles.push_back(w);
        f.lines.push_back(f.lines.size() + 2);
    }
    const BuiltSystem built = build_system(Config{}, &f, kPlenty);
    EXPECT_EQ(built.particles.n_walls, 3u);
}

TEST(InitialStateCount, TheFilesCountWinsAndIsWhatRuns) {
    Config c;
    c.grains.count = 600;
    const BuiltSystem built = build(c, three_grains());
    EXPECT_EQ(built.config.grains.count, 3);
    ASSERT_EQ(built.warnings.size(), 1u);
    EXPECT_NE(built.warnings[0].find("3 mobile grains; grains.count = 600"), std::string::npos)
        << built.warnings[0];
}

TEST(InitialStateIds, TheFilesIdsGiveTheIdentitiesByRank) {
    ParticleFile f = three_grains();
    f.ids = {30, 10, 20};
    const BuiltSystem built = build_system(Config{}, &f, kPlenty);
    EXPECT_EQ(built.particles.id[0], 2u);
    EXPECT_EQ(built.particles.id[1], 0u);
    EXPECT_EQ(built.particles.id[2], 1u);
}

TEST(InitialStateBox, ABoxOfAnotherLengthIsRefused) {
    ParticleFile f = three_grains();
    f.source = "state.data";
    f.box = std::array<double, 4>{0.0, 3.33, 0.0, 0.05};
    EXPECT_EQ(build_error(Config{}, f),
              "state.data: the box is 3.33 m long along x (xlo 0 to xhi 3.33), the pipe 6.66 m "
              "(pipe.length_m, from built-in defaults): a periodic box must be the pipe's "
              "period; set pipe.length_m = 3.33");
    f.box = std::array<double, 4>{-1.0, 5.66, -0.01, 0.06};
    EXPECT_NO_THROW(build_system(Config{}, &f, kPlenty));
}

TEST(InitialStateGeometry, GrainsOutsideThePipe) {
    EXPECT_EQ(build_error(Config{}, grains_file({{0.5, 0.025}, {1.5, -0.13}})),
              "state.csv:3: grain at y = -0.13 m lies outside the pipe: its centre must be "
              "between the wall lines y = 0 and y = pipe.width_m = 0.05 m");
    EXPECT_EQ(build_error(Config{}, grains_file({{0.5, 0.05}})),
              "state.csv:2: grain at y = 0.05 m lies outside the pipe: its centre must be "
              "between the wall lines y = 0 and y = pipe.width_m = 0.05 m");
    EXPECT_EQ(build_error(Config{}, grains_file({{1e300, 0.025}})),
              "state.csv:2: x = 1e+300 m is more than 1e+06 pipe lengths (pipe.length_m = 6.66 "
              "m) from the pipe");
    // Unwrapped positions a few periods away are fine.
    EXPECT_NO_THROW(build(Config{}, grains_file({{-20.0, 0.025}, {700.5, 0.025}})));
}

TEST(InitialStateGeometry, OverlapsNameBothParticles) {
    EXPECT_EQ(build_error(Config{}, grains_file({{0.5, 0.025}, {2.0, 0.025}, {0.51, 0.025}})),
              "state.csv:2: overlaps the particle at state.csv:4 by 1 of the smaller radius "
              "(0.01 m; at most 0.05 of it)");
    // Coincident grains.
    EXPECT_NE(build_error(Config{}, grains_file({{1.0, 0.02}, {1.0, 0.02}}))
                  .find("state.csv:2: overlaps the particle at state.csv:3 by 2 of"),
              std::string::npos);
    // Across the seam: x = 0.001 and x = L - 0.001 are 0.002 m apart.
    EXPECT_NE(build_error(Config{}, grains_file({{0.001, 0.025}, {6.659, 0.025}}))
                  .find("overlaps the particle at state.csv:3"),
              std::string::npos);
    // Within the tolerance: 4 % of R.
    EXPECT_NO_THROW(build(Config{}, grains_file({{1.0, 0.025}, {1.0196, 0.025}})));
}

TEST(InitialStateGeometry, AGrainOnTheBuiltWallIsNamedWithTheWallGrain) {
    // y = 0.005: the grain's surface reaches into the lower wall row (radius R/3 at y = 0).
    const std::string m = build_error(Config{}, grains_file({{0.0, 0.005}}));
    EXPECT_EQ(m.rfind("state.csv:2: overlaps the particle at the wall grain the scenario builds "
                      "at x = 0 m, y = 0 m by ",
                      0),
              0u)
        << m;
}

TEST(InitialStateGeometry, RadiiSpeedsAndFlatWalls) {
    EXPECT_EQ(build_error(Config{}, grains_file({{1.0, 0.025}}, 0.03)),
              "state.csv:2: radius 0.03 m: the grain does not fit across the pipe, whose free "
              "width is 0.043333333333333335 m");
    ParticleFile mixed = grains_file({{1.0, 0.025}, {2.0, 0.025}});
    mixed.particles[1].radius = 0.0003;
    EXPECT_EQ(build_error(Config{}, mixed)
                  .rfind("state.csv:3: radius 0.0003 m is more than 25 "
                         "times smaller than the largest radius",
                         0),
              0u);
    ParticleFile fast = three_grains();
    fast.particles[2].vx = 5000.0;
    EXPECT_EQ(build_error(Config{}, fast),
              "state.csv:4: velocity (5000, 0) m/s moves the grain by more than its radius in "
              "one time step (integration.dt_s = 1e-05 s)");
    ParticleFile spinning = three_grains();
    spinning.particles[0].omega = -2e5;
    EXPECT_EQ(build_error(Config{}, spinning),
              "state.csv:2: omega = -200000 rad/s turns the grain by more than 1 rad in one time "
              "step (integration.dt_s = 1e-05 s)");
    Config flat;
    flat.pipe.wall = WallKind::Flat;
    EXPECT_EQ(build_error(flat, grains_file({{1.0, 0.009}})),
              "state.csv:2: grain at y = 0.009 m overlaps a flat wall by 0.1 of its radius (at "
              "most 0.05)");
    ParticleFile heavy = three_grains();
    heavy.particles[1].density = 1e-300;
    EXPECT_NE(build_error(Config{}, heavy).find("state.csv:3: radius 0.01 m and density 1e-300"),
              std::string::npos);
}

TEST(InitialStateGeometry, NoMobileGrains) {
    ParticleFile f = three_grains();
    for (auto& p : f.particles) p.fixed = true;
    EXPECT_EQ(build_error(Config{}, f),
              "state.csv: the initial state has no mobile grains (every row has fixed = 1)");
}

TEST(InitialStateGeometry, AMillionOverlappingRowsAreRefusedAtTheFirstPair) {
    // The file of the crash: every row at the same point. Refused from the cell sort, in
    // O(N log N), naming the first two rows.
    std::vector<std::pair<double, double>> at(1000000, {1.0, 0.025});
    const ParticleFile f = grains_file(at);
    const std::string m = input_error([&] {
        check_initial_state(f.particles, {6.66, 0.05, 0.05 - 0.02 / 3, false, 1e-5, 1.0, 0.4},
                            [&](std::size_t k) { return f.where(k); });
    });
    EXPECT_EQ(m.rfind("state.csv:2: overlaps the particle at state.csv:3", 0), 0u) << m;
}

TEST(InitialStateGeometry, ManySeparateRowsPass) {
    // A long pipe of 200,000 grains on a lattice: every pair is compared only within
    // neighbouring cells.
    const double L = 4000.0;
    std::vector<std::pair<double, double>> at;
    for (std::size_t k = 0; k < 200000; ++k)
        at.emplace_back(0.01 + 0.04 * static_cast<double>(k / 2), k % 2 ? 0.014 : 0.036);
    const ParticleFile f = grains_file(at);
    EXPECT_NO_THROW(check_initial_state(f.particles,
                                        {L, 0.05, 0.05 - 0.02 / 3, false, 1e-5, 1.0, 0.4},
                                        [&](std::size_t k) { return f.where(k); }));
}

TEST(InitialStateMemory, TooBigForTheMachineIsRefusedWithBothNumbers) {
    const AvailableMemory small{64u << 20, "MemAvailable"};
    Config c;
    c.grains.count = 600;
    const std::string m = input_error([&] {
        ParticleFile f = grains_file(std::vector<std::pair<double, double>>(100000, {1.0, 0.02}));
        build_system(c, &f, small);
    });
    // 16 MiB + 1e5 (1000 + 100) B + 1778 (the wall's most grains) 300 B.
    EXPECT_EQ(m,
              "state.csv needs about 127310616 bytes (127 MB: 100000 grains, 1778 wall grains), "
              "more than the 67108864 bytes (67.1 MB) this machine has available "
              "(MemAvailable)");
}

TEST(InitialStateMemory, GeneratedSystemsAreEstimatedFromTheirCount) {
    Config c;
    c.grains.count = 600;
    const std::string m = input_error([&] {
        build_system(c, nullptr, AvailableMemory{1u << 20, "RLIMIT_AS"});
    });
    EXPECT_EQ(m.rfind("grains.count = 600 needs about ", 0), 0u) << m;
    EXPECT_NE(m.find("(RLIMIT_AS)"), std::string::npos) << m;
}

}  // namespace
}  // namespace granpipe
