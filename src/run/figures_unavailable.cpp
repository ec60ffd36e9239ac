// The drawing functions of the run layer in a granpipe built without figures
// (GRANPIPE_BUILD_RENDER=OFF, no Cairo or PLplot): built instead of the files that draw
// (src/run/CMakeLists.txt), each says so with exit status 3, before anything is written.
#include "core/error.hpp"
#include "run/analysis_figures.hpp"
#include "run/figures.hpp"
#include "run/sweep_figures.hpp"
#include "run/twin_figures.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void no_figures() {
    throw EnvironmentError(kFiguresNotBuilt);
}

}  // namespace

std::vector<fs::path> draw_sweep_figures(const SweepPlan&, const std::vector<SweepRow>&) {
    no_figures();
}

bool figures_built() {
    return false;
}

void require_figure_tools(const FigureRequest&) {
    no_figures();
}

std::vector<fs::path> make_figures(const fs::path&, const FigureRequest&) {
    no_figures();
}

std::vector<fs::path> make_analysis_figures(const fs::path&, const AnalysisReport&,
                                            const std::string&) {
    no_figures();
}

void draw_distance_figure(const DistanceSet&, const std::string&, const fs::path&) {
    no_figures();
}

void draw_time_spectrum_figure(const std::vector<double>&, const std::vector<double>&,
                               const analysis::SpectralSlope*, const std::string&,
                               const fs::path&) {
    no_figures();
}

void draw_twin_figures(const fs::path&, const TwinResult&, const std::vector<double>&,
                       const std::vector<double>&, const EnergySeries&, const EnergySeries&,
                       const std::string&) {
    no_figures();
}

}  // namespace granpipe
