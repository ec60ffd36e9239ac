// Nothing lost, nothing damaged: any chain of stops (SIGINT, SIGTERM), kills (SIGKILL,
// also half-way through a checkpoint), finished runs extended and resumes gives the
// files of the uninterrupted run byte for byte; a resume that is refused (foreign or
// corrupt checkpoint, too few steps, a table missing) changes nothing.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run_util.hpp"

namespace granpipe::testing {
namespace {

// Every output on: tables, snapshots, trajectories in both formats, checkpoints every
// 3,000 steps of 12,000. The steps below are those of a release build; a sanitizer build
// runs a third of each (scaled()).
const std::string kOutputs = " --set output.checkpoint_every=" + std::to_string(scaled(3000)) +
                             " --set output.snapshot_every=" + std::to_string(scaled(2100)) +
                             " --set output.trajectory_every=" + std::to_string(scaled(2100)) +
                             " --set output.trajectory_format=both";
constexpr int kSteps = 12000;

/// "KILL@4500", "KILL@checkpoint-3000" with the step scaled(); "INT@start" as it is.
std::string scaled_signal(const std::string& signal) {
    const auto digits = signal.find_first_of("0123456789");
    if (digits == std::string::npos) return signal;
    return signal.substr(0, digits) + std::to_string(scaled(std::stoi(signal.substr(digits))));
}

struct Segment {
    std::string signal;  ///< GRANPIPE_TEST_SIGNAL, or empty
    int steps;           ///< --steps
    int status;          ///< expected exit status
};

/// The uninterrupted run of kSteps, made once for all the chains.
class ResumeChains : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        scratch_ = new ScratchDir("ResumeChains");
        const CliResult r =
            run_cli("run --out full --steps " + std::to_string(scaled(kSteps)) + kOutputs + kQuiet,
                    scratch_->path());
        ASSERT_EQ(r.status, 0) << r.output;
    }
    static void TearDownTestSuite() {
        delete scratch_;
        scratch_ = nullptr;
    }

    /// Runs the segments into `name` (the first a new run, the others resumes) and
    /// expects every file of the uninterrupted run.
    void run_chain(const std::string& name, const std::vector<Segment>& segments) {
        ASSERT_FALSE(HasFailure()) << "the uninterrupted run failed";
        const fs::path& cwd = scratch_->path();
        for (std::size_t k = 0; k < segments.size(); ++k) {
            const Segment& seg = segments[k];
            const std::string steps = " --steps " + std::to_string(scaled(seg.steps));
            const std::string args = k == 0 ? "run --out " + name + steps + kOutputs + kQuiet
                                            : "run --resume " + name + steps + kQuiet;
            const CliResult r = run_cli_signalled(scaled_signal(seg.signal), args, cwd);
            ASSERT_EQ(r.status, seg.status)
                << "segment " << k << " (" << seg.signal << "): " << r.output;
            if (seg.status != 0) {
                EXPECT_FALSE(fs::exists(cwd / name / "summary.json")) << "segment " << k;
            }
        }
        expect_same_run(cwd / "full", cwd / name);
    }

    static ScratchDir* scratch_;
};
ScratchDir* ResumeChains::scratch_ = nullptr;

const int kInt = 130, kTerm = 143, kKill = 128 + SIGKILL;

TEST_F(ResumeChains, StopThenKillAfterACheckpointThenResume) {
    // The kill comes after the checkpoint of 6,000: the tables' .part files hold rows to
    // 7,500, the finished tables (of the stop) rows to 4,500. The resume from 6,000 needs
    // the .part's rows.
    run_chain("stop-kill",
              {{"INT@4500", kSteps, kInt}, {"KILL@7500", kSteps, kKill}, {"", kSteps, 0}});
}

TEST_F(ResumeChains, KillThenStopThenResume) {
    run_chain("kill-stop",
              {{"KILL@4500", kSteps, kKill}, {"TERM@8100", kSteps, kTerm}, {"", kSteps, 0}});
}

TEST_F(ResumeChains, KillThenKillThenResume) {
    run_chain("kill-kill",
              {{"KILL@4500", kSteps, kKill}, {"KILL@6900", kSteps, kKill}, {"", kSteps, 0}});
}

TEST_F(ResumeChains, StopThenStopThenResume) {
    // Stops between the steps at which the run looks at its state (every 100).
    run_chain("stop-stop",
              {{"INT@2550", kSteps, kInt}, {"TERM@5037", kSteps, kTerm}, {"", kSteps, 0}});
}

TEST_F(ResumeChains, FinishedRunExtendedKilledAndResumed) {
    // The case: a finished run's tables, a .part started from them, a kill after
    // the next checkpoint.
    run_chain("extended", {{"", 3900, 0}, {"KILL@6900", kSteps, kKill}, {"", kSteps, 0}});
}

TEST_F(ResumeChains, FinishedRunExtendedTwiceWithAStop) {
    run_chain("extended-twice",
              {{"", 3000, 0}, {"", 6900, 0}, {"INT@9090", kSteps, kInt}, {"", kSteps, 0}});
}

TEST_F(ResumeChains, KillDuringTheFirstCheckpointKeepsTheStartOne) {
    // Half of checkpoint.bin.part (step 3,000) is written when the run dies; the
    // checkpoint of step 0 is still there.
    run_chain("kill-in-first-checkpoint",
              {{"KILL@checkpoint-3000", kSteps, kKill}, {"", kSteps, 0}});
}

TEST_F(ResumeChains, KillDuringALaterCheckpointKeepsThePreviousOne) {
    run_chain(
        "kill-in-checkpoint",
        {{"INT@900", kSteps, kInt}, {"KILL@checkpoint-6000", kSteps, kKill}, {"", kSteps, 0}});
}

TEST_F(ResumeChains, KillAfterTheLastStepBeforeTheSummaryIsCompleted) {
    // Every step done, every file written but summary.json: a resume without more steps
    // completes the run.
    run_chain("kill-before-summary", {{"KILL@post-run", kSteps, kKill}, {"", kSteps, 0}});
}

TEST_F(ResumeChains, StopAtTheVeryStartLeavesAResumableDirectory) {
    // The signal arrives before the run directory exists: the handlers are in already.
    run_chain("stop-at-start", {{"INT@start", kSteps, kInt}, {"", kSteps, 0}});
}

/// A finished run of 2,000 steps, the directory's files kept to tell that a refused
/// resume changed none of them.
class RefusedResume : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_EQ(run_cli("run --out r --steps 2000" + kQuiet, dir_.path()).status, 0);
        before_ = contents_under(dir_ / "r");
    }
    /// Resumes with `args`; expects exit 2, a message containing each of `words`, and
    /// every file as it was (but those the test changed itself, in `changed`).
    void expect_refused(const std::string& args, const std::vector<std::string>& words) {
        const CliResult r = run_cli("run --resume r" + args + kQuiet, dir_.path());
        EXPECT_EQ(r.status, 2) << r.output;
        for (const auto& w : words) EXPECT_NE(r.output.find(w), std::string::npos) << r.output;
        const auto after = contents_under(dir_ / "r");
        EXPECT_EQ(after.size(), before_.size());
        for (const auto& [name, text] : before_) {
            const auto it = after.find(name);
            ASSERT_NE(it, after.end()) << name << " was removed";
            EXPECT_TRUE(it->second == text) << name << " was changed";
        }
    }
    ScratchDir dir_;
    std::map<std::string, std::string> before_;
};

TEST_F(RefusedResume, StepsAtOrBelowTheStepsDone) {
    expect_refused(" --steps 2000", {"--steps 2000", "2000 steps already"});
    expect_refused(" --steps 1000", {"--steps 1000", "2000 steps already"});
    expect_refused("", {"complete", "2000 steps"});
}

TEST_F(RefusedResume, ACheckpointOfAnotherSeedOrScenario) {
    ASSERT_EQ(run_cli("run --out seed2 --steps 2000 --seed 2" + kQuiet, dir_.path()).status, 0);
    ASSERT_EQ(
        run_cli("run poschel1992-gauss --out gauss --steps 2000" + kQuiet, dir_.path()).status, 0);
    const std::string own = read_text(dir_ / "r" / "checkpoint.bin");
    for (const std::string other : {"seed2", "gauss"}) {
        fs::copy_file(dir_ / other / "checkpoint.bin", dir_ / "r" / "checkpoint.bin",
                      fs::copy_options::overwrite_existing);
        before_["checkpoint.bin"] = read_text(dir_ / "r" / "checkpoint.bin");
        const std::string seed = other == "seed2" ? "seed 2" : "seed 1";
        const std::string scenario = other == "seed2" ? "'poschel1992'" : "'poschel1992-gauss'";
        expect_refused(" --steps 4000", {"belongs to another run", scenario + ", " + seed,
                                         "scenario 'poschel1992', seed 1"});
    }
    // Its own checkpoint back: the run continues.
    std::ofstream(dir_ / "r" / "checkpoint.bin", std::ios::binary) << own;
    EXPECT_EQ(run_cli("run --resume r --steps 4000" + kQuiet, dir_.path()).status, 0);
}

TEST_F(RefusedResume, ATableThatCannotBeContinued) {
    // Resumed before the tables were checked, this run lost its summary.json and had its
    // config.toml rewritten.
    fs::remove(dir_ / "r" / "profile.csv");
    before_.erase("profile.csv");
    expect_refused(" --steps 4000", {"profile.csv", "cannot resume"});
    std::ofstream(dir_ / "r" / "profile.csv", std::ios::binary) << before_.at("density.csv");
    before_["profile.csv"] = before_.at("density.csv");
    expect_refused(" --steps 4000", {"profile.csv", "header"});
}

TEST_F(RefusedResume, MissingRowsBeforeTheCheckpoint) {
    std::string rows = before_["windows.csv"];
    rows.resize(rows.find("\n1990,") + 1);
    std::ofstream(dir_ / "r" / "windows.csv", std::ios::binary) << rows;
    before_["windows.csv"] = rows;
    expect_refused(" --steps 4000", {"windows.csv", "must reach step 2000", "ends at step 1980"});
}

TEST_F(RefusedResume, NoRunIdentity) {
    fs::remove(dir_ / "r" / "run.json");
    before_.erase("run.json");
    expect_refused(" --steps 4000", {"run.json", "missing"});
}

/// The checkpoint of dir/r with `edit` applied, written with a valid checksum.
void rewrite_checkpoint(const fs::path& ckpt, const std::function<void(Checkpoint&)>& edit) {
    Checkpoint c = read_checkpoint(ckpt);
    edit(c);
    write_checkpoint(ckpt, c);
}

void replace(std::string& text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
}

TEST_F(RefusedResume, ACheckpointScenarioIsValidatedLikeAnyScenario) {
    const fs::path ckpt = dir_ / "r" / "checkpoint.bin";
    const std::string good = read_text(ckpt);
    // energies_every = 0 divided by zero (SIGFPE); dt_s < 0 ran backwards.
    for (const auto& [from, to, key] :
         {std::tuple{"energies_every = 100", "energies_every = 0", "'output.energies_every'"},
          std::tuple{"dt_s = 1e-05", "dt_s = -1e-05", "'integration.dt_s'"},
          std::tuple{"density_every = 1000", "density_every = -7", "'output.density_every'"}}) {
        std::ofstream(ckpt, std::ios::binary) << good;
        rewrite_checkpoint(ckpt, [&](Checkpoint& c) { replace(c.config_toml, from, to); });
        before_["checkpoint.bin"] = read_text(ckpt);
        expect_refused(" --steps 4000", {"checkpoint.bin", key});
    }
    std::ofstream(ckpt, std::ios::binary) << good;
}

TEST_F(RefusedResume, ACheckpointStateIsCheckedLikeAnyInput) {
    const fs::path ckpt = dir_ / "r" / "checkpoint.bin";
    const std::vector<std::pair<std::function<void(Checkpoint&)>, std::string>> edits = {
        {[](Checkpoint& c) { c.particles.x[5] = std::nan(""); }, "x of particle 5 is nan"},
        {[](Checkpoint& c) { c.particles.vy[3] = INFINITY; }, "vy of particle 3 is inf"},
        {[](Checkpoint& c) { c.particles.radius[7] = 0.0; }, "radius of particle 7 is 0"},
        {[](Checkpoint& c) { c.particles.id[4] = c.particles.id[2]; }, "grain ids"},
        {[](Checkpoint& c) { c.particles.id[4] = 600; }, "grain ids"},
        {[](Checkpoint& c) { c.particles.y[1] = 3.0; }, "outside the pipe"},
        {[](Checkpoint& c) { c.step = -4; }, "step -4"},
    };
    const std::string good = read_text(ckpt);
    for (const auto& [edit, words] : edits) {
        std::ofstream(ckpt, std::ios::binary) << good;
        rewrite_checkpoint(ckpt, edit);
        before_["checkpoint.bin"] = read_text(ckpt);
        expect_refused(" --steps 4000", {"checkpoint.bin", words});
    }
}

TEST_F(RefusedResume, AnOldCheckpointVersionSaysSo) {
    const fs::path ckpt = dir_ / "r" / "checkpoint.bin";
    std::string bytes = read_text(ckpt);
    const std::uint32_t one = 1;
    bytes.replace(12, sizeof one, reinterpret_cast<const char*>(&one), sizeof one);
    std::ofstream(ckpt, std::ios::binary) << bytes;
    before_["checkpoint.bin"] = bytes;
    expect_refused(" --steps 4000", {"checkpoint version 1", "older granpipe", "config.toml"});
}

TEST(Resume, AResumedRunIsItsOwnRunAgain) {
    // The run id of run.json is in every checkpoint and in summary.json, and a run
    // extended keeps it.
    ScratchDir dir;
    ASSERT_EQ(run_cli("run --out r --steps 1000" + kQuiet, dir.path()).status, 0);
    const auto id = nlohmann::json::parse(read_text(dir / "r" / "run.json"))["run_id"];
    EXPECT_EQ(id.get<std::string>().size(), 32u);
    EXPECT_EQ(read_checkpoint(dir / "r" / "checkpoint.bin").run_id, id.get<std::string>());
    ASSERT_EQ(run_cli("run --resume r --steps 2000" + kQuiet, dir.path()).status, 0);
    const auto summary = nlohmann::json::parse(read_text(dir / "r" / "summary.json"));
    EXPECT_EQ(summary["run_id"], id);
    EXPECT_EQ(summary["steps"], 2000);
    EXPECT_EQ(summary["status"], "complete");
    ASSERT_EQ(run_cli("run --out other --steps 1000" + kQuiet, dir.path()).status, 0);
    EXPECT_NE(nlohmann::json::parse(read_text(dir / "other" / "run.json"))["run_id"], id);
}

}  // namespace
}  // namespace granpipe::testing
