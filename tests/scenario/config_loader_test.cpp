// Loading scenario TOML: overlay on the defaults, types, unknown keys, syntax errors,
// and that every message names the file, the line and the key.
#include "scenario/config_loader.hpp"

#include <gtest/gtest.h>

#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

using test::input_error;

Config load(const std::string& text) {
    return load_config_string(text, "scen.toml");
}

TEST(ConfigLoader, EmptyFileGivesTheDefaults) {
    EXPECT_EQ(load(""), Config{});
}

TEST(ConfigLoader, OverlaysOnlyTheGivenKeys) {
    const Config c = load("[grains]\ncount = 300\n\n[integration]\nintegrator = \"verlet\"\n");
    Config expected;
    expected.grains.count = 300;
    expected.integration.integrator = IntegratorKind::VelocityVerlet;
    EXPECT_EQ(c, expected);
}

TEST(ConfigLoader, ReadsEveryKindOfValue) {
    const Config c = load(R"([scenario]
name = "x"
seed = 42
steps = 123456789012
[grains]
distribution = "gaussian"
radius_m = 2e-3
inertia = "disc"
[pipe]
wall = "flat"
wall_rows_aligned = false
wall_mass = "density"
[contact]
clamp_normal = true
[output]
trajectory_format = "both"
figure_format = "svg"
checkpoint_every = 7
)");
    EXPECT_EQ(c.scenario.name, "x");
    EXPECT_EQ(c.scenario.seed, 42u);
    EXPECT_EQ(c.scenario.steps, 123456789012);
    EXPECT_EQ(c.grains.distribution, RadiusDistribution::Gaussian);
    EXPECT_EQ(c.grains.radius_m, 2e-3);
    EXPECT_EQ(c.grains.inertia, InertiaShape::Disc);
    EXPECT_EQ(c.pipe.wall, WallKind::Flat);
    EXPECT_FALSE(c.pipe.wall_rows_aligned);
    EXPECT_EQ(c.pipe.wall_mass, WallMass::Density);
    EXPECT_TRUE(c.contact.clamp_normal);
    EXPECT_EQ(c.output.trajectory_format, "both");
    EXPECT_EQ(c.output.figure_format, "svg");
    EXPECT_EQ(c.output.checkpoint_every, 7);
}

TEST(ConfigLoader, AcceptsIntegersForFloats) {
    EXPECT_EQ(load("[pipe]\nlength_m = 7\n").pipe.length_m, 7.0);
}

TEST(ConfigLoader, AcceptsSeedsBeyondInt64AsDigitStrings) {
    EXPECT_EQ(load("[scenario]\nseed = \"18446744073709551615\"\n").scenario.seed,
              18446744073709551615ull);
}

TEST(ConfigLoader, RecordsTheLineOfEveryKey) {
    const Config c = load("# comment\n[grains]\ncount = 300\n\nradius_m = 0.02\n");
    EXPECT_EQ(c.sources.origin("grains.count"), "scen.toml:3");
    EXPECT_EQ(c.sources.origin("grains.radius_m"), "scen.toml:5");
    EXPECT_EQ(c.sources.origin("pipe.length_m"), "scen.toml");  // default kept
}

TEST(ConfigLoader, UnknownKeySuggestsTheNearestKey) {
    EXPECT_EQ(input_error([] { load("[scenario]\nseed = 1\n\n\n\n[grains]\ncout = 6\n"); }),
              "scen.toml:7: unknown key 'grains.cout' (did you mean 'grains.count'?)");
}

TEST(ConfigLoader, KeyInTheWrongTableSuggestsItsTable) {
    EXPECT_EQ(input_error([] { load("[grains]\ndt_s = 1e-5\n"); }),
              "scen.toml:2: unknown key 'grains.dt_s' (did you mean 'integration.dt_s'?)");
}

TEST(ConfigLoader, UnknownKeyFarFromAnyHasNoSuggestion) {
    EXPECT_EQ(input_error([] { load("[grains]\nzzzzzzzzzzzzz = 1\n"); }),
              "scen.toml:2: unknown key 'grains.zzzzzzzzzzzzz'");
}

TEST(ConfigLoader, TopLevelKeyIsUnknown) {
    EXPECT_EQ(input_error([] { load("seed = 3\n"); }),
              "scen.toml:1: unknown key 'seed' (did you mean 'scenario.seed'?)");
}

TEST(ConfigLoader, UnknownTable) {
    EXPECT_EQ(input_error([] { load("[grain]\ncount = 3\n"); }),
              "scen.toml:1: unknown table '[grain]' (did you mean '[grains]'?)");
}

TEST(ConfigLoader, NestedTableIsAnUnknownKey) {
    const std::string m = input_error([] { load("[grains]\n[grains.extra]\nx = 1\n"); });
    EXPECT_NE(m.find("unknown key 'grains.extra'"), std::string::npos) << m;
    EXPECT_NE(m.find("scen.toml:2"), std::string::npos) << m;
}

TEST(ConfigLoader, TableGivenAsValue) {
    EXPECT_EQ(input_error([] { load("grains = 5\n"); }),
              "scen.toml:1: 'grains' must be a table [grains] (got integer 5)");
}

TEST(ConfigLoader, TypeErrorsNameFileLineKeyAndValue) {
    EXPECT_EQ(input_error([] { load("[scenario]\n\n[grains]\ncount = \"six\"\n"); }),
              "scen.toml:4: 'grains.count' must be an integer (got string \"six\")");
    EXPECT_EQ(input_error([] { load("[grains]\ncount = 6.5\n"); }),
              "scen.toml:2: 'grains.count' must be an integer (got float 6.5)");
    EXPECT_EQ(input_error([] { load("[grains]\nradius_m = \"big\"\n"); }),
              "scen.toml:2: 'grains.radius_m' must be a number (got string \"big\")");
    EXPECT_EQ(input_error([] { load("[contact]\nclamp_normal = 1\n"); }),
              "scen.toml:2: 'contact.clamp_normal' must be true or false (got integer 1)");
    EXPECT_EQ(input_error([] { load("[scenario]\nname = [1, 2]\n"); }),
              "scen.toml:2: 'scenario.name' must be a string (got an array)");
    EXPECT_EQ(input_error([] { load("[scenario]\nseed = -1\n"); }),
              "scen.toml:2: 'scenario.seed' must be an integer >= 0 (got integer -1)");
    EXPECT_EQ(input_error([] { load("[grains]\ncount = 3000000000\n"); }),
              "scen.toml:2: 'grains.count' must be an integer in [-2147483648, 2147483647] "
              "(got integer 3000000000)");
}

TEST(ConfigLoader, EnumErrorsListTheChoices) {
    EXPECT_EQ(input_error([] { load("[grains]\ndistribution = \"gauss\"\n"); }),
              "scen.toml:2: 'grains.distribution' must be one of \"monodisperse\", "
              "\"gaussian\" (got string \"gauss\")");
    EXPECT_EQ(input_error([] { load("[output]\nfigure_format = \"jpg\"\n"); }),
              "scen.toml:2: 'output.figure_format' must be one of \"png\", \"svg\", \"pdf\" "
              "(got string \"jpg\")");
    EXPECT_EQ(input_error([] { load("[integration]\nintegrator = 3\n"); }),
              "scen.toml:2: 'integration.integrator' must be one of \"gear\", \"verlet\" "
              "(got integer 3)");
}

TEST(ConfigLoader, SyntaxErrorsGiveLineAndColumn) {
    const std::string m = input_error([] { load("[grains]\ncount = 3\nradius_m = = 2\n"); });
    EXPECT_EQ(m.rfind("scen.toml:3:", 0), 0u) << m;
    EXPECT_NE(m.find("TOML syntax error"), std::string::npos) << m;
    const std::string dup = input_error([] { load("[grains]\ncount = 3\ncount = 4\n"); });
    EXPECT_EQ(dup.rfind("scen.toml:3:", 0), 0u) << dup;
}

TEST(ConfigLoader, FileRelativeInitialStateIsResolvedAgainstTheFile) {
    const test::ScratchDir dir;
    const auto path = dir.write("scen.toml", "[grains]\ninitial_state = \"states/start.csv\"\n");
    const Config c = load_config_file(path);
    EXPECT_EQ(
        c.grains.initial_state,
        std::filesystem::absolute(dir.path() / "states/start.csv").lexically_normal().string());
    EXPECT_EQ(c.sources.origin("grains.initial_state"), path.string() + ":2");
}

TEST(ConfigLoader, AbsoluteInitialStateIsKept) {
    const test::ScratchDir dir;
    const auto path = dir.write("scen.toml", "[grains]\ninitial_state = \"/data/start.csv\"\n");
    EXPECT_EQ(load_config_file(path).grains.initial_state, "/data/start.csv");
}

TEST(ConfigLoader, StringWithoutBaseDirKeepsRelativePaths) {
    EXPECT_EQ(load("[grains]\ninitial_state = \"a/b.csv\"\n").grains.initial_state, "a/b.csv");
}

TEST(ConfigLoader, MissingFileNamesThePath) {
    const std::string m = input_error([] { load_config_file("/nonexistent/dir/scen.toml"); });
    EXPECT_NE(m.find("/nonexistent/dir/scen.toml"), std::string::npos) << m;
    EXPECT_NE(m.find("cannot read"), std::string::npos) << m;
}

TEST(ConfigLoader, FileErrorsNameTheFile) {
    const test::ScratchDir dir;
    const auto path = dir.write("mine.toml", "[integration]\n\ndt_s = \"small\"\n");
    EXPECT_EQ(input_error([&] { load_config_file(path); }),
              path.string() + ":3: 'integration.dt_s' must be a number (got string \"small\")");
}

}  // namespace
}  // namespace granpipe
