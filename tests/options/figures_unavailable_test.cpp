// A granpipe built without figures (GRANPIPE_BUILD_RENDER=OFF) says so: every drawing
// function of the run layer throws EnvironmentError (exit 3) naming the option, before
// anything is written. Built in every configuration from run/figures_unavailable.cpp
// alone, without the files it stands in for.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run/analysis_figures.hpp"
#include "run/figures.hpp"
#include "run/twin_figures.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

namespace fs = std::filesystem;
using test::error_message;

void expect_names_the_option(const std::function<void()>& draw) {
    const std::string message = error_message<EnvironmentError>(draw);
    EXPECT_NE(message.find("GRANPIPE_BUILD_RENDER=OFF"), std::string::npos) << message;
    EXPECT_NE(message.find("-DGRANPIPE_BUILD_RENDER=ON"), std::string::npos) << message;
}

TEST(FiguresUnavailable, SaysSoBeforeWritingAnything) {
    test::ScratchDir dir;
    EXPECT_FALSE(figures_built());
    expect_names_the_option([] { require_figure_tools({}); });
    expect_names_the_option([&] { make_figures(dir.path(), {}); });
    expect_names_the_option([&] { make_analysis_figures(dir.path(), AnalysisReport{}); });
    expect_names_the_option(
        [&] { draw_distance_figure(DistanceSet{}, "t", dir.path() / "d.png"); });
    expect_names_the_option(
        [&] { draw_time_spectrum_figure({}, {}, nullptr, "t", dir.path() / "s.png"); });
    expect_names_the_option(
        [&] { draw_twin_figures(dir.path(), TwinResult{}, {}, {}, {}, {}, ".png"); });
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

}  // namespace
}  // namespace granpipe
