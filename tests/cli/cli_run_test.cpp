// `granpipe run` end to end: the outputs, determinism, checkpoint and resume (also
// after SIGINT), an output used as input.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_test_util.hpp"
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
}

TEST(CliRun, ResumedRunEqualsUninterruptedRun) {
    expect_resume_equals_uninterrupted(
        " --set output.checkpoint_every=7000 --set output.trajectory_every=5000"
        " --set output.trajectory_format=both --set output.snapshot_every=5000",
        20000, 10000,
        {"energies.csv", "density.csv", "profile.csv", "windows.csv", "final.csv", "config.toml",
         "checkpoint.bin", "snapshots/step_0000020000.csv", "trajectory/trajectory.lammpstrj",
         "trajectory/trajectory.pvd", "trajectory/trajectory_0000020000.vtp"});
}

TEST(CliRun, ResumedLongPipeEqualsUninterruptedRun) {
    // 24,000 grains in a pipe 40 times the paper's: 23 slabs, grains sorted into them at
    // every rebuild and resumed in that order (the outputs list grains by identity), most
    // steps in wavefront blocks on one thread or two, the resumed run's blocks starting
    // at other steps than the uninterrupted run's.
    expect_resume_equals_uninterrupted(
        " --set grains.count=24000 --set pipe.length_m=266.4 --set grains.transverse_speed_m_s=1"
        " --set output.checkpoint_every=1500 --set output.snapshot_every=3000",
        3000, 1700,
        {"energies.csv", "density.csv", "final.csv", "checkpoint.bin",
         "snapshots/step_0000003000.csv"});
}

TEST(CliRun, ResumedSpringRunEqualsUninterruptedRun) {
    // The Cundall-Strack spring and rolling resistance keep a history per contact: the
    // checkpoint carries it, and the resumed run continues it bit for bit (a history
    // dropped at the resume changes energies.csv after the first step).
    expect_resume_equals_uninterrupted(
        " --set contact.tangential_model=spring_coulomb --set contact.rolling_model=spring_coulomb"
        " --set contact.k_roll=50 --set contact.mu_roll=0.05 --set grains.transverse_speed_m_s=0.3"
        " --set output.checkpoint_every=2000 --set output.energies_every=10",
        6000, 3500, {"energies.csv", "final.csv", "checkpoint.bin"});
}

TEST(CliRun, SigintLeavesACheckpointFromWhichTheRunCompletes) {
    ScratchDir dir;
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        chdir(dir.path().c_str());
        freopen("/dev/null", "w", stdout);
        freopen("/dev/null", "w", stderr);
        execl(granpipe_bin().c_str(), "granpipe", "run", "--steps", "400000", "--out", "r", "-q",
              "--no-figures", "--no-analysis", static_cast<char*>(nullptr));
        _exit(127);
    }
    // Wait until the run is under way (its first table exists), then interrupt it.
    for (int k = 0; k < 200 && !fs::exists(dir / "r" / "energies.csv.part"); ++k) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    kill(child, SIGINT);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    EXPECT_TRUE(fs::exists(dir / "r" / "checkpoint.bin"));
    EXPECT_FALSE(fs::exists(dir / "r" / "summary.json"));  // incomplete, recognisably

    // Continue 10,000 steps past the interruption (wherever the run had got to).
    const NumericTable rows = read_numeric_csv(dir / "r" / "energies.csv");
    ASSERT_FALSE(rows.rows.empty());
    const auto stopped = static_cast<long long>(rows.rows.back()[0]);
    ASSERT_LT(stopped, 400000) << "the run finished before the signal";
    const std::string steps = " --steps " + std::to_string(stopped + 10000);
    const CliResult resumed = run_cli("run --resume r" + steps + kQuick, dir.path());
    ASSERT_EQ(resumed.status, 0) << resumed.output;
    ASSERT_EQ(run_cli("run --out ref" + steps + kQuick, dir.path()).status, 0);
    expect_same_files(dir / "r", dir / "ref", {"energies.csv", "density.csv", "final.csv"});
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
