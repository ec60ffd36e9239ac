// `granpipe ensemble`: the seed given (as --seed or --first-seed, one option) is the seed
// the runs use, and a seed out of range is refused before anything is written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace granpipe::testing {
namespace {

const std::string kTinyEnsemble =
    " --seeds 2 --steps 2000 --seed-bootstrap 1 --bootstrap 1 --no-figures -q";

TEST(CliEnsemble, RunsTheSeedsItIsGiven) {
    for (const std::string option : {"--seed", "--first-seed"}) {
        ScratchDir dir;
        const CliResult r =
            run_cli("ensemble --out e " + option + " 7" + kTinyEnsemble, dir.path());
        ASSERT_EQ(r.status, 0) << option << ": " << r.output;
        const auto e = nlohmann::json::parse(read_text(dir / "e" / "ensemble.json"));
        EXPECT_EQ(e["seeds"], nlohmann::json::array({7, 8})) << option;
        for (const char* seed : {"seed-0007", "seed-0008"}) {
            const fs::path run = dir / "e" / seed;
            ASSERT_TRUE(fs::exists(run / "config.toml")) << option << ": " << seed;
            const std::string want = std::string("seed = ") + (seed[8] == '7' ? "7" : "8");
            EXPECT_NE(read_text(run / "config.toml").find(want), std::string::npos)
                << option << ": " << seed;
        }
        EXPECT_FALSE(fs::exists(dir / "e" / "seed-0001")) << option;
    }
}

TEST(CliEnsemble, HasOneSeedOption) {
    ScratchDir dir;
    const CliResult help = run_cli("ensemble --help", dir.path());
    ASSERT_EQ(help.status, 0);
    EXPECT_NE(help.output.find("--first-seed,--seed"), std::string::npos) << help.output;
    EXPECT_EQ(help.output.find("(scenario.seed)"), std::string::npos) << help.output;
    const CliResult both =
        run_cli("ensemble --out e --seed 3 --first-seed 4" + kTinyEnsemble, dir.path());
    EXPECT_EQ(both.status, 2) << both.output;
    EXPECT_FALSE(fs::exists(dir / "e"));
}

TEST(CliEnsemble, RefusesSeedsOutOfRangeBeforeWriting) {
    ScratchDir dir;
    for (const std::string seed :
         {"-1", "18446744073709551616", "1e3", "18446744073709551615"}) {  // the last: + 1
        const CliResult r = run_cli("ensemble --out e --seed " + seed + kTinyEnsemble, dir.path());
        EXPECT_EQ(r.status, 2) << seed << ": " << r.output;
        EXPECT_NE(r.output.find(seed), std::string::npos) << seed << ": " << r.output;
        EXPECT_FALSE(fs::exists(dir / "e")) << seed;
    }
}

}  // namespace
}  // namespace granpipe::testing
