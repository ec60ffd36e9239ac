// `granpipe run` end to end: the outputs, determinism, checkpoint and resume (also
// after SIGINT), an output used as input.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run_util.hpp"
#include "io/csv_state.hpp"
#include "io/csv_table.hpp"
#include "io/lammps_data.hpp"
#include "io/lammps_dump.hpp"

namespace granpipe::testing {
namespace {

const std::string kQuick = " -q --no-figures --no-analysis";

void expect_same_files(const fs::path& a, const fs::path& b,
                       const std::vector<std::string>& names) {
    for (const auto& n : names) {
        ASSERT_TRUE(fs::exists(a / n)) << a / n;
        ASSERT_TRUE(fs::exists(b / n)) << b / n;
        EXPECT_EQ(read_text(a / n), read_text(b / n)) << n << " differs";
    }
}

TEST(CliRun, WritesEveryOutputAndASummaryLast) {
    ScratchDir dir;
    const CliResult r = run_cli("run --steps 2000 --out r --no-figures --no-analysis", dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* f : {"config.toml", "energies.csv", "density.csv", "profile.csv",
                          "windows.csv", "final.csv", "checkpoint.bin", "summary.json"}) {
        EXPECT_TRUE(fs::exists(dir / "r" / f)) << f;
    }
    const NumericTable e = read_numeric_csv(dir / "r" / "energies.csv");
    EXPECT_EQ(e.header, (std::vector<std::string>{"step", "time", "e_kin", "e_rot", "e_kin_axial",
                                                  "e_kin_transverse"}));
    ASSERT_EQ(e.rows.size(), 21u);  // steps 0, 100, ..., 2000
    EXPECT_EQ(e.rows.back()[0], 2000.0);
    EXPECT_NEAR(e.rows.back()[2], e.rows.back()[4] + e.rows.back()[5], 1e-15);
    const auto s = nlohmann::json::parse(read_text(dir / "r" / "summary.json"));
    for (const char* key : {"granpipe_version", "scenario", "seed", "steps", "wall_time_s",
                            "steps_per_s", "grain_steps_per_s"}) {
        EXPECT_TRUE(s.contains(key)) << key;
    }
    EXPECT_EQ(s["steps"], 2000);
    EXPECT_EQ(s["scenario"], "poschel1992");
    // Where, when and by which build: the command line as given, UTC times in order.
    const auto& p = s["provenance"];
    EXPECT_EQ(p["command_line"], (nlohmann::json{granpipe_bin(), "run", "--steps", "2000", "--out",
                                                 "r", "--no-figures", "--no-analysis"}));
    EXPECT_FALSE(p["host"].get<std::string>().empty());
    EXPECT_GE(p["threads"].get<int>(), 1);
    EXPECT_LE(p["started_utc"].get<std::string>(), p["ended_utc"].get<std::string>());
    EXPECT_EQ(p["started_utc"].get<std::string>().size(), 20u);  // 2026-12-17T12:30:05Z
    EXPECT_TRUE(p["git_dirty"].is_boolean());
    EXPECT_FALSE(p["build_type"].get<std::string>().empty());
    EXPECT_EQ(read_state_csv(dir / "r" / "final.csv").size(),
              600u + s["wall_grains"].get<std::size_t>());
}

TEST(CliRun, SameSeedSameBytesOtherSeedOtherBytes) {
    ScratchDir dir;
    ASSERT_EQ(run_cli("run --steps 3000 --out a" + kQuick, dir.path()).status, 0);
    ASSERT_EQ(run_cli("run --steps 3000 --out b" + kQuick, dir.path()).status, 0);
    ASSERT_EQ(run_cli("run --steps 3000 --seed 2 --out c" + kQuick, dir.path()).status, 0);
    expect_same_files(dir / "a", dir / "b", {"energies.csv", "density.csv", "final.csv"});
    EXPECT_NE(read_text(dir / "a" / "energies.csv"), read_text(dir / "c" / "energies.csv"));
}

/// Runs `steps` steps straight (into full/) and `split` steps then a resume to `steps`
/// (into part/), with the same options, and expects `files` to be byte-identical.
void expect_resume_equals_uninterrupted(const std::string& opts, int steps, int split,
                                        const std::vector<std::string>& files) {
    ScratchDir dir;
    const std::string total = " --steps " + std::to_string(steps);
    ASSERT_EQ(run_cli("run --out full" + total + opts + kQuick, dir.path()).status, 0);
    ASSERT_EQ(run_cli("run --out part --steps " + std::to_string(split) + opts + kQuick, dir.path())
                  .status,
              0);
    const CliResult r = run_cli("run --resume part" + total + kQuick, dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    expect_same_files(dir / "full", dir / "part", files);
    expect_same_run(dir / "full", dir / "part");  // every file, checkpoints by their state
}

TEST(CliRun, ResumedRunEqualsUninterruptedRun) {
    const int steps = scaled(21000), every = scaled(6000);
    const std::string e = std::to_string(every);
    expect_resume_equals_uninterrupted(
        " --set output.checkpoint_every=" + std::to_string(scaled(7500)) +
            " --set output.trajectory_every=" + e +
            " --set output.trajectory_format=both --set output.snapshot_every=" + e,
        steps, scaled(10500),
        {"energies.csv", "density.csv", "profile.csv", "windows.csv", "final.csv", "config.toml",
         snapshot_name(3 * every), "trajectory/trajectory.lammpstrj", "trajectory/trajectory.pvd"});
}

TEST(CliRun, ResumedLongPipeEqualsUninterruptedRun) {
    // 24,000 grains in a pipe 40 times the paper's (a third in a sanitizer build): 23
    // slabs (7), grains sorted into them at every rebuild and resumed in that order (the
    // outputs list grains by identity), most steps in wavefront blocks on one thread or
    // two, the resumed run's blocks starting at other steps than the uninterrupted run's.
    const int grains = kSanitized ? 8000 : 24000;
    const std::string length_m = kSanitized ? "88.8" : "266.4";
    const int steps = kSanitized ? 1200 : 3000;
    expect_resume_equals_uninterrupted(
        " --set grains.count=" + std::to_string(grains) + " --set pipe.length_m=" + length_m +
            " --set grains.transverse_speed_m_s=1" + " --set output.checkpoint_every=" +
            std::to_string(steps / 2) + " --set output.snapshot_every=" + std::to_string(steps),
        steps, steps * 17 / 30, {"energies.csv", "density.csv", "final.csv", snapshot_name(steps)});
}

TEST(CliRun, ResumedSpringRunEqualsUninterruptedRun) {
    // The Cundall-Strack spring and rolling resistance keep a history per contact: the
    // checkpoint carries it, and the resumed run continues it bit for bit (a history
    // dropped at the resume changes energies.csv after the first step).
    expect_resume_equals_uninterrupted(
        " --set contact.tangential_model=spring_coulomb --set contact.rolling_model=spring_coulomb"
        " --set contact.k_roll=50 --set contact.mu_roll=0.05 --set grains.transverse_speed_m_s=0.3"
        " --set output.checkpoint_every=2000 --set output.energies_every=10",
        6000, 3500, {"energies.csv", "final.csv"});
}

TEST(CliRun, SigintLeavesACheckpointFromWhichTheRunCompletes) {
    // The run pauses itself at step 6,000 (GRANPIPE_TEST_SIGNAL=STOP@6000; 2,000 in a
    // sanitizer build), the test sends it a real SIGINT and lets it go on: the signal
    // arrives at a known step, whatever the machine's speed.
    ScratchDir dir;
    const int stop = scaled(6000);
    SpawnedRun run(
        {"run", "--steps", "400000", "--out", "r", "-q", "--no-figures", "--no-analysis"},
        dir.path(), "STOP@" + std::to_string(stop));
    ASSERT_TRUE(run.wait_stopped()) << run.output();
    run.resume(SIGINT);
    EXPECT_EQ(run.wait_exit(), 130) << run.output();
    EXPECT_TRUE(fs::exists(dir / "r" / "checkpoint.bin"));
    EXPECT_FALSE(fs::exists(dir / "r" / "summary.json"));  // incomplete, recognisably
    const NumericTable rows = read_numeric_csv(dir / "r" / "energies.csv");
    ASSERT_FALSE(rows.rows.empty());
    EXPECT_EQ(rows.rows.back()[0], stop);

    // Continue past the interruption.
    const std::string steps = " --steps " + std::to_string(3 * stop);
    const CliResult resumed = run_cli("run --resume r" + steps + kQuick, dir.path());
    ASSERT_EQ(resumed.status, 0) << resumed.output;
    ASSERT_EQ(run_cli("run --out ref" + steps + kQuick, dir.path()).status, 0);
    expect_same_run(dir / "ref", dir / "r");
}

TEST(CliRun, SigintBeforeAnythingIsWrittenLeavesAResumableRun) {
    // The signal arrives before the run directory exists; the default action would have
    // killed the run with a directory that cannot be resumed.
    ScratchDir dir;
    SpawnedRun run({"run", "--steps", "3000", "--out", "r", "-q", "--no-figures", "--no-analysis"},
                   dir.path(), "STOP@start");
    ASSERT_TRUE(run.wait_stopped()) << run.output();
    run.resume(SIGINT);
    EXPECT_EQ(run.wait_exit(), 130) << run.output();
    EXPECT_FALSE(fs::exists(dir / "r" / "summary.json"));
    EXPECT_EQ(read_numeric_csv(dir / "r" / "energies.csv").rows.size(), 1u);  // step 0
    ASSERT_EQ(run_cli("run --resume r" + kQuick, dir.path()).status, 0);
    ASSERT_EQ(run_cli("run --out ref --steps 3000" + kQuick, dir.path()).status, 0);
    expect_same_run(dir / "ref", dir / "r");
}

TEST(CliRun, SigintDuringTheAnalysisEndsItCleanly) {
    // The run is complete and summary.json says so, with the analysis and figures not
    // made; the exit status says the command was interrupted.
    ScratchDir dir;
    SpawnedRun run({"run", "--steps", "3000", "--out", "r", "-q"}, dir.path(), "STOP@post-run");
    ASSERT_TRUE(run.wait_stopped()) << run.output();
    run.resume(SIGINT);
    EXPECT_EQ(run.wait_exit(), 130) << run.output();
    const auto s = nlohmann::json::parse(read_text(dir / "r" / "summary.json"));
    EXPECT_EQ(s["status"], "complete");
    EXPECT_EQ(s["steps"], 3000);
    EXPECT_EQ(s["analysis"], "interrupted");
    EXPECT_EQ(s["figures"], GRANPIPE_HAS_RENDER ? "interrupted" : "skipped");
    EXPECT_FALSE(fs::exists(dir / "r" / "analysis.json"));
    EXPECT_TRUE(fs::exists(dir / "r" / "final.csv"));
    // The run is complete: a resume without more steps is refused, the analysis redone.
    EXPECT_EQ(run_cli("run --resume r -q", dir.path()).status, 2);
    EXPECT_EQ(run_cli("analyze r --no-figures", dir.path()).status, 0);
    EXPECT_TRUE(fs::exists(dir / "r" / "analysis.json"));
}

TEST(CliRun, FinalStateIsAValidInitialState) {
    ScratchDir dir;
    ASSERT_EQ(run_cli("run --steps 1000 --out a" + kQuick, dir.path()).status, 0);
    const CliResult r = run_cli(
        "run --steps 1000 --out b --set grains.initial_state=a/final.csv" + kQuick, dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(read_state_csv(dir / "b" / "final.csv").size(),
              read_state_csv(dir / "a" / "final.csv").size());
}

TEST(CliRun, LammpsDataFileAsInitialState) {
    ScratchDir dir;
    ASSERT_EQ(run_cli("run --steps 500 --out a" + kQuick, dir.path()).status, 0);
    const ParticleTable t = read_state_csv(dir / "a" / "final.csv");
    LammpsBox box;
    box.xlo = 0.0;
    box.xhi = 6.66;
    box.ylo = -0.01;
    box.yhi = 0.06;
    write_lammps_data(dir / "state.data", make_lammps_data(t, box, 1.0));
    const CliResult r = run_cli(
        "run --steps 500 --out b --set grains.initial_state=state.data" + kQuick, dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    // The same state from CSV and from LAMMPS data gives the same run.
    ASSERT_EQ(run_cli("run --steps 500 --out c --set grains.initial_state=a/final.csv" + kQuick,
                      dir.path())
                  .status,
              0);
    EXPECT_EQ(read_text(dir / "b" / "energies.csv"), read_text(dir / "c" / "energies.csv"));
}

TEST(CliRun, LammpsDumpReimportsTheSnapshotPositions) {
    ScratchDir dir;
    ASSERT_EQ(run_cli("run --steps 2000 --out r --set output.trajectory_every=1000"
                      " --set output.trajectory_format=lammps --set output.snapshot_every=1000" +
                          kQuick,
                      dir.path())
                  .status,
              0);
    const auto frames = read_lammps_dump(dir / "r" / "trajectory" / "trajectory.lammpstrj");
    ASSERT_EQ(frames.size(), 3u);
    const ParticleTable snap = read_state_csv(dir / "r" / "snapshots" / "step_0000002000.csv");
    ASSERT_EQ(frames[2].particles.size(), snap.size());
    for (std::size_t k = 0; k < snap.size(); ++k) {
        EXPECT_EQ(frames[2].particles[k].x, snap[k].x);
        EXPECT_EQ(frames[2].particles[k].y, snap[k].y);
        EXPECT_EQ(frames[2].particles[k].vx, snap[k].vx);
    }
}

}  // namespace
}  // namespace granpipe::testing
