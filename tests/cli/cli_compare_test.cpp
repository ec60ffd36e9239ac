// `granpipe compare`: exit statuses like diff's (0 alike, 1 different, 2 bad input) and a
// compare.json that records what differs between the two sides: every scenario key, the
// seeds, the versions, the observables that differ significantly.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace granpipe::testing {
namespace {

using nlohmann::json;

/// An ensemble.json with one observable, `x`, per seed (and every other key an
/// ensemble.json has, without pooled fits).
json ensemble_with(const std::vector<double>& x, bool with_config = true) {
    const json none{{"available", false}, {"reason", "synthetic"}};
    json e{{"scenario", "synthetic"},
           {"n_seeds", x.size()},
           {"seeds", json::array()},
           {"steps", 1000},
           {"radius_distribution", "monodisperse"},
           {"directory", "synthetic"},
           {"granpipe_version", "0.1.0"},
           {"per_seed", {{"x", x}}},
           {"summary", {{"dominant_wavelength_seeds", {{"dominant", 0}, {"of", 0}}}}},
           {"pooled",
            {{"distances",
              {{"n", 0}, {"pipe_length_m", 6.66}, {"values_m", json::array()}, {"fit", none}}},
             {"time_spectrum", none}}}};
    for (std::size_t k = 0; k < x.size(); ++k) e["seeds"].push_back(k + 1);
    if (with_config) e["config"] = json{{"contact.mu", 0.5}, {"grains.count", 600}};
    return e;
}

void write_json(const fs::path& path, const json& j) {
    std::ofstream(path) << j.dump(1);
}

TEST(CliCompare, ExitsOneWhenAnObservableDiffersSignificantly) {
    ScratchDir dir;
    write_json(dir / "a.json", ensemble_with({1.0, 1.1, 0.9, 1.05, 0.95}));
    write_json(dir / "b.json", ensemble_with({5.0, 5.1, 4.9, 5.05, 4.95}));
    const CliResult r = run_cli("compare a.json b.json --out c", dir.path());
    EXPECT_EQ(r.status, 1) << r.output;
    const json c = json::parse(read_text(dir / "c" / "compare.json"));
    EXPECT_EQ(c["different"], true);
    EXPECT_EQ(c["exit_status"], 1);
    EXPECT_EQ(c["differences"]["measured"], json::array({"x"}));
    EXPECT_EQ(c["differences"]["config"], json::object());  // the same scenario keys
}

TEST(CliCompare, ExitsZeroWhenAlike) {
    ScratchDir dir;
    write_json(dir / "a.json", ensemble_with({1.0, 1.1, 0.9, 1.05, 0.95}));
    write_json(dir / "b.json", ensemble_with({1.02, 0.97, 1.08, 0.93, 1.01}));
    const CliResult r = run_cli("compare a.json b.json", dir.path());
    EXPECT_EQ(r.status, 0) << r.output;
    // Without --out and with nothing to run, compare.json goes to stdout only.
    const auto brace = r.output.find('{');
    ASSERT_NE(brace, std::string::npos) << r.output;
    const json c = json::parse(r.output.substr(brace, r.output.rfind('}') - brace + 1));
    EXPECT_EQ(c["different"], false);
    EXPECT_EQ(c["exit_status"], 0);
    EXPECT_TRUE(c["differences"]["measured"].empty());
}

TEST(CliCompare, BadInputIsTwo) {
    ScratchDir dir;
    write_json(dir / "a.json", ensemble_with({1.0, 1.1, 0.9}));
    std::ofstream(dir / "broken.json") << "{\"per_seed\": [";
    EXPECT_EQ(run_cli("compare a.json broken.json", dir.path()).status, 2);
    EXPECT_EQ(run_cli("compare a.json no-such-scenario", dir.path()).status, 2);
}

TEST(CliCompare, RefusesAnEnsembleThatLacksAKeyNamingIt) {
    // A renamed or missing key is bad input, not an empty part: without "pooled" the KS
    // test on the distances would silently not be made.
    ScratchDir dir;
    write_json(dir / "a.json", ensemble_with({1.0, 1.1, 0.9}));
    json b = ensemble_with({1.0, 1.1, 0.9});
    b.erase("pooled");
    write_json(dir / "b.json", b);
    const CliResult r = run_cli("compare a.json b.json --out c", dir.path());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("b.json: key '/pooled' is missing"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "c" / "compare.json"));
    b = ensemble_with({1.0, 1.1, 0.9});
    b["per_seed"]["x"][1] = "1.1";
    write_json(dir / "b.json", b);
    const CliResult typed = run_cli("compare a.json b.json", dir.path());
    EXPECT_EQ(typed.status, 2) << typed.output;
    EXPECT_NE(typed.output.find("key '/per_seed/x/1' is a string, not a number"), std::string::npos)
        << typed.output;
}

TEST(CliCompare, SaysWhenASideRecordsNoConfig) {
    ScratchDir dir;
    write_json(dir / "a.json", ensemble_with({1.0, 1.1, 0.9}));
    write_json(dir / "b.json", ensemble_with({1.0, 1.1, 0.9}, /*with_config=*/false));
    ASSERT_EQ(run_cli("compare a.json b.json --out c", dir.path()).status, 0);
    const json d = json::parse(read_text(dir / "c" / "compare.json"))["differences"];
    EXPECT_TRUE(d["config"].is_null());
    EXPECT_EQ(d["config_not_recorded_by"], json::array({"b"}));
}

TEST(CliCompare, RecordsEveryScenarioKeyTheSeedsAndTheVersions) {
    ScratchDir dir;
    const std::string tiny =
        " --seeds 2 --steps 2000 --seed-bootstrap 1 --bootstrap 1 --no-figures -q";
    ASSERT_EQ(run_cli("ensemble --out a" + tiny, dir.path()).status, 0);
    ASSERT_EQ(
        run_cli("ensemble --out b --first-seed 2 --set contact.mu=0.3" + tiny, dir.path()).status,
        0);
    const CliResult r = run_cli("compare a b --out c", dir.path());
    ASSERT_TRUE(r.status == 0 || r.status == 1) << r.output;
    const json c = json::parse(read_text(dir / "c" / "compare.json"));
    EXPECT_EQ(c["exit_status"], r.status);
    const json& d = c["differences"];
    EXPECT_EQ(d["config"], (json{{"contact.mu", {{"a", 0.5}, {"b", 0.3}}}})) << d.dump(1);
    EXPECT_EQ(d["seeds"]["a"], json::array({1, 2}));
    EXPECT_EQ(d["seeds"]["b"], json::array({2, 3}));
    EXPECT_EQ(d["seeds"]["shared"], json::array({2}));
    EXPECT_EQ(d["granpipe_version"]["a"], c["granpipe_version"]);
    EXPECT_EQ(d["granpipe_version"]["same"], true);
    EXPECT_EQ(d["measured"], c["differing"]);
}

TEST(CliCompare, HelpListsTheExitStatuses) {
    ScratchDir dir;
    const CliResult r = run_cli("compare --help", dir.path());
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.output.find("0 no observable differs significantly, 1 at least one"),
              std::string::npos)
        << r.output;
}

}  // namespace
}  // namespace granpipe::testing
