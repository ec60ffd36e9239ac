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
              "--set grains.count: no '=' (expected table.key=value, e.g. grains.count=300)");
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

TEST(Override, MalformedAssignments) {
    Config c;
    const auto error = [&](const char* assignment) {
        return input_error([&] { apply_override(c, assignment); });
    };
    EXPECT_EQ(error("=5"),
              "--set =5: no key before '=' (expected table.key=value, e.g. "
              "grains.count=300)");
    EXPECT_EQ(error(" = "),
              "--set  = : no key before '=' (expected table.key=value, e.g. "
              "grains.count=300)");
    EXPECT_EQ(error("grains.count="),
              "--set grains.count=: no value after 'grains.count=' "
              "(expected table.key=value, e.g. grains.count=300)");
    EXPECT_EQ(error("grains.=3"),
              "--set grains.=3: no key after 'grains.' (expected "
              "table.key=value, e.g. grains.count=300)");
    EXPECT_EQ(error("grains=3"),
              "--set grains=3: 'grains' is a table, not a key (expected "
              "table.key=value, e.g. grains.count=300)");
    EXPECT_EQ(error("grain.count=3"),
              "--set grain.count=3: unknown table '[grain]' (did you mean '[grains]'?)");
    EXPECT_EQ(error("foo.bar=1"),
              "--set foo.bar=1: unknown table '[foo]' (tables: [scenario], [grains], [pipe], "
              "[contact], [integration], [output])");
    EXPECT_EQ(error("grains.count.x=3"),
              "--set grains.count.x=3: unknown key 'grains.count.x' (did you mean "
              "'grains.count'?)");
    EXPECT_EQ(error("grains.count=[1,2]"),
              "--set grains.count=[1,2]: 'grains.count' must be an integer (got an array)");
    EXPECT_EQ(error("grains.count=1e3"),
              "--set grains.count=1e3: 'grains.count' must be an integer (got float 1000)");
    EXPECT_EQ(error("grains.count=nan"),
              "--set grains.count=nan: 'grains.count' must be an integer (got float nan)");
    EXPECT_EQ(error("grains.count==3"),
              "--set grains.count==3: 'grains.count' must be an integer (got string \"=3\")");
    EXPECT_EQ(error("grains.count=9999999999"),
              "--set grains.count=9999999999: 'grains.count' must be an integer in "
              "[-2147483648, 2147483647] (got integer 9999999999)");
    EXPECT_EQ(error("scenario.seed=-1"),
              "--set scenario.seed=-1: 'scenario.seed' must be an integer >= 0 (got integer -1)");
    EXPECT_EQ(error("scenario.seed=18446744073709551616"),
              "--set scenario.seed=18446744073709551616: 'scenario.seed' must be an integer >= 0 "
              "(got string \"18446744073709551616\")");
    EXPECT_EQ(error("pipe.wall_rows_aligned=1"),
              "--set pipe.wall_rows_aligned=1: 'pipe.wall_rows_aligned' must be true or false "
              "(got integer 1)");
    EXPECT_EQ(c, Config{});
}

TEST(Override, NonFiniteValuesAreRefusedByValidation) {
    for (const char* assignment : {"grains.radius_m=nan", "integration.dt_s=inf",
                                   "integration.gravity_m_s2=-inf", "contact.k_n=+nan"}) {
        Config c;
        apply_override(c, assignment);
        const std::string m = input_error([&] { validate(c); });
        EXPECT_NE(m.find("must be a finite number"), std::string::npos) << m;
        EXPECT_EQ(m.rfind(std::string("--set ") + assignment + ":", 0), 0u) << m;
    }
}

TEST(Override, ValidationErrorsNameTheOverride) {
    Config c = load_config_string("[grains]\ncount = 10\n", "scen.toml");
    apply_override(c, "grains.count=-3");
    EXPECT_EQ(input_error([&] { validate(c); }),
              "--set grains.count=-3: 'grains.count' must be >= 1 (got -3)");
}

}  // namespace
}  // namespace granpipe
