// Commands that take a run directory (run --resume, plot, analyze; compare for ensembles)
// say, when they cannot use it, what is there, what is missing and what state of a run
// that is: e.g. after a SIGKILL before the first checkpoint, which leaves config.toml,
// unfinished .part tables and snapshots, and nothing to resume from.
#include <gtest/gtest.h>

#include "cli_test_util.hpp"

namespace granpipe::testing {
namespace {

const char* const kTables[] = {"energies.csv", "density.csv", "profile.csv", "windows.csv"};

/// A run directory as a kill leaves it: a real run, with its tables turned back into the
/// unfinished .part files a run streams into, and without what a run writes at its end.
/// `with_checkpoint`: killed after a periodic checkpoint, else before the first.
fs::path killed_run(const ScratchDir& dir, bool with_checkpoint) {
    const CliResult r =
        run_cli("run --steps 1000 --out r -q --no-figures --no-analysis", dir.path());
    EXPECT_EQ(r.status, 0) << r.output;
    const fs::path run = dir / "r";
    for (const char* table : kTables) fs::rename(run / table, run / (std::string(table) + ".part"));
    for (const char* end : {"final.csv", "final.data", "summary.json"}) fs::remove(run / end);
    if (!with_checkpoint) fs::remove(run / "checkpoint.bin");
    return run;
}

void expect_contains(const std::string& text, const std::string& part) {
    EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

TEST(CliRunDirectory, KilledBeforeTheFirstCheckpointSaysWhatIsThereAndWhatIsMissing) {
    ScratchDir dir;
    killed_run(dir, /*with_checkpoint=*/false);
    for (const std::string command : {"run --resume r", "plot r", "analyze r"}) {
        const CliResult r = run_cli(command, dir.path());
        EXPECT_EQ(r.status, 2) << command << ": " << r.output;
        expect_contains(r.output, "r holds config.toml, snapshots/ (1 file)");
        expect_contains(r.output,
                        "unfinished: energies.csv.part, density.csv.part, profile.csv.part, "
                        "windows.csv.part");
        expect_contains(r.output, "missing: checkpoint.bin, final.csv, final.data");
        expect_contains(r.output, "before its first checkpoint");
        expect_contains(r.output, "granpipe run r/config.toml --out");
        EXPECT_EQ(r.output.find("not a granpipe run directory"), std::string::npos) << r.output;
    }
    expect_contains(run_cli("run --resume r", dir.path()).output, "needs checkpoint.bin");
    expect_contains(run_cli("plot r", dir.path()).output, "needs energies.csv, density.csv");
}

TEST(CliRunDirectory, KilledAfterACheckpointPointsToResume) {
    ScratchDir dir;
    killed_run(dir, /*with_checkpoint=*/true);
    const CliResult r = run_cli("plot r", dir.path());
    EXPECT_EQ(r.status, 2) << r.output;
    expect_contains(r.output, "killed after a checkpoint");
    expect_contains(r.output, "granpipe run --resume r");
    EXPECT_FALSE(fs::exists(dir / "r" / "figures")) << "plot wrote before it checked";
}

TEST(CliRunDirectory, NotARunDirectorySaysWhatItIs) {
    ScratchDir dir;
    fs::create_directories(dir / "empty");
    expect_contains(run_cli("analyze empty", dir.path()).output, "empty is empty");
    expect_contains(run_cli("plot nowhere", dir.path()).output, "nowhere does not exist");
    fs::create_directories(dir / "other");
    std::ofstream(dir / "other" / "notes.txt") << "x";
    const CliResult r = run_cli("run --resume other", dir.path());
    EXPECT_EQ(r.status, 2);
    expect_contains(r.output, "other entries: notes.txt");
    expect_contains(r.output, "not what a granpipe run writes");
}

TEST(CliRunDirectory, AStoppedEnsembleSaysWhatItHolds) {
    ScratchDir dir;
    killed_run(dir, true);
    fs::create_directories(dir / "ens");
    fs::rename(dir / "r", dir / "ens" / "seed-0001");
    const CliResult r = run_cli("compare ens ens", dir.path());
    EXPECT_EQ(r.status, 2) << r.output;
    expect_contains(r.output, "ens: no ensemble.json; it holds 1 seed-<S>/ run directories");
}

}  // namespace
}  // namespace granpipe::testing
