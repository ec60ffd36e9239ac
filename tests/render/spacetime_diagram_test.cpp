// The space-time diagram draws dense bins dark where they are, on a grey scale that spans
// the run's own values (a plug at 0.73 among flow at 0.60-0.70 is black on light grey),
// the co-moving frame makes a streak advected with the centre of mass vertical, and a
// frame moving at the bands' own speed makes bands faster than the centre of mass vertical.
#include "render/spacetime_diagram.hpp"

#include <gtest/gtest.h>

#include "png_probe.hpp"

namespace granpipe::render {
namespace {

using test::PngProbe;

constexpr int kBins = 100;
constexpr int kRows = 40;

// Background 0.2; bin `streak_bin(r)` of row r at 0.85. Layout known to the test:
// L = 1 m, w = 0.01 m, rows at steps 0, 1000, ...
DensitySeries field_with_streak(int (*streak_bin)(int), double (*x_com)(int)) {
    DensitySeries f;
    f.bin_width_m = 0.01;
    for (int r = 0; r < kRows; ++r) {
        std::vector<double> row(kBins, 0.2);
        for (int d = -2; d <= 2; ++d)
            row[static_cast<std::size_t>((streak_bin(r) + d + kBins) % kBins)] = 0.85;
        f.step.push_back(1000 * r);
        f.phi.push_back(row);
        f.x_com_m.push_back(x_com(r));
    }
    return f;
}

// The plot area is found from the image itself: the streak is the darkest column
// band; its pixel x relative to the frame's x range tells where it sits.
struct Column {
    int x;
    double grey;
};

// The middle of the darkest run of columns (a streak drawn black is several columns wide).
Column darkest_column(const PngProbe& png, int y0, int y1, int x0, int x1) {
    Column best{x0, 1e9};
    int run_end = x0;
    for (int x = x0; x < x1; ++x) {
        const double g = png.mean_grey(x, y0, x + 1, y1);
        if (g < best.grey - 1.0) {
            best = {x, g};
            run_end = x;
        } else if (g <= best.grey + 1.0 && run_end == x - 1) {
            run_end = x;
        }
    }
    best.x = (best.x + run_end) / 2;
    return best;
}

// Frame of the default layout (points): left 78, top 40, right margin 100 (150 with the
// time axis in s, for fields with times), bottom 52.
struct Frame {
    int x0, x1, y0, y1;
};
Frame frame_of(const PngProbe& png, const SpaceTimeOptions& o, bool time_axis = false) {
    const double s = o.png_pixels_per_point;
    const double right = time_axis ? 150.0 : 100.0;
    return {static_cast<int>(78 * s) + 3, static_cast<int>((o.width_pt - right) * s) - 3,
            static_cast<int>(40 * s) + 3, png.height() - static_cast<int>(52 * s) - 3};
}

TEST(SpaceTimeDiagram, DenseStreakIsDarkAndInPlace) {
    const auto dir = test::scratch_dir("spacetime");
    const DensitySeries f = field_with_streak([](int) { return 30; }, [](int) { return 0.5; });
    SpaceTimeOptions o;
    o.png_pixels_per_point = 1.0;
    render_spacetime_lab(f, dir / "lab.png", o);
    PngProbe png(dir / "lab.png");
    const Frame fr = frame_of(png, o);
    const Column dark = darkest_column(png, fr.y0, fr.y1, fr.x0, fr.x1);
    const double background = png.mean_grey(fr.x0 + (fr.x1 - fr.x0) * 3 / 4, fr.y0,
                                            fr.x0 + (fr.x1 - fr.x0) * 3 / 4 + 5, fr.y1);
    EXPECT_LT(dark.grey, 0.5 * background);  // 0.85 is near black, 0.2 light grey
    EXPECT_GT(background, 150.0);
    // Bins 28..32 centred at x = 0.305 m of 1 m.
    const double where = static_cast<double>(dark.x - (fr.x0 - 3)) / ((fr.x1 + 3) - (fr.x0 - 3));
    EXPECT_NEAR(where, 0.305, 0.02);
}

TEST(SpaceTimeDiagram, CoMovingFrameStraightensAStreakMovingWithTheCentreOfMass) {
    const auto dir = test::scratch_dir("comoving");
    // The streak moves two bins per row; so does x_com (0.02 m per row).
    const DensitySeries f =
        field_with_streak([](int r) { return 10 + 2 * r; }, [](int r) { return 0.5 + 0.02 * r; });
    SpaceTimeOptions o;
    o.png_pixels_per_point = 1.0;
    render_spacetime_lab(f, dir / "lab.png", o);
    render_spacetime_comoving(f, dir / "comoving.png", o);
    PngProbe lab(dir / "lab.png");
    PngProbe com(dir / "comoving.png");
    const Frame fr = frame_of(lab, o);
    const int band = (fr.y1 - fr.y0) / 6;
    // Darkest column in a band near the bottom (early rows) and near the top (late rows).
    const auto lab_early = darkest_column(lab, fr.y1 - band, fr.y1, fr.x0, fr.x1);
    const auto lab_late = darkest_column(lab, fr.y0, fr.y0 + band, fr.x0, fr.x1);
    const auto com_early = darkest_column(com, fr.y1 - band, fr.y1, fr.x0, fr.x1);
    const auto com_late = darkest_column(com, fr.y0, fr.y0 + band, fr.x0, fr.x1);
    const double px_per_bin = static_cast<double>(fr.x1 - fr.x0 + 6) / kBins;
    EXPECT_GT(lab_late.x - lab_early.x, 40 * px_per_bin);             // tilted: ~65 bins apart
    EXPECT_LT(std::abs(com_late.x - com_early.x), 2.5 * px_per_bin);  // vertical
    EXPECT_LT(com_late.grey, 100.0);
    // In the co-moving frame the streak sits at xi = x - x_com = 0.105 - 0.5 => bin 10.5 of [-L/2,
    // L/2).
    const double where =
        static_cast<double>(com_early.x - (fr.x0 - 3)) / ((fr.x1 + 3) - (fr.x0 - 3));
    EXPECT_NEAR(where, 0.105, 0.02);
}

// Rows of flowing grains at 0.60 .. 0.70 (the pipe's range between plugs) and a plug of
// five bins at 0.73, the close packing of two lanes, moving `bins_per_row` per row;
// x_com moves one bin per row. Rows 0.01 s apart.
DensitySeries plug_in_flow(int bins_per_row) {
    DensitySeries f;
    f.bin_width_m = 0.01;
    for (int r = 0; r < kRows; ++r) {
        std::vector<double> row(kBins);
        for (int k = 0; k < kBins; ++k) row[static_cast<std::size_t>(k)] = 0.60 + 0.02 * (k % 6);
        for (int d = 0; d < 5; ++d)
            row[static_cast<std::size_t>((20 + bins_per_row * r + d) % kBins)] = 0.73;
        f.step.push_back(1000 * r);
        f.time_s.push_back(0.01 * r);
        f.phi.push_back(row);
        f.x_com_m.push_back(0.5 + 0.01 * r);
    }
    return f;
}

TEST(SpaceTimeDiagram, GreyScaleSpansTheRunsValuesSoPlugsStandOut) {
    const DensitySeries f = plug_in_flow(0);
    const GreyScale g = grey_scale_of(f);
    EXPECT_NEAR(g.phi_white, 0.60, 1e-12);  // 5th percentile
    EXPECT_NEAR(g.phi_black, 0.73, 1e-12);  // 99.5th percentile: the plug
    const auto dir = test::scratch_dir("spacetime-contrast");
    SpaceTimeOptions o;
    o.png_pixels_per_point = 1.0;
    render_spacetime_lab(f, dir / "lab.png", o);
    PngProbe png(dir / "lab.png");
    const Frame fr = frame_of(png, o, true);
    const Column plug = darkest_column(png, fr.y0, fr.y1, fr.x0, fr.x1);
    const double flow =
        png.mean_grey(fr.x0 + (fr.x1 - fr.x0) / 2, fr.y0, fr.x0 + (fr.x1 - fr.x0) / 2 + 12, fr.y1);
    // On a fixed 0 .. 0.8 scale the plug was 19 grey levels darker than the flow.
    EXPECT_LT(plug.grey, 30.0);
    EXPECT_GT(flow - plug.grey, 100.0) << "flow " << flow << " plug " << plug.grey;
}

TEST(SpaceTimeDiagram, GreyScaleBoundsCanBeFixedAndAUniformFieldStillHasARange) {
    SpaceTimeOptions o;
    o.phi_white = 0.0;
    o.phi_black = 0.9;
    const GreyScale fixed = grey_scale_of(plug_in_flow(0), o);
    EXPECT_EQ(fixed.phi_white, 0.0);
    EXPECT_EQ(fixed.phi_black, 0.9);
    DensitySeries lattice;
    lattice.bin_width_m = 0.1;
    lattice.step = {0, 1};
    lattice.phi = {{0.65, 0.65}, {0.65, 0.65}};
    const GreyScale g = grey_scale_of(lattice);
    EXPECT_GT(g.phi_black, g.phi_white);
    EXPECT_NEAR(0.5 * (g.phi_white + g.phi_black), 0.65, 1e-12);
}

TEST(SpaceTimeDiagram, FrameMovingWithTheBandsStraightensBandsFasterThanTheCentreOfMass) {
    // The plug moves 2 bins per row (2 m/s), the centre of mass 1 bin per row (1 m/s).
    const DensitySeries f = plug_in_flow(2);
    const auto dir = test::scratch_dir("spacetime-bands");
    SpaceTimeOptions o;
    o.png_pixels_per_point = 1.0;
    render_spacetime_comoving(f, dir / "com.png", o);
    render_spacetime_moving(f, 2.0, dir / "bands.png", o);
    PngProbe com(dir / "com.png");
    PngProbe bands(dir / "bands.png");
    const Frame fr = frame_of(com, o, true);
    const int band = (fr.y1 - fr.y0) / 6;
    const double px_per_bin = static_cast<double>(fr.x1 - fr.x0 + 6) / kBins;
    const auto com_early = darkest_column(com, fr.y1 - band, fr.y1, fr.x0, fr.x1);
    const auto com_late = darkest_column(com, fr.y0, fr.y0 + band, fr.x0, fr.x1);
    const auto bands_early = darkest_column(bands, fr.y1 - band, fr.y1, fr.x0, fr.x1);
    const auto bands_late = darkest_column(bands, fr.y0, fr.y0 + band, fr.x0, fr.x1);
    EXPECT_GT(std::abs(com_late.x - com_early.x), 20 * px_per_bin);       // ~33 bins: tilted
    EXPECT_LT(std::abs(bands_late.x - bands_early.x), 2.5 * px_per_bin);  // upright
    // xi = x - v t = 0.225 m - L/2 at t = 0 => 0.725 of the [-L/2, L/2) axis.
    const double where =
        static_cast<double>(bands_early.x - (fr.x0 - 3)) / ((fr.x1 + 3) - (fr.x0 - 3));
    EXPECT_NEAR(where, 0.725, 0.03);
}

TEST(SpaceTimeDiagram, ToMovingFrameShiftsEachRowByItsFramePosition) {
    DensitySeries f;
    f.bin_width_m = 0.25;
    f.step = {0, 1};
    f.time_s = {0.0, 0.5};
    f.phi = {{0.1, 0.2, 0.3, 0.4}, {0.1, 0.2, 0.3, 0.4}};
    const std::vector<double> x = constant_speed_frame(f, 0.5);  // 0 and 0.25 m
    EXPECT_EQ(x, (std::vector<double>{0.0, 0.25}));
    const DensitySeries m = to_moving_frame(f, x);
    // Row 0: xi = -0.5 .. 0.5 reads x = -0.5 .. 0.5 (wrapped); row 1 one bin further.
    EXPECT_EQ(m.phi[0], (std::vector<double>{0.3, 0.4, 0.1, 0.2}));
    EXPECT_EQ(m.phi[1], (std::vector<double>{0.4, 0.1, 0.2, 0.3}));
    EXPECT_THROW(to_moving_frame(f, std::vector<double>{0.0}), std::invalid_argument);
    f.time_s.clear();
    EXPECT_THROW(constant_speed_frame(f, 1.0), std::invalid_argument);
}

TEST(SpaceTimeDiagram, ToComovingFrameShiftsByWholeBinsAndKeepsValues) {
    DensitySeries f;
    f.bin_width_m = 0.25;
    f.step = {0};
    f.phi = {{0.1, 0.2, 0.3, 0.4}};
    f.x_com_m = {0.75};  // xi = -0.5 .. 0.5 reads x = 0.25 .. 1.25
    const DensitySeries c = to_comoving_frame(f);
    EXPECT_EQ(c.phi[0], (std::vector<double>{0.2, 0.3, 0.4, 0.1}));
    f.x_com_m = {0.75 + 3.0};  // unwrapped x_com, same picture
    EXPECT_EQ(to_comoving_frame(f).phi[0], c.phi[0]);
}

TEST(SpaceTimeDiagram, RejectsRaggedRowsAndMissingCentreOfMass) {
    DensitySeries f;
    f.bin_width_m = 0.5;
    f.step = {0, 1};
    f.phi = {{0.1, 0.2}, {0.1}};
    EXPECT_THROW(validate(f), std::invalid_argument);
    f.phi = {{0.1, 0.2}, {0.1, 0.3}};
    EXPECT_NO_THROW(validate(f));
    EXPECT_THROW(to_comoving_frame(f), std::invalid_argument);
}

}  // namespace
}  // namespace granpipe::render
