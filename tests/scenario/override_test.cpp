// The CLI's --set table.key=value overrides.
#include <gtest/gtest.h>

#include "scenario/config_loader.hpp"
#include "scenario/config_validate.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

using test::input_error;

TEST(Override, SetsOneKeyAndRecordsTheSource) {
    Config c;
    apply_override(c, "grains.count=300");
    Config expected;
    expected.grains.count = 300;
    EXPECT_EQ(c, expected);
    EXPECT_EQ(c.sources.origin("grains.count"), "--set grains.count=300");
}

TEST(Override, ValuesAreTomlValues) {
    Config c;
    apply_override(c, "integration.dt_s=2e-5");
    apply_override(c, "pipe.length_m = 3");
    apply_override(c, "output.figures=false");
    apply_override(c, "grains.distribution=\"gaussian\"");
    EXPECT_EQ(c.integration.dt_s, 2e-5);
    EXPECT_EQ(c.pipe.length_m, 3.0);
    EXPECT_FALSE(c.output.figures);
    EXPECT_EQ(c.grains.distribution, RadiusDistribution::Gaussian);
}

TEST(Override, BareWordsAreStringsForStringKeys) {
    Config c;
    apply_override(c, "grains.distribution=gaussian");
    apply_override(c, "scenario.name=2024");
    apply_override(c, "scenario.description=a long run");
    EXPECT_EQ(c.grains.distribution, RadiusDistribution::Gaussian);
    EXPECT_EQ(c.scenario.name, "2024");
    EXPECT_EQ(c.scenario.description, "a long run");
}

TEST(Override, RelativePathsAreResolvedAgainstTheWorkingDirectory) {
    Config c;
    apply_override(c, "grains.initial_state=start.csv");
    EXPECT_EQ(c.grains.initial_state, (std::filesystem::current_path() / "start.csv").string());
}

TEST(Override, Errors) {
    Config c;
    EXPECT_EQ(input_error([&] { apply_override(c, "grains.cout=3"); }),
              "--set grains.cout=3: unknown key 'grains.cout' (did you mean 'grains.count'?)");
    EXPECT_EQ(input_error([&] { apply_override(c, "count=3"); }),
              "--set count=3: unknown key 'count' (did you mean 'grains.count'?)");
    EXPECT_EQ(input_error([&] { apply_override(c, "grains.count"); }),
              "--set grains.count: expected table.key=value, e.g. grains.count=300");
    EXPECT_EQ(input_error([&] { apply_override(c, "grains.count=six"); }),
              "--set grains.count=six: 'grains.count' must be an integer (got string \"six\")");
    EXPECT_EQ(input_error([&] { apply_override(c, "grains.distribution=gauss"); }),
              "--set grains.distribution=gauss: 'grains.distribution' must be one of "
              "\"monodisperse\", \"gaussian\" (got string \"gauss\")");
    EXPECT_EQ(input_error([&] { apply_override(c, "grains.count=3\nx=4"); }),
              "--set grains.count=3\nx=4: 'grains.count' must be an integer (got string "
              "\"3\nx=4\")");
    EXPECT_EQ(c, Config{});  // failed overrides change nothing
}

TEST(Override, ValidationErrorsNameTheOverride) {
    Config c = load_config_string("[grains]\ncount = 10\n", "scen.toml");
    apply_override(c, "grains.count=-3");
    EXPECT_EQ(input_error([&] { validate(c); }),
              "--set grains.count=-3: 'grains.count' must be >= 1 (got -3)");
}

}  // namespace
}  // namespace granpipe
