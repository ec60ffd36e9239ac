// The figures and the density field of a 60,000-step default run carry the physics:
// the field integrates to the grains' area, its contrast grows after the transition,
// and every figure is drawn (PNG by default, SVG/PDF on request).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cli_test_util.hpp"
#include "io/csv_state.hpp"
#include "run/run_data.hpp"

namespace granpipe::testing {
namespace {

class PaperRunFigures : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new ScratchDir("PaperRunFigures");
        const CliResult r = run_cli("run --steps 60000 --out r -q --no-analysis", dir_->path());
        ASSERT_EQ(r.status, 0) << r.output;
    }
    static void TearDownTestSuite() {
        delete dir_;
        dir_ = nullptr;
    }
    static fs::path run() { return dir_->path() / "r"; }
    static ScratchDir* dir_;
};
ScratchDir* PaperRunFigures::dir_ = nullptr;

double spread(const std::vector<double>& v) {
    double m = 0.0, s = 0.0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size()));
}

TEST_F(PaperRunFigures, DensityFieldIntegratesToTheGrainArea) {
    const RunData data = open_run(run());
    const DensitySeries d = read_density(data);
    double grain_area = 0.0;
    for (const auto& rec : read_state_csv(run() / "final.csv")) {
        if (!rec.fixed) grain_area += std::numbers::pi * rec.radius * rec.radius;
    }
    const double free_width = data.config.pipe.width_m - 2.0 * data.config.pipe.wall_radius_m;
    ASSERT_EQ(d.phi.size(), 61u);
    for (const auto& row : d.phi) {
        double sum = 0.0;
        for (double phi : row) sum += phi;
        EXPECT_NEAR(sum * d.bin_width_m * free_width, grain_area, 1e-12 * grain_area);
    }
}

TEST_F(PaperRunFigures, DensityContrastGrowsAfterTheTransition) {
    const DensitySeries d = read_density(open_run(run()));
    double early = 0.0, late = 0.0;
    int n_early = 0, n_late = 0;
    for (std::size_t k = 0; k < d.step.size(); ++k) {
        if (d.step[k] <= 10000) early += spread(d.phi[k]), ++n_early;
        if (d.step[k] >= 40000) late += spread(d.phi[k]), ++n_late;
    }
    early /= n_early;
    late /= n_late;
    // Homogeneous at first (only the lattice's graininess), plugs and gaps later.
    EXPECT_GT(late, 2.0 * early) << "early " << early << " late " << late;
}

TEST_F(PaperRunFigures, EveryFigureIsDrawnAsPng) {
    for (const char* f :
         {"energy.png", "spacetime_lab.png", "spacetime_comoving.png", "density_profile_final.png",
          "enlargement.png", "snapshot_0000000000.png", "snapshot_0000060000.png"}) {
        const fs::path p = run() / "figures" / f;
        ASSERT_TRUE(fs::exists(p)) << f;
        const std::string bytes = read_text(p);
        EXPECT_EQ(bytes.substr(1, 3), "PNG") << f;
        EXPECT_GT(bytes.size(), 20000u) << f;  // a drawn figure, not an empty canvas
    }
}

TEST_F(PaperRunFigures, PlotRedrawsInSvgAndPdf) {
    CliResult r = run_cli("plot r --format svg", dir_->path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(read_text(run() / "figures" / "energy.svg").find("<svg"), std::string::npos);
    r = run_cli("plot r --format pdf", dir_->path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(read_text(run() / "figures" / "spacetime_lab.pdf").substr(0, 5), "%PDF-");
}

TEST_F(PaperRunFigures, PlotOfANonRunDirectoryIsExitTwo) {
    const CliResult r = run_cli("plot /nonexistent-granpipe-dir", dir_->path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("nonexistent-granpipe-dir"), std::string::npos);
}

}  // namespace
}  // namespace granpipe::testing
