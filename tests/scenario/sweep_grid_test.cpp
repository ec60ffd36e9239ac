// The grid of a sweep: --vary lists and ranges, the points' order and labels, the [sweep]
// table of a file, the members' Configs through the --set path, and the messages that
// name the --vary argument or the file line of a refused value.
#include "scenario/sweep_grid.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "scenario/config_loader.hpp"
#include "scenario/sweep_presets.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

using test::input_error;

std::vector<std::string> values(const std::string& spec) {
    return parse_vary(spec, "--vary " + spec).values;
}

TEST(SweepGrid, ListsAreTakenAsWritten) {
    const SweepAxis a = parse_vary("grains.count = 100, 300,600", "--vary x");
    EXPECT_EQ(a.key, "grains.count");
    EXPECT_EQ(a.values, (std::vector<std::string>{"100", "300", "600"}));
    EXPECT_EQ(a.origin, "--vary x");
    EXPECT_EQ(values("contact.normal_model=linear"), std::vector<std::string>{"linear"});
}

TEST(SweepGrid, RangesAreLinearOrLogWithExactEnds) {
    EXPECT_EQ(values("contact.mu=0:1:5"),
              (std::vector<std::string>{"0", "0.25", "0.5", "0.75", "1"}));
    EXPECT_EQ(values("grains.count=100:900:5"),
              (std::vector<std::string>{"100", "300", "500", "700", "900"}));
    EXPECT_EQ(values("integration.dt_s=1e-6:1e-4:3:log"),
              (std::vector<std::string>{"1e-06", "1e-05", "0.0001"}));
    EXPECT_EQ(values("pipe.width_m=0.05:0.06:2"), (std::vector<std::string>{"0.05", "0.06"}));
    // Integral values come out as integers; others as doubles that read back exactly.
    const std::vector<std::string> log = values("grains.count=1:100:3:log");
    EXPECT_EQ(log, (std::vector<std::string>{"1", "10", "100"}));
}

TEST(SweepGrid, MalformedSpecsNameTheArgument) {
    for (const std::string spec :
         {"grains.count", "=1,2", "grains.count=", "grains.count=1,,2", "grains.count=1,1",
          "contact.mu=0:1", "contact.mu=0:1:1", "contact.mu=0:1:x", "contact.mu=a:1:3",
          "contact.mu=0:1:3:lin", "contact.mu=0:1:3:log", "contact.mu=1:1:3",
          "contact.mu=0:1:100000"}) {
        const std::string m = input_error([&] { parse_vary(spec, "--vary " + spec); });
        EXPECT_EQ(m.rfind("--vary " + spec + ":", 0), 0u) << spec << ": " << m;
    }
    EXPECT_NE(input_error([] { parse_vary("contact.mu=0:1:1", "o"); }).find("n in [2, 10000]"),
              std::string::npos);
}

TEST(SweepGrid, PointsRunTheLastAxisFastest) {
    const SweepGrid g(
        {parse_vary("grains.count=100,200", "a"), parse_vary("contact.mu=0,0.5,1", "b")});
    ASSERT_EQ(g.points(), 6u);
    EXPECT_EQ(g.values_at(0), (std::vector<std::string>{"100", "0"}));
    EXPECT_EQ(g.values_at(2), (std::vector<std::string>{"100", "1"}));
    EXPECT_EQ(g.values_at(3), (std::vector<std::string>{"200", "0"}));
    EXPECT_EQ(g.label(4), "grains.count=200,contact.mu=0.5");
    EXPECT_EQ(SweepGrid().points(), 1u);
    EXPECT_EQ(SweepGrid().label(0), "");
    const SweepGrid path({parse_vary("grains.initial_state=a/b c.csv", "p")});
    EXPECT_EQ(path.label(0), "grains.initial_state=a_b_c.csv");
}

TEST(SweepGrid, AKeyVariedTwiceOrTheSeedIsRefused) {
    EXPECT_NE(
        input_error([] {
            SweepGrid({parse_vary("grains.count=1,2", "a"), parse_vary("grains.count=3", "b")});
        }).find("b: 'grains.count' is varied twice"),
        std::string::npos);
    EXPECT_NE(
        input_error([] { SweepGrid({parse_vary("scenario.seed=1,2", "s")}); }).find("--seeds"),
        std::string::npos);
}

TEST(SweepGrid, MembersAreMadeThroughTheSetPath) {
    Config base;
    const SweepGrid g({parse_vary("grains.count=100,300", "--vary grains.count=100,300"),
                       parse_vary("contact.mu=0:1:3", "--vary contact.mu=0:1:3")});
    const Config c = sweep_member_config(base, g, 3, 7);
    Config want = base;
    apply_override(want, "grains.count=300");
    apply_override(want, "contact.mu=0");
    want.scenario.seed = 7;
    EXPECT_EQ(c, want);
    EXPECT_EQ(c.sources.origin("grains.count"), "--vary grains.count=100,300 (grains.count=300)");
}

TEST(SweepGrid, RefusedValuesNameTheVaryArgumentAndTheRange) {
    const Config base;
    // Not a key, not the key's type, out of its range.
    const std::string unknown = input_error([&] {
        sweep_member_config(base, SweepGrid({parse_vary("grains.cout=1", "--vary grains.cout=1")}),
                            0, 1);
    });
    EXPECT_EQ(unknown.rfind("--vary grains.cout=1 (grains.cout=1): unknown key", 0), 0u) << unknown;
    EXPECT_NE(unknown.find("grains.count"), std::string::npos) << unknown;
    const std::string type = input_error([&] {
        sweep_member_config(
            base, SweepGrid({parse_vary("grains.count=1:2:3", "--vary grains.count=1:2:3")}), 1, 1);
    });
    EXPECT_EQ(type.rfind("--vary grains.count=1:2:3 (grains.count=1.5):", 0), 0u) << type;
    EXPECT_NE(type.find("integer"), std::string::npos) << type;
    const std::string range = input_error([&] {
        sweep_member_config(
            base, SweepGrid({parse_vary("contact.mu=-1,0", "--vary contact.mu=-1,0")}), 0, 1);
    });
    EXPECT_EQ(range.rfind("--vary contact.mu=-1,0 (contact.mu=-1): 'contact.mu' must be", 0), 0u)
        << range;
}

TEST(SweepGrid, AMemberRefusedForABaseKeyNamesItsGridPoint) {
    Config base;
    apply_override(base, "grains.count=600");  // fits the paper's pipe, not a narrower one
    const SweepGrid g({parse_vary("pipe.width_m=0.05,0.04", "--vary pipe.width_m=0.05,0.04")});
    EXPECT_NO_THROW(sweep_member_config(base, g, 0, 1));
    const std::string m = input_error([&] { sweep_member_config(base, g, 1, 1); });
    EXPECT_EQ(m.rfind("the sweep's point pipe.width_m=0.04: --set grains.count=600: ", 0), 0u) << m;
    EXPECT_NE(m.find("fit"), std::string::npos) << m;
}

class SweepFile : public ::testing::Test {
  protected:
    std::filesystem::path write(const std::string& text) {
        const std::filesystem::path p = dir_.path() / "scen.toml";
        std::ofstream(p) << text;
        return p;
    }
    test::ScratchDir dir_;
};

TEST_F(SweepFile, TableIsReadWithLines) {
    const auto p = write(
        "[grains]\ncount = 300\n\n[sweep]\nvary = [\"contact.mu=0,1\",\n  "
        "\"pipe.width_m=0.05:0.07:3\"]\nseeds = 3\nfirst_seed = 5\nbootstrap = 10\n");
    const std::optional<SweepFileTable> t = read_sweep_table(p);
    ASSERT_TRUE(t);
    ASSERT_EQ(t->axes.size(), 2u);
    EXPECT_EQ(t->axes[1].values, (std::vector<std::string>{"0.05", "0.06", "0.07"}));
    EXPECT_EQ(t->axes[1].origin, p.string() + ":6");
    EXPECT_EQ(t->seeds, 3u);
    EXPECT_EQ(t->first_seed, 5u);
    EXPECT_EQ(t->bootstrap, 10u);
    // The rest of the file is the base scenario; other commands ignore the table.
    EXPECT_EQ(load_config_file(p).grains.count, 300);
    EXPECT_FALSE(read_sweep_table(write("[grains]\ncount = 300\n")));
    EXPECT_FALSE(read_sweep_table("poschel1992"));
}

TEST_F(SweepFile, MalformedTablesNameTheLine) {
    const auto at = [&](const std::string& text) {
        const auto p = write(text);
        return input_error([&] { read_sweep_table(p); }).substr(p.string().size());
    };
    EXPECT_EQ(at("[sweep]\nvary = \"contact.mu=0,1\"\n").rfind(":2:", 0), 0u);
    EXPECT_EQ(at("[sweep]\nvary = [\"contact.mu=0,1\", 3]\n").rfind(":2:", 0), 0u);
    EXPECT_EQ(at("[sweep]\n\nvary = [\"contact.mu=0:1:1\"]\n").rfind(":3:", 0), 0u);
    EXPECT_EQ(at("[sweep]\nseeds = 0\n").rfind(":2:", 0), 0u);
    EXPECT_EQ(at("[sweep]\nsed = 2\n").rfind(":2:", 0), 0u);
    EXPECT_NE(at("[sweep]\nsed = 2\n").find("vary, seeds, first_seed, bootstrap"),
              std::string::npos);
    EXPECT_EQ(at("sweep = 3\n").rfind(":1:", 0), 0u);
}

TEST_F(SweepFile, TheDefinitionReadsBackAsTheSameSweep) {
    Config base;
    base.grains.count = 200;
    const SweepGrid g({parse_vary("contact.mu=0:1:3", "a"), parse_vary("pipe.width_m=0.05", "b")});
    const SweepSettings s{4, 9, 50};
    const std::string text = sweep_definition_toml(base, g, s);
    const auto p = write(text);
    const std::optional<SweepFileTable> t = read_sweep_table(p);
    ASSERT_TRUE(t);
    const SweepSettings back{*t->seeds, *t->first_seed, *t->bootstrap};
    EXPECT_EQ(sweep_definition_toml(load_config_file(p), SweepGrid(t->axes), back), text);
    EXPECT_NE(text.find("vary = [\"contact.mu=0,0.5,1\", \"pipe.width_m=0.05\"]"),
              std::string::npos)
        << text;
}

TEST(SweepPresets, GridsOfTheIssueThatEveryMemberAccepts) {
    const SweepGrid filling({parse_vary(sweep_preset("filling").vary.at(0), "filling")});
    ASSERT_EQ(filling.points(), 6u);
    EXPECT_EQ(filling.values_at(0), std::vector<std::string>{"100"});
    EXPECT_EQ(filling.values_at(1), std::vector<std::string>{"200"});
    EXPECT_EQ(filling.values_at(5), std::vector<std::string>{"600"});
    const SweepGrid friction({parse_vary(sweep_preset("friction").vary.at(0), "friction")});
    ASSERT_EQ(friction.points(), 11u);
    EXPECT_EQ(friction.values_at(3), std::vector<std::string>{"0.3"});
    EXPECT_EQ(friction.values_at(10), std::vector<std::string>{"1"});
    for (const SweepPreset& p : sweep_presets()) {
        std::vector<SweepAxis> axes;
        for (const std::string& spec : p.vary) axes.push_back(parse_vary(spec, p.name));
        const SweepGrid g(axes);
        for (std::size_t i = 0; i < g.points(); ++i)
            EXPECT_NO_THROW(sweep_member_config(Config{}, g, i, 1)) << p.name << " " << i;
        EXPECT_GE(p.seeds, 2u) << p.name;  // a standard error per point
    }
    EXPECT_NE(input_error([] { sweep_preset("widht"); }).find("(the presets: filling, friction)"),
              std::string::npos);
}

}  // namespace
}  // namespace granpipe
