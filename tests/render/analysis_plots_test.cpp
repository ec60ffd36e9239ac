// The generic chart keeps its text readable and off the data: the legend below the plot,
// a marker's label inside the frame even at its right edge, a log axis with at least two
// labelled decades, and no floating "(x10^-3)" multiplier beside a linear axis.
#include "render/analysis_plots.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "png_probe.hpp"
#include "render/internal_decade_scale.hpp"

namespace granpipe::render {
namespace {

using test::Pixel;
using test::PngProbe;

// Layout at 1 pixel per point, no notes: the frame spans x 72 .. 616, y 50 .. 368.
constexpr int kLeft = 72, kRight = 616, kTop = 50, kBottom = 368;

bool is_blue(const Pixel& p) {
    return p.b > p.r + 60 && p.b > p.g + 30;
}
bool is_green(const Pixel& p) {
    return p.g > p.r + 50 && p.g > p.b + 30;
}
bool is_ink(const Pixel& p) {
    return p.grey() < 200;
}

int count(const PngProbe& png, int x0, int y0, int x1, int y1, bool (*pred)(const Pixel&)) {
    return png.count_where(x0, y0, x1, y1, pred);
}

Chart one_pixel_chart() {
    Chart c;
    c.title = "t";
    c.png_pixels_per_point = 1.0;
    return c;
}

TEST(AnalysisChart, LegendIsDrawnBelowThePlotNotOverTheData) {
    // A zig-zag line that covers the whole frame, the top right corner included, where the
    // legend used to sit.
    Chart c = one_pixel_chart();
    ChartSeries s{"a long legend label for the zig-zag series",
                  {},
                  {},
                  {},
                  SeriesStyle::Line,
                  SeriesColour::Blue};
    for (int i = 0; i <= 300; ++i) {
        s.x.push_back(i / 300.0);
        s.y.push_back(i % 2);
    }
    c.series.push_back(s);
    const auto dir = test::scratch_dir("chart-legend");
    render_chart(c, dir / "c.png");
    const PngProbe png(dir / "c.png");
    // The top right of the frame shows the data, as densely as the top left.
    const int w = kRight - kLeft, h = kBottom - kTop;
    const int right = count(png, kRight - w / 2, kTop + 8, kRight - 12, kTop + h / 8, is_blue);
    const int left = count(png, kLeft + 12, kTop + 8, kLeft + w / 2, kTop + h / 8, is_blue);
    EXPECT_GT(right, left / 2) << "right " << right << " left " << left;
    // The legend is below the axis label: the canvas grew, and its text is there.
    ASSERT_GT(png.height(), 420);
    EXPECT_GT(count(png, kLeft, 420, kRight, png.height(), is_blue), 50);
}

TEST(AnalysisChart, MarkerLabelNearTheRightEdgeStaysInsideTheFrame) {
    Chart c = one_pixel_chart();
    c.log_x = true;
    c.series.push_back({"", {1.0, 1000.0}, {1.0, 2.0}, {}, SeriesStyle::Line, SeriesColour::Blue});
    c.markers.push_back({1000.0, "f#dhi#u"});
    const auto dir = test::scratch_dir("chart-marker");
    render_chart(c, dir / "c.png");
    const PngProbe png(dir / "c.png");
    // The marker line is the column with most green pixels.
    int line_x = kLeft, most = 0;
    for (int x = kLeft; x < kRight; ++x) {
        const int n = count(png, x, kTop, x + 1, kBottom, is_green);
        if (n > most) most = n, line_x = x;
    }
    ASSERT_GT(line_x, kRight - 40);  // at the right end of the axis
    // Its label is left of it (drawn right of the line it was cut off by the frame).
    const int label = count(png, line_x - 40, kBottom - 40, line_x - 3, kBottom, is_green);
    EXPECT_GT(label, 15);
}

TEST(AnalysisChart, LogAxisSpanningLessThanADecadeShowsTwoLabelledDecades) {
    Chart c = one_pixel_chart();
    c.log_y = true;
    c.series.push_back({"", {0.0, 1.0}, {2e-4, 2.5e-3}, {}, SeriesStyle::Line, SeriesColour::Blue});
    const auto dir = test::scratch_dir("chart-decades");
    render_chart(c, dir / "c.png");
    const PngProbe png(dir / "c.png");
    // Tick labels left of the frame: count separate runs of rows with ink.
    int runs = 0;
    bool inside = false;
    for (int y = kTop - 10; y < kBottom + 10; ++y) {
        const bool ink = count(png, kLeft - 40, y, kLeft - 4, y + 1, is_ink) > 0;
        if (ink && !inside) ++runs;
        inside = ink;
    }
    EXPECT_GE(runs, 2);
}

TEST(AnalysisChart, SmallNumbersCarryTheirPowerOfTenInTheAxisLabel) {
    Chart c = one_pixel_chart();
    c.y_label = "energy (J)";
    c.series.push_back(
        {"", {0.0, 1.0, 2.0}, {0.0, 0.006, 0.003}, {}, SeriesStyle::Line, SeriesColour::Blue});
    const auto dir = test::scratch_dir("chart-multiplier");
    render_chart(c, dir / "c.png");
    const PngProbe png(dir / "c.png");
    // Nothing floats above the y axis's tick labels (PLplot's "(x10^-3)" went there).
    EXPECT_EQ(count(png, 0, 0, kLeft - 6, kTop - 3, is_ink), 0);
}

TEST(DecadeScale, PutsThePowerOfTenIntoTheUnit) {
    using internal::decade_scale_for;
    EXPECT_EQ(decade_scale_for(0.5).exponent, 0);
    EXPECT_EQ(decade_scale_for(6e4).exponent, 0);
    EXPECT_EQ(decade_scale_for(0.006).exponent, -3);
    EXPECT_EQ(decade_scale_for(0.05).exponent, -3);
    EXPECT_EQ(decade_scale_for(2e5).exponent, 3);
    const auto milli = decade_scale_for(0.006);
    EXPECT_DOUBLE_EQ(milli.apply(0.006), 6.0);
    EXPECT_EQ(milli.label("energy (J)"), "energy (10#u-3#d J)");
    EXPECT_EQ(milli.label("count"), "count (×10#u-3#d)");
    EXPECT_EQ(decade_scale_for(1.0).label("v (m/s)"), "v (m/s)");
}

}  // namespace
}  // namespace granpipe::render
