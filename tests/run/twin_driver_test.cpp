// Twin runs through the run driver: the separation and its growth rate are those the
// twin's own loop gave (measured with granpipe before the twins used the driver, bit for
// bit), each twin is an ordinary run directory, and the files of a real run read back
// into their structs write the same text again.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "run/analysis_report.hpp"
#include "run/result_file.hpp"
#include "run/summary_json.hpp"
#include "run/twin.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

class TwinThroughTheDriver : public ::testing::Test {
  protected:
    // One twin of the default scenario for the whole suite (about 1 s of stepping).
    static void SetUpTestSuite() {
        dir_ = new fs::path(fs::temp_directory_path() /
                            ("granpipe-twin-driver-" + std::to_string(::getpid())));
        fs::remove_all(*dir_);
        TwinRequest rq;
        rq.config.scenario.steps = 30000;
        rq.directory = *dir_;
        rq.epsilon = 1e-9;
        rq.figures = false;
        rq.analysis = false;
        rq.quiet = true;
        result_ = new std::optional<TwinResult>(run_twin(rq));
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete result_;
        delete dir_;
    }
    static fs::path* dir_;
    static std::optional<TwinResult>* result_;
};

fs::path* TwinThroughTheDriver::dir_ = nullptr;
std::optional<TwinResult>* TwinThroughTheDriver::result_ = nullptr;

TEST_F(TwinThroughTheDriver, GivesTheSeparationOfTheTwinsOwnLoop) {
    ASSERT_TRUE(result_->has_value());
    const TwinResult& t = **result_;
    // `granpipe twin --steps 30000 --epsilon 1e-9` before the twins ran in the driver.
    EXPECT_EQ(t.initial_separation, 0x1.12e0c00000000p-30);
    EXPECT_EQ(t.final_separation, 0x1.b7cb1dea225e1p+2);
    EXPECT_EQ(t.max_separation, 0x1.0c181b1e506a8p+3);
    ASSERT_TRUE(t.divergence.available()) << t.divergence.reason();
    EXPECT_EQ(t.divergence->rate_per_s, 0x1.101e2e2a07062p+8);  // 272.117891909 /s
    EXPECT_EQ(t.divergence->rate_error_per_s, 0x1.744cbf54c26c7p+3);
    EXPECT_EQ(t.divergence->t_lo_s, 0x1.ec226809d4952p-3);
    EXPECT_EQ(t.divergence->t_hi_s, 0x1.095182a9930bep-2);
    EXPECT_EQ(t.energy.max_relative_e_kin_difference, 0x1.357070ea53000p-10);
}

TEST_F(TwinThroughTheDriver, EachTwinIsAnOrdinaryRunDirectory) {
    for (const char* twin : {"a", "b"}) {
        const fs::path d = *dir_ / twin;
        for (const char* f : {"run.json", "config.toml", "energies.csv", "checkpoint.bin",
                              "final.csv", "final.data"})
            EXPECT_TRUE(fs::exists(d / f)) << twin << ": " << f;
        const RunSummary s = read_run_summary(d);
        EXPECT_EQ(s.status, "complete") << twin;
        EXPECT_EQ(s.steps, 30000) << twin;
        EXPECT_EQ(s.analysis, "skipped") << twin;
    }
}

TEST_F(TwinThroughTheDriver, ItsFilesReadBackIntoTheirStructs) {
    const fs::path twin = *dir_ / "twin.json";
    EXPECT_EQ(nlohmann::json(read_result_file<TwinResult>(twin)).dump(1) + "\n", read_text(twin));
    const fs::path summary = *dir_ / "a" / "summary.json";
    EXPECT_EQ(nlohmann::json(read_run_summary(*dir_ / "a")).dump(2) + "\n", read_text(summary));
    // A real analysis.json, every section of it through its struct and back.
    AnalysisOptions o;
    o.n_bootstrap = 20;
    o.scan_bootstrap = 5;
    write_run_analysis(*dir_ / "a", o);
    const fs::path analysis = *dir_ / "a" / "analysis.json";
    EXPECT_EQ(nlohmann::json(read_analysis_report(analysis)).dump(1) + "\n", read_text(analysis));
}

TEST(Twin, RefusesAGrainTheScenarioDoesNotHave) {
    const test::ScratchDir dir;
    TwinRequest rq;
    rq.config.scenario.steps = 10;
    rq.directory = dir.path() / "t";
    rq.grain = 600;
    rq.quiet = true;
    EXPECT_EQ(test::input_error([&] { (void)run_twin(rq); }),
              "--grain 600: the scenario has 600 grains");
}

}  // namespace
}  // namespace granpipe
