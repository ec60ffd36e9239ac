// Built-in scenarios, resolve_scenario(), and the shipped scenarios/*.toml files.
#include "scenario/builtin_scenarios.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "scenario/config_loader.hpp"
#include "scenario/config_validate.hpp"
#include "scenario/config_writer.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

std::filesystem::path source_dir() {
    const char* dir = std::getenv("GRANPIPE_SOURCE");
    return dir != nullptr ? dir : ".";
}

TEST(Builtins, PaperRunIsExactlyTheDefaults) {
    const auto& list = builtin_scenarios();
    ASSERT_EQ(list.size(), 2u);
    EXPECT_EQ(list[0].name, "poschel1992");
    EXPECT_EQ(list[0].config, Config{});
    EXPECT_EQ(list[0].description, Config{}.scenario.description);
}

TEST(Builtins, GaussianTwinDiffersOnlyInRadiiAndName) {
    const auto& gauss = builtin_scenarios()[1];
    EXPECT_EQ(gauss.name, "poschel1992-gauss");
    Config expected;
    expected.scenario.name = "poschel1992-gauss";
    expected.scenario.description = gauss.config.scenario.description;
    expected.grains.distribution = RadiusDistribution::Gaussian;
    expected.grains.radius_sigma_rel = 0.1;
    EXPECT_EQ(gauss.config, expected);
    EXPECT_NE(gauss.description, Config{}.scenario.description);
}

TEST(Builtins, AllValidateWithoutWarnings) {
    for (const auto& b : builtin_scenarios()) {
        EXPECT_NO_THROW(validate(b.config)) << b.name;
        EXPECT_TRUE(collect_warnings(b.config).empty()) << b.name;
    }
}

// GRANPIPE_REGENERATE=1 rewrites scenarios/<name>.toml from the built-ins first.
TEST(Builtins, ShippedFilesAreTheGeneratedBuiltins) {
    for (const auto& b : builtin_scenarios()) {
        const auto path = source_dir() / "scenarios" / (b.name + ".toml");
        if (std::getenv("GRANPIPE_REGENERATE") != nullptr) std::ofstream(path) << to_toml(b.config);
        ASSERT_TRUE(std::filesystem::exists(path)) << path;
        EXPECT_EQ(load_config_file(path), b.config) << path;
        std::ifstream in(path);
        std::ostringstream text;
        text << in.rdbuf();
        EXPECT_EQ(text.str(), to_toml(b.config)) << "regenerate " << path << " with to_toml";
    }
}

TEST(Resolve, ByNameAndByPath) {
    EXPECT_EQ(resolve_scenario("poschel1992-gauss"), builtin_scenarios()[1].config);
    EXPECT_EQ(resolve_scenario("poschel1992").sources.base, "built-in scenario 'poschel1992'");
    const test::ScratchDir dir;
    const auto path = dir.write("mine.toml", "[grains]\ncount = 12\n");
    const Config c = resolve_scenario(path.string());
    EXPECT_EQ(c.grains.count, 12);
    EXPECT_EQ(c.sources.origin("grains.count"), path.string() + ":2");
}

TEST(Resolve, UnknownNameListsTheBuiltins) {
    EXPECT_EQ(test::input_error([] { resolve_scenario("poschel"); }),
              "unknown scenario 'poschel': neither a built-in scenario (poschel1992, "
              "poschel1992-gauss) nor an existing file");
}

}  // namespace
}  // namespace granpipe
