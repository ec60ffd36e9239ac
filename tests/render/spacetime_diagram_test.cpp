// The space-time diagram draws dense bins dark where they are, and the co-moving
// frame makes a streak advected with the centre of mass vertical.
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
DensityField field_with_streak(int (*streak_bin)(int), double (*x_com)(int)) {
    DensityField f;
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

Column darkest_column(const PngProbe& png, int y0, int y1, int x0, int x1) {
    Column best{x0, 1e9};
    for (int x = x0; x < x1; ++x) {
        const double g = png.mean_grey(x, y0, x + 1, y1);
        if (g < best.grey) best = {x, g};
    }
    return best;
}

// Frame of the default layout (points): left 78, top 40, right margin 100, bottom 52.
struct Frame {
    int x0, x1, y0, y1;
};
Frame frame_of(const PngProbe& png, const SpaceTimeOptions& o) {
    const double s = o.png_pixels_per_point;
    return {static_cast<int>(78 * s) + 3, static_cast<int>((o.width_pt - 100) * s) - 3,
            static_cast<int>(40 * s) + 3, png.height() - static_cast<int>(52 * s) - 3};
}

TEST(SpaceTimeDiagram, DenseStreakIsDarkAndInPlace) {
    const auto dir = test::scratch_dir("spacetime");
    const DensityField f = field_with_streak([](int) { return 30; }, [](int) { return 0.5; });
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
    const DensityField f =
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

TEST(SpaceTimeDiagram, ToComovingFrameShiftsByWholeBinsAndKeepsValues) {
    DensityField f;
    f.bin_width_m = 0.25;
    f.step = {0};
    f.phi = {{0.1, 0.2, 0.3, 0.4}};
    f.x_com_m = {0.75};  // xi = -0.5 .. 0.5 reads x = 0.25 .. 1.25
    const DensityField c = to_comoving_frame(f);
    EXPECT_EQ(c.phi[0], (std::vector<double>{0.2, 0.3, 0.4, 0.1}));
    f.x_com_m = {0.75 + 3.0};  // unwrapped x_com, same picture
    EXPECT_EQ(to_comoving_frame(f).phi[0], c.phi[0]);
}

TEST(SpaceTimeDiagram, RejectsRaggedRowsAndMissingCentreOfMass) {
    DensityField f;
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
