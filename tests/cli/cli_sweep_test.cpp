// `granpipe sweep`: a 4-member sweep gives the same sweep.csv and sweep.json with any
// --jobs, killed and run again it finishes to the same tables, another sweep into its
// directory is refused, and a value out of range is refused before anything is written.
// Under `mpirun -np 2` (a build with MPI, mpirun installed) the tables are the same too,
// and a sweep killed under mpirun finishes without it to the same tables.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <optional>

#include "cli_run_util.hpp"
#include "cli_test_util.hpp"

namespace granpipe::testing {
namespace {

// Two grain counts times two seeds, 3,000 steps of the paper's pipe, outputs often enough
// for the analysis to see the runs.
const std::string kGrid = " --vary grains.count=100,200 --seeds 2";
const std::string kTiny =
    " --steps 3000 --set output.density_every=100 --set output.snapshot_every=500"
    " --set output.checkpoint_every=1000 --bootstrap 5 -q";

std::string sweep(const std::string& dir, const std::string& extra = "") {
    return "sweep --out " + dir + kGrid + kTiny + extra;
}

/// The tables of an uninterrupted sweep with --jobs 1, made once for the suite.
class CliSweep : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        scratch_ = new ScratchDir("CliSweep-reference");
        const CliResult r = run_cli(sweep("ref", " --jobs 1"), scratch_->path());
        ASSERT_EQ(r.status, 0) << r.output;
        csv_ = new std::string(read_text(scratch_->path() / "ref" / "sweep.csv"));
        json_ = new std::string(read_text(scratch_->path() / "ref" / "sweep.json"));
    }
    static void TearDownTestSuite() {
        delete scratch_;
        delete csv_;
        delete json_;
    }
    static ScratchDir* scratch_;
    static std::string* csv_;
    static std::string* json_;
};
ScratchDir* CliSweep::scratch_ = nullptr;
std::string* CliSweep::csv_ = nullptr;
std::string* CliSweep::json_ = nullptr;

TEST_F(CliSweep, TablesHaveOneRowPerMemberAndOnePointPerGridPoint) {
    const fs::path ref = scratch_->path() / "ref";
    std::istringstream lines(*csv_);
    std::string header, line;
    std::getline(lines, header);
    EXPECT_EQ(
        header.rfind("member,point,seed,grains.count,status,regime,margin,deciding,steps,", 0), 0u)
        << header;
    std::vector<std::string> rows;
    while (std::getline(lines, line)) rows.push_back(line);
    ASSERT_EQ(rows.size(), 4u) << *csv_;
    EXPECT_EQ(rows[0].rfind("\"grains.count=100,seed=1\",0,1,100,complete,", 0), 0u) << rows[0];
    EXPECT_EQ(rows[3].rfind("\"grains.count=200,seed=2\",1,2,200,complete,", 0), 0u) << rows[3];
    for (const char* m : {"grains.count=100,seed=1", "grains.count=100,seed=2",
                          "grains.count=200,seed=1", "grains.count=200,seed=2"}) {
        EXPECT_TRUE(fs::exists(ref / m / "summary.json")) << m;
        EXPECT_TRUE(fs::exists(ref / m / "analysis.json")) << m;
    }
    const auto j = nlohmann::json::parse(*json_);
    ASSERT_EQ(j["points"].size(), 2u);
    EXPECT_EQ(j["points"][1]["values"]["grains.count"], "200");
    EXPECT_EQ(j["points"][1]["members"], 2);
    EXPECT_EQ(j["points"][0]["measures"]["mean_area_fraction"]["n"], 2);
    EXPECT_TRUE(j["points"][0]["measures"]["mean_area_fraction"]["standard_error"].is_number());
    // The figures: the regime map of the one varied key, the fundamental diagram, and the
    // measures against the grain count.
    if (GRANPIPE_TEST_WITH_RENDER) {
        for (const char* f :
             {"regime_map.png", "fundamental_diagram.png", "mass_flux_kg_s_vs_grains.count.png",
              "plugs_per_sample_vs_grains.count.png"}) {
            EXPECT_TRUE(fs::exists(ref / "figures" / f)) << f;
        }
    }
    // The seeds' settings are recorded, as a scenario file that reproduces the sweep.
    const std::string definition = read_text(ref / "sweep.toml");
    EXPECT_NE(definition.find("vary = [\"grains.count=100,200\"]\nseeds = 2\n"), std::string::npos)
        << definition;
}

TEST_F(CliSweep, AnyNumberOfJobsGivesTheSameTables) {
    ScratchDir dir;
    const CliResult r = run_cli(sweep("s", " --jobs 2"), dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(read_text(dir / "s" / "sweep.csv"), *csv_);
    EXPECT_EQ(read_text(dir / "s" / "sweep.json"), *json_);
}

TEST_F(CliSweep, RunAgainItCollectsTheSameTablesWithoutRunning) {
    ScratchDir dir;
    fs::copy(scratch_->path() / "ref", dir / "s", fs::copy_options::recursive);
    fs::remove(dir / "s" / "sweep.csv");
    const CliResult r = run_cli(sweep("s"), dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("(0 run, 0 resumed, 0 analysed, 4 done before)"), std::string::npos)
        << r.output;
    EXPECT_EQ(read_text(dir / "s" / "sweep.csv"), *csv_);
}

TEST_F(CliSweep, StoppedOrKilledItFinishesToTheSameTables) {
    // SIGTERM at step 2,000 of the first member: it checkpoints and the sweep stops;
    // SIGKILL: the process dies with the member's checkpoint of step 2,000 on disk; SIGTERM
    // as the first member's analysis begins: the run is complete, its analysis is not.
    const struct {
        std::string hook;
        int status;
        std::string again;  // what the same command then does
    } cases[] = {{"TERM@2000", 143, "(3 run, 1 resumed, 0 analysed"},
                 {"KILL@2000", 137, "(3 run, 1 resumed, 0 analysed"},
                 {"TERM@post-run", 143, "(3 run, 0 resumed, 1 analysed"}};
    for (const auto& c : cases) {
        ScratchDir dir;
        const CliResult stopped = run_cli_signalled(c.hook, sweep("s", " --jobs 1"), dir.path());
        EXPECT_EQ(stopped.status, c.status) << c.hook << stopped.output;
        EXPECT_FALSE(fs::exists(dir / "s" / "sweep.csv")) << c.hook;
        EXPECT_TRUE(fs::exists(dir / "s" / "grains.count=100,seed=1" / "checkpoint.bin")) << c.hook;
        EXPECT_FALSE(fs::exists(dir / "s" / "grains.count=100,seed=2")) << c.hook;
        const CliResult again = run_cli(sweep("s", " --jobs 2"), dir.path());
        ASSERT_EQ(again.status, 0) << c.hook << again.output;
        EXPECT_NE(again.output.find(c.again), std::string::npos) << c.hook << again.output;
        EXPECT_EQ(read_text(dir / "s" / "sweep.csv"), *csv_) << c.hook;
        EXPECT_EQ(read_text(dir / "s" / "sweep.json"), *json_) << c.hook;
    }
}

/// `mpirun -np 2 granpipe ARGS` in `cwd`, or a reason to skip.
std::optional<std::string> mpirun_unavailable() {
#if defined(__SANITIZE_ADDRESS__)
    // Under mpirun, LeakSanitizer reports OpenMPI 4.1.4's allocations at exit (121 kB in
    // about 3,350 objects on this machine, 2026-12-25), nearly all with frames in MCA
    // components that MPI_Finalize has unloaded ("<unknown module>"), so no suppression by
    // library name matches them; the release build runs these cases. (The sweep itself is
    // checked here: the other cases run this build's granpipe.)
    return "the sanitizer build does not run OpenMPI: its leaks at exit cannot be suppressed";
#else
    if (!GRANPIPE_TEST_WITH_MPI) return "granpipe was built without MPI (GRANPIPE_WITH_MPI=OFF)";
    if (std::system("command -v mpirun > /dev/null 2>&1") != 0) return "mpirun is not installed";
    return std::nullopt;
#endif
}

CliResult run_mpirun(const std::string& args, const fs::path& cwd) {
    const fs::path log = cwd / ".mpirun-output";
    const std::string cmd =
        "cd '" + cwd.string() + "' && mpirun --allow-run-as-root --oversubscribe -np 2 '" +
        granpipe_bin() + "' " + args + " > '" + log.string() + "' 2>&1 < /dev/null";
    const int raw = std::system(cmd.c_str());
    CliResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.output = read_text(log);
    return r;
}

TEST_F(CliSweep, UnderMpirunTheRanksGiveTheSameTables) {
    if (const auto why = mpirun_unavailable()) GTEST_SKIP() << *why;
    ScratchDir dir;
    const CliResult r = run_mpirun(sweep("s", " --jobs 1"), dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("2 members on rank 0 of 2"), std::string::npos) << r.output;
    EXPECT_EQ(read_text(dir / "s" / "sweep.csv"), *csv_);
    EXPECT_EQ(read_text(dir / "s" / "sweep.json"), *json_);
}

TEST_F(CliSweep, KilledUnderMpirunItFinishesToTheSameTablesWithoutIt) {
    if (const auto why = mpirun_unavailable()) GTEST_SKIP() << *why;
    ScratchDir dir;
    // Each rank kills itself at step 2,000 of its first member (mpirun then ends the
    // job); where the other rank was by then does not matter to what follows.
    ::setenv("GRANPIPE_TEST_SIGNAL", "KILL@2000", 1);
    const CliResult killed = run_mpirun(sweep("s", " --jobs 1"), dir.path());
    ::unsetenv("GRANPIPE_TEST_SIGNAL");
    EXPECT_NE(killed.status, 0) << killed.output;
    EXPECT_FALSE(fs::exists(dir / "s" / "sweep.csv"));
    const CliResult again = run_cli(sweep("s", " --jobs 2"), dir.path());
    ASSERT_EQ(again.status, 0) << again.output;
    EXPECT_EQ(read_text(dir / "s" / "sweep.csv"), *csv_);
    EXPECT_EQ(read_text(dir / "s" / "sweep.json"), *json_);
}

TEST(CliSweepInput, AnotherSweepIntoTheDirectoryIsRefused) {
    ScratchDir dir;
    fs::create_directories(dir / "s");
    const std::string definition =
        "[sweep]\nvary = [\"grains.count=100,200\"]\nseeds = 2\nfirst_seed = 1\n";
    std::ofstream(dir / "s" / "sweep.toml") << definition;
    const CliResult r = run_cli(sweep("s"), dir.path());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("holds a different sweep"), std::string::npos) << r.output;
    EXPECT_EQ(read_text(dir / "s" / "sweep.toml"), definition);
    // A directory of something else.
    fs::create_directories(dir / "other");
    std::ofstream(dir / "other" / "notes.txt") << "mine\n";
    const CliResult other = run_cli(sweep("other"), dir.path());
    EXPECT_EQ(other.status, 2) << other.output;
    EXPECT_NE(other.output.find("is not a sweep's directory"), std::string::npos) << other.output;
}

TEST(CliSweepInput, BadValuesAreRefusedBeforeAnythingIsWritten) {
    ScratchDir dir;
    // The last value is out of range: no member may run.
    const CliResult r = run_cli("sweep --out s --vary contact.mu=0.5,-1" + kTiny, dir.path());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--vary contact.mu=0.5,-1 (contact.mu=-1): 'contact.mu' must be"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "s"));
    const CliResult key = run_cli("sweep --out s --vary contact.muu=0:1:3" + kTiny, dir.path());
    EXPECT_EQ(key.status, 2) << key.output;
    EXPECT_NE(key.output.find("did you mean"), std::string::npos) << key.output;
    EXPECT_FALSE(fs::exists(dir / "s"));
    // The grid from a file's [sweep] table, refused at its line.
    std::ofstream(dir / "scen.toml") << "[grains]\ncount = 100\n\n[sweep]\nvary = "
                                        "[\"grains.count=100,0\"]\n";
    const CliResult preset = run_cli("sweep --out s --preset widht" + kTiny, dir.path());
    EXPECT_EQ(preset.status, 2) << preset.output;
    EXPECT_NE(preset.output.find("--preset widht: no such preset"), std::string::npos)
        << preset.output;
    EXPECT_FALSE(fs::exists(dir / "s"));
    const CliResult file = run_cli("sweep scen.toml --out s" + kTiny, dir.path());
    EXPECT_EQ(file.status, 2) << file.output;
    EXPECT_NE(file.output.find("scen.toml:5 (grains.count=0)"), std::string::npos) << file.output;
    EXPECT_FALSE(fs::exists(dir / "s"));
}

}  // namespace
}  // namespace granpipe::testing
