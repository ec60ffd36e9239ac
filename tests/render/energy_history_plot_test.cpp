// The energy figure has curves in its plotting area, in the curve colours; its legend is
// below the panels, off the curves, and the linear axis carries its power of ten in its
// label instead of a "(x10^-3)" floating above it.
#include "render/energy_history_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "png_probe.hpp"

namespace granpipe::render {
namespace {

EnergyHistory sample_history() {
    EnergyHistory h;
    h.total_grain_mass_kg = 0.0025;
    h.transition_step = 35000;
    for (int s = 0; s <= 100000; s += 500) {
        const double t = s * 1e-5;
        const double ek = s < 35000 ? 0.5 * 0.0025 * std::pow(9.81 * t, 2)
                                    : 0.004 + 0.0005 * std::sin(s / 5000.0);
        h.step.push_back(s);
        h.kinetic_J.push_back(ek);
        h.rotational_J.push_back(0.01 * ek);
    }
    return h;
}

bool is_blue(const test::Pixel& p) {
    return p.b > 120 && p.r < 100 && p.g < 140;
}

/// sample_history() drawn at 1 pixel per point into a scratch directory named `name`.
std::filesystem::path drawn_sample(const std::string& name) {
    const auto file = test::scratch_dir(name) / "energy.png";
    EnergyPlotOptions o;
    o.png_pixels_per_point = 1.0;
    render_energy_history(sample_history(), file, o);
    return file;
}

TEST(EnergyHistoryPlot, PlotAreaHoldsTheBlueKineticEnergyCurve) {
    test::PngProbe png(drawn_sample("energy"));
    // Linear panel frame: x 72 .. 640-36, y 40+48 .. +0.42*640.
    EXPECT_GT(png.count_where(75, 80, 600, 346, is_blue), 400);  // the E_k curve, ~500 px
    EXPECT_GT(
        png.count_where(75, 80, 600, 346, [](const test::Pixel& p) { return p.grey() < 100; }),
        200);  // free-fall dashes, axes ticks, the transition's label
}

int ink(const test::PngProbe& png, int x0, int y0, int x1, int y1) {
    return png.count_where(x0, y0, x1, y1, [](const test::Pixel& p) { return p.grey() < 150.0; });
}

TEST(EnergyHistoryPlot, LegendAndPowerOfTenStayOffTheData) {
    test::PngProbe png(drawn_sample("energy-text"));
    // The top right of the linear panel (frame x 72 .. 604 from y 88), above the plateau,
    // where the legend used to cover the curves, is empty.
    EXPECT_EQ(ink(png, 604 - 250, 88 + 14, 604 - 14, 88 + 56), 0);
    // Nothing floats left of the top time-axis labels, above the energy tick labels.
    EXPECT_EQ(ink(png, 0, 58, 50, 86), 0);
    // The legend is below the log panel: curve colours in the last 40 points.
    EXPECT_GT(png.count_where(72, png.height() - 40, 604, png.height(), is_blue), 20);
}

TEST(EnergyHistoryPlot, RejectsMismatchedSeries) {
    EnergyHistory h = sample_history();
    h.kinetic_J.pop_back();
    EXPECT_THROW(render_energy_history(h, test::scratch_dir("bad") / "x.png"),
                 std::invalid_argument);
}

}  // namespace
}  // namespace granpipe::render
