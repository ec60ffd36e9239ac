// Bad input: one clear message naming the problem, exit status 2, no run directory left.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

#include "cli_test_util.hpp"

namespace granpipe::testing {
namespace {

bool has_run_dirs(const fs::path& cwd) {
    return fs::exists(cwd / "runs") && !fs::is_empty(cwd / "runs");
}

TEST(CliErrors, UnknownKeyNamesFileLineAndSuggestion) {
    ScratchDir dir;
    std::ofstream(dir / "s.toml") << "[grains]\ncount = 10\ncout = 3\n";
    const CliResult r = run_cli("run s.toml --steps 10", dir.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("s.toml:3"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("grains.cout"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("grains.count"), std::string::npos) << r.output;
    EXPECT_FALSE(has_run_dirs(dir.path()));
}

TEST(CliErrors, OutOfRangeOverrideNamesKeyAndRange) {
    ScratchDir dir;
    const CliResult r = run_cli("run --set integration.dt_s=-1e-5 --steps 10", dir.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("integration.dt_s"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("in [1e-15, 1] s"), std::string::npos) << r.output;
    EXPECT_FALSE(has_run_dirs(dir.path()));
}

TEST(CliErrors, TooManyGrainsSaysHowManyFitAndLeavesNoDirectory) {
    ScratchDir dir;
    const CliResult r = run_cli("run --set grains.count=2000 --steps 10 --out r", dir.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("grains.count"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("at most"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "r"));
}

TEST(CliErrors, MissingScenarioFile) {
    ScratchDir dir;
    const CliResult r = run_cli("run nothere.toml", dir.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("nothere"), std::string::npos) << r.output;
}

TEST(CliErrors, MalformedInitialStateNamesFileAndLineAndLeavesNoDirectory) {
    ScratchDir dir;
    std::ofstream(dir / "init.csv")
        << "x,y,radius,vx,vy,omega,fixed\n0.1,0.02,0.01,0,0,0,0\n0.2,abc,0.01,0,0,0,0\n";
    const CliResult r =
        run_cli("run --set grains.initial_state=init.csv --steps 10 --out r", dir.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("init.csv:3"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "r"));
}

TEST(CliErrors, NeverOverwritesAnExistingRun) {
    ScratchDir dir;
    fs::create_directories(dir / "r");
    std::ofstream(dir / "r" / "energies.csv") << "precious\n";
    const CliResult r = run_cli("run --steps 10 --out r", dir.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("--out r"), std::string::npos) << r.output;
    EXPECT_EQ(read_text(dir / "r" / "energies.csv"), "precious\n");
}

TEST(CliErrors, UnknownOptionIsExitTwo) {
    ScratchDir dir;
    EXPECT_EQ(run_cli("run --stepz 10", dir.path()).status, 2);
    EXPECT_EQ(run_cli("frobnicate", dir.path()).status, 2);
}

TEST(CliErrors, CorruptOrForeignCheckpointIsExitTwo) {
    ScratchDir dir;
    ASSERT_EQ(run_cli("run --steps 200 --out r -q --no-figures --no-analysis", dir.path()).status,
              0);
    const fs::path ckpt = dir / "r" / "checkpoint.bin";
    std::string bytes = read_text(ckpt);
    ASSERT_GT(bytes.size(), 1000u);
    std::ofstream(ckpt.string() + ".good", std::ios::binary) << bytes;

    bytes[bytes.size() / 2] ^= 0x5a;  // one flipped byte in the payload
    std::ofstream(ckpt, std::ios::binary) << bytes;
    CliResult r = run_cli("run --resume r --steps 400 -q", dir.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("checksum"), std::string::npos) << r.output;

    std::ofstream(ckpt, std::ios::binary) << bytes.substr(0, bytes.size() - 100);  // truncated
    r = run_cli("run --resume r --steps 400 -q", dir.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;

    // A checkpoint of the version before the contacts' history: refused by name.
    std::string old_version = read_text(ckpt.string() + ".good");
    const std::uint32_t two = 2;
    old_version.replace(12, sizeof two, reinterpret_cast<const char*>(&two), sizeof two);
    std::ofstream(ckpt, std::ios::binary) << old_version;
    r = run_cli("run --resume r --steps 400 -q", dir.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("checkpoint version 2, this granpipe reads version 3 (written by an "
                            "older granpipe, before runs had ids or the contacts' history"),
              std::string::npos)
        << r.output;

    std::ofstream(ckpt, std::ios::binary) << "this is not a checkpoint at all, just text";
    r = run_cli("run --resume r --steps 400 -q", dir.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("not a granpipe checkpoint"), std::string::npos) << r.output;
}

TEST(CliErrors, NumericFlagsAreReadWholeAndInRange) {
    // --seed -1 and 2^64 once became 18446744073709551615, --steps 1e20 INT64_MAX.
    ScratchDir dir;
    const struct {
        const char* args;
        const char* expected;
    } cases[] = {
        {"run --seed -1 --steps 5 --out r",
         "--seed: must be an integer in [0, 18446744073709551615] (got '-1')"},
        {"run --seed 18446744073709551616 --steps 5 --out r",
         "--seed: must be an integer in [0, 18446744073709551615] (got '18446744073709551616')"},
        {"run --steps 1e20 --out r",
         "--steps: must be an integer in [0, 1000000000000000] (got '1e20')"},
        {"run --steps -5 --out r",
         "--steps: must be an integer in [0, 1000000000000000] (got '-5')"},
        {"ensemble --first-seed -1 --seeds 1 --steps 5 --out r",
         "--first-seed: must be an integer in [0, 18446744073709551615] (got '-1')"},
        {"twin --epsilon nan --steps 5 --out r",
         "--epsilon: must be a finite number in (0, 1] (got 'nan')"},
    };
    for (const auto& c : cases) {
        const CliResult r = run_cli(c.args, dir.path());
        EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.args << "\n" << r.output;
        EXPECT_FALSE(fs::exists(dir / "r")) << c.args;
        EXPECT_FALSE(has_run_dirs(dir.path())) << c.args;
    }
}

TEST(CliErrors, ResumeWithNegativeStepsChangesNothing) {
    ScratchDir dir;
    ASSERT_EQ(run_cli("run --steps 50 --out r -q --no-figures --no-analysis", dir.path()).status,
              0);
    const std::string config = read_text(dir / "r" / "config.toml");
    const std::string summary = read_text(dir / "r" / "summary.json");
    const CliResult r = run_cli("run --resume r --steps -5 -q", dir.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("--steps: must be an integer in [0, 1000000000000000] (got '-5')"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(read_text(dir / "r" / "config.toml"), config);
    EXPECT_EQ(read_text(dir / "r" / "summary.json"), summary);
}

}  // namespace
}  // namespace granpipe::testing
