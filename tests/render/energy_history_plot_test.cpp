// The energy figure has curves in its plotting area, in the curve colours.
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

TEST(EnergyHistoryPlot, PlotAreaHoldsTheBlueKineticEnergyCurve) {
    const auto dir = test::scratch_dir("energy");
    EnergyPlotOptions o;
    o.png_pixels_per_point = 1.0;
    render_energy_history(sample_history(), dir / "energy.png", o);
    test::PngProbe png(dir / "energy.png");
    // Linear panel frame: x 72 .. 640-36, y 30+48 .. +0.42*640.
    int blue = 0;
    int dark = 0;
    for (int y = 80; y < 78 + 268; ++y) {
        for (int x = 75; x < 600; ++x) {
            const test::Pixel p = png.at(x, y);
            if (p.b > 120 && p.r < 100 && p.g < 140) ++blue;
            if (p.grey() < 100) ++dark;
        }
    }
    EXPECT_GT(blue, 400);  // the E_k curve, ~500 px long
    EXPECT_GT(dark, 200);  // free-fall dashes, axes ticks, legend text
}

TEST(EnergyHistoryPlot, RejectsMismatchedSeries) {
    EnergyHistory h = sample_history();
    h.kinetic_J.pop_back();
    EXPECT_THROW(render_energy_history(h, test::scratch_dir("bad") / "x.png"),
                 std::invalid_argument);
}

}  // namespace
}  // namespace granpipe::render
