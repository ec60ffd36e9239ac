// The figures of a run, drawn from its directory into DIR/figures/: the energy history
// (the paper's Fig. 4), the space-time density diagram in the lab frame and in a frame
// moving with the dense bands (the paper's Fig. 5), folded snapshots of the pipe and an
// enlargement (Fig. 3) on one colour scale, the final density profile, the analysis
// figures when the analysis is given, and on request a movie from the snapshots. The set
// replaces figures/ as a whole (run/figure_directory.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "run/analysis_json.hpp"

namespace granpipe {

struct FigureRequest {
    std::string format = "png";                   ///< "png", "svg" or "pdf"
    bool movie = false;                           ///< also figures/flow.mp4 from snapshots/
    std::optional<std::int64_t> transition_step;  ///< marked on the energy plot
    /// The run's analysis (analysis.json): its figures, the transition step and the
    /// dense bands' speed for the moving frame. nullptr: the run's figures only.
    const AnalysisReport* analysis = nullptr;
};

/// Whether this granpipe draws figures: false when it was built without Cairo and PLplot
/// (GRANPIPE_BUILD_RENDER=OFF), and then every function that draws throws
/// EnvironmentError with kFiguresNotBuilt (run/figures_unavailable.cpp).
bool figures_built();
inline constexpr const char* kFiguresNotBuilt =
    "this granpipe draws no figures: it was built with GRANPIPE_BUILD_RENDER=OFF (without "
    "Cairo and PLplot); configure with -DGRANPIPE_BUILD_RENDER=ON to draw them";

/// Throws EnvironmentError, before anything is written, when this granpipe cannot draw
/// what `request` asks: it draws no figures (figures_built()), or the movie needs ffmpeg
/// and there is none.
void require_figure_tools(const FigureRequest& request);

/// Draws every figure the run's data (and the analysis) allow and puts them in place of
/// DIR/figures/ once all are drawn; returns the files of the new set. A figure of the
/// old set not drawn again is gone unless it is still current (another format, or the
/// movie, drawn after the last change to the run's data); a failure leaves the old set
/// untouched. Throws InputError when DIR is not a run
/// directory, EnvironmentError when the movie is asked for without ffmpeg (before
/// anything is drawn) or a file cannot be written.
std::vector<std::filesystem::path> make_figures(const std::filesystem::path& run_dir,
                                                const FigureRequest& request);

/// The frame of the moving space-time diagram: the dense bands' speed where the
/// analysis measured one (analysis.json /plugs/velocity/pattern_m_s/median, m/s), else
/// the centre of mass; the title and subtitle say which and why.
struct MovingFrameChoice {
    std::optional<double> speed_m_s;  ///< constant frame speed; empty: centre of mass
    std::string title;
    std::string subtitle;
};
MovingFrameChoice moving_frame_for(const AnalysisReport* analysis);

}  // namespace granpipe
