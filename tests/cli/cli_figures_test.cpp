// The figures and the density field of a 60,000-step default run carry the physics:
// the field integrates to the grains' area, its contrast grows after the transition,
// and every figure is drawn (PNG by default, SVG/PDF on request). `plot` redraws every
// figure, the analysis figures included; its set replaces the old one, so figures of
// snapshots that are gone go too; a failed plot, or a movie without ffmpeg, leaves the
// old figures as they were; the snapshots share one colour scale.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <set>

#include "cli_test_util.hpp"
#include "io/csv_state.hpp"
#include "render/colour_map.hpp"
#include "render/png_probe.hpp"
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
    /// A copy of the run (no analysis.json: it ran with --no-analysis) for a test that
    /// changes it, so the others see the run as it was made.
    static fs::path copy_of_run(const ScratchDir& dir) {
        const fs::path to = dir.path() / "r";
        fs::copy(run(), to, fs::copy_options::recursive);
        return to;
    }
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
    ScratchDir dir;
    const fs::path copy = copy_of_run(dir);
    CliResult r = run_cli("plot r --format svg", dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(read_text(copy / "figures" / "energy.svg").find("<svg"), std::string::npos);
    r = run_cli("plot r --format pdf", dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(read_text(copy / "figures" / "spacetime_lab.pdf").substr(0, 5), "%PDF-");
    // Nothing changed in between: the SVG figures are still current and stay.
    EXPECT_TRUE(fs::exists(copy / "figures" / "energy.svg"));
}

/// The file names in `dir` ending in `ext` ("" for all, hidden ones included).
std::set<std::string> names_in(const fs::path& dir, const std::string& ext = "") {
    std::set<std::string> out;
    if (!fs::is_directory(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (ext.empty() || e.path().extension() == ext) out.insert(n);
    }
    return out;
}

/// Hidden directories a plot leaves beside figures/ (it draws into one).
int hidden_dirs(const fs::path& run) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(run))
        n += e.is_directory() && e.path().filename().string().front() == '.' ? 1 : 0;
    return n;
}

TEST_F(PaperRunFigures, PlotDrawsEveryFigureTheAnalysisFiguresIncluded) {
    ScratchDir dir;
    const fs::path r = copy_of_run(dir);
    const CliResult res = run_cli("plot r --format pdf", dir.path());
    ASSERT_EQ(res.status, 0) << res.output;
    EXPECT_TRUE(fs::exists(r / "analysis.json"));  // made for the analysis figures
    const auto pdf = names_in(r / "figures", ".pdf");
    // energy, 2 space-time, density profile, 4 snapshots, enlargement, 5 analysis figures.
    EXPECT_EQ(pdf.size(), 14u) << res.output;
    for (const char* f : {"plug_distances.pdf", "time_spectrum.pdf", "time_spectrum_slope.pdf",
                          "spatial_spectrum.pdf", "velocity_profile.pdf", "spacetime_comoving.pdf",
                          "energy.pdf"})
        EXPECT_TRUE(pdf.count(f)) << f;
    // `plot` prints the files of the new set.
    EXPECT_NE(res.output.find("velocity_profile.pdf"), std::string::npos);
}

TEST_F(PaperRunFigures, PlotDropsFiguresOfSnapshotsThatAreGoneAndKeepsOtherFiles) {
    ScratchDir dir;
    const fs::path r = copy_of_run(dir);
    ASSERT_EQ(run_cli("plot r", dir.path()).status, 0);
    ASSERT_TRUE(fs::exists(r / "figures" / "snapshot_0000040000.png"));
    { std::ofstream(r / "figures" / "notes.txt") << "mine\n"; }
    fs::remove(r / "snapshots" / "step_0000040000.csv");
    fs::create_directory(r / ".figures-new-999999999");  // of a killed plot: no such process
    const CliResult res = run_cli("plot r", dir.path());
    ASSERT_EQ(res.status, 0) << res.output;
    const auto png = names_in(r / "figures", ".png");
    EXPECT_FALSE(png.count("snapshot_0000040000.png"));
    EXPECT_TRUE(png.count("snapshot_0000020000.png"));
    EXPECT_TRUE(png.count("velocity_profile.png"));
    EXPECT_EQ(read_text(r / "figures" / "notes.txt"), "mine\n");  // not granpipe's: kept
    EXPECT_EQ(hidden_dirs(r), 0);  // its own and the killed plot's are gone
}

TEST_F(PaperRunFigures, FailedPlotLeavesThePreviousFiguresUntouched) {
    ScratchDir dir;
    const fs::path r = copy_of_run(dir);
    const auto before = names_in(r / "figures");
    const std::string energy = read_text(r / "figures" / "energy.png");
    { std::ofstream(r / "density.csv") << "step,time\nnot a number\n"; }
    CliResult res = run_cli("plot r", dir.path());
    EXPECT_EQ(res.status, 2) << res.output;
    EXPECT_NE(res.output.find("density.csv"), std::string::npos) << res.output;
    EXPECT_EQ(names_in(r / "figures"), before);
    EXPECT_EQ(read_text(r / "figures" / "energy.png"), energy);
    EXPECT_EQ(hidden_dirs(r), 0);
    // Without figures before, a failure leaves no (empty) figures/.
    fs::remove_all(r / "figures");
    res = run_cli("plot r", dir.path());
    EXPECT_EQ(res.status, 2) << res.output;
    EXPECT_FALSE(fs::exists(r / "figures"));
    EXPECT_EQ(hidden_dirs(r), 0);
}

TEST_F(PaperRunFigures, MovieWithoutFfmpegIsAnEnvironmentError) {
    ScratchDir dir;
    const fs::path r = copy_of_run(dir);
    const auto before = names_in(r / "figures");
    const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
    ::setenv("PATH", (dir.path() / "no-tools").c_str(), 1);
    const CliResult res = run_cli("plot r --movie", dir.path());
    ::setenv("PATH", path.c_str(), 1);
    EXPECT_EQ(res.status, 3) << res.output;
    EXPECT_NE(res.output.find("ffmpeg not found (apt-get install ffmpeg)"), std::string::npos)
        << res.output;
    EXPECT_EQ(res.output.find("internal error"), std::string::npos) << res.output;
    EXPECT_EQ(names_in(r / "figures"), before);
    EXPECT_EQ(hidden_dirs(r), 0);
}

// How many pixels of the folded strips (left of the colour bar) are within 40 of `c`.
int pixels_near(const render::test::PngProbe& png, render::Rgb c) {
    return png.count_where(0, 0, png.width() - 2 * 100, png.height(), [&](const auto& p) {
        return std::abs(p.r - 255 * c.r) + std::abs(p.g - 255 * c.g) + std::abs(p.b - 255 * c.b) <
               40;
    });
}

TEST_F(PaperRunFigures, SnapshotsShareTheRunsColourScale) {
    // The run's range of v_x over every snapshot's moving grains.
    double lo = 1e300, hi = -1e300;
    for (const auto& e : fs::directory_iterator(run() / "snapshots"))
        for (const auto& g : read_state_csv(e.path()))
            if (!g.fixed) lo = std::min(lo, g.vx), hi = std::max(hi, g.vx);
    ASSERT_GT(hi, lo + 0.5);
    // At step 0 every grain is at rest: on the run's scale its colour is that of 0 m/s,
    // not the middle of a scale of its own.
    const render::test::PngProbe png(run() / "figures" / "snapshot_0000000000.png");
    const render::ColourMap map = render::speed_colour_map();
    const render::Rgb at_rest = map.at((0.0 - lo) / (hi - lo));
    EXPECT_GT(pixels_near(png, at_rest), 100000);
    EXPECT_LT(pixels_near(png, map.at(0.5)), 1000);
}

TEST_F(PaperRunFigures, PlotOfANonRunDirectoryIsExitTwo) {
    const CliResult r = run_cli("plot /nonexistent-granpipe-dir", dir_->path());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("nonexistent-granpipe-dir"), std::string::npos);
}

}  // namespace
}  // namespace granpipe::testing
