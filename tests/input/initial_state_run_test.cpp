// A run from a state file: the scenario's wall is built around grains that come without
// one (they once fell out of a wall-less pipe, to y = -0.13 m in a 0.05 m pipe), and
// config.toml records the count that ran, the file's.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_test_util.hpp"
#include "io/csv_state.hpp"

namespace granpipe::testing {
namespace {

TEST(InitialStateRun, GrainsWithoutAWallGetTheScenariosWallAndTheirCountIsRecorded) {
    ScratchDir dir;
    // Three grains thrown at the lower wall at 1 m/s: in 0.2 s a free grain goes 0.2 m.
    std::ofstream(dir / "s.csv") << "x,y,radius,vx,vy\n1,0.025,0.01,0,-1\n2,0.025,0.01,0,-1\n"
                                    "3,0.03,0.01,0,1\n";
    const CliResult r = run_cli(
        "run --set grains.initial_state=s.csv --steps 20000 --out r -q --no-figures "
        "--no-analysis --set output.snapshot_every=0",
        dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("s.csv: 3 mobile grains; grains.count = 600"), std::string::npos)
        << r.output;
    const auto summary = nlohmann::json::parse(read_text(dir / "r" / "summary.json"));
    EXPECT_EQ(summary["grains"], 3);
    EXPECT_GT(summary["wall_grains"].get<int>(), 1000);
    EXPECT_NE(read_text(dir / "r" / "config.toml").find("\ncount = 3 "), std::string::npos);
    for (const ParticleRecord& p : read_state_csv(dir / "r" / "final.csv")) {
        if (p.fixed) continue;
        EXPECT_GT(p.y, 0.0);
        EXPECT_LT(p.y, 0.05);
    }
}

TEST(InitialStateRun, WallNoneRunsWithoutAWallBecauseTheScenarioSaysSo) {
    ScratchDir dir;
    std::ofstream(dir / "s.csv") << "x,y,radius,vy\n1,0.025,0.01,-1\n";
    const CliResult r = run_cli(
        "run --set grains.initial_state=s.csv --set pipe.wall=none --steps 20000 --out r -q "
        "--no-figures --no-analysis --set output.snapshot_every=0",
        dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    const auto summary = nlohmann::json::parse(read_text(dir / "r" / "summary.json"));
    EXPECT_EQ(summary["wall_grains"], 0);
    const ParticleTable final_state = read_state_csv(dir / "r" / "final.csv");
    ASSERT_EQ(final_state.size(), 1u);
    EXPECT_LT(final_state[0].y, -0.1);  // nothing stops it
}

}  // namespace
}  // namespace granpipe::testing
