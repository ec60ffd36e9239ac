// Snapshots colour grains by vx: fast and slow grains come out in different
// colours, wall grains grey, each where it belongs.
#include "render/pipe_snapshot.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "png_probe.hpp"
#include "render/colour_map.hpp"

namespace granpipe::render {
namespace {

using test::PngProbe;

// One slow grain at x = 0.1 m and one fast grain at x = 0.3 m of a 0.4 m section;
// wall grains along y = 0 and y = D.
ParticleTable two_grains() {
    ParticleTable t;
    const double R = 0.01;
    for (double x = 0.0; x < 0.4; x += R) {
        t.push_back({x, 0.0, R / 3, 0, 0, 0, 0, true});
        t.push_back({x, 0.05, R / 3, 0, 0, 0, 0, true});
    }
    t.push_back({0.1, 0.025, R, 0.5, 0, 0, 0.0, false});
    t.push_back({0.3, 0.025, R, 3.0, 0, 0, 0.0, false});
    return t;
}

TEST(PipeSnapshot, FastAndSlowGrainsDifferInColour) {
    const auto dir = test::scratch_dir("snapshot");
    EnlargementOptions o;
    o.png_pixels_per_point = 1.0;
    render_pipe_enlargement(two_grains(), 5000, {0.4, 0.05}, 0.0, 0.4, dir / "enlarged.png", o);
    PngProbe png(dir / "enlarged.png");
    // Layout: frame from x = 64 pt, width 800 - 64 - 110 = 626 pt for 0.4 m; top 44 pt.
    const double scale = 626.0 / 0.4;
    auto pixel_at = [&](double x_m, double y_m, double dx_m) {
        const int px = static_cast<int>(64.0 + (x_m + dx_m) * scale);
        // y extent: wall grains reach -R/3 - margin to D + R/3 + margin.
        const double y_lo = -0.01 / 3 - 0.001;
        const double y_hi = 0.05 + 0.01 / 3 + 0.001;
        const int py = static_cast<int>(44.0 + (y_hi - y_m) * scale);
        (void)y_lo;
        return png.at(px, py);
    };
    // Sample off the radial line (the line points along +x at angle 0).
    const test::Pixel slow = pixel_at(0.1, 0.025 + 0.005, 0.0);
    const test::Pixel fast = pixel_at(0.3, 0.025 + 0.005, 0.0);
    const Rgb slow_expected = speed_colour_map().at(0.0);
    const Rgb fast_expected = speed_colour_map().at(1.0);
    EXPECT_NEAR(slow.r, 255 * slow_expected.r, 12);
    EXPECT_NEAR(slow.g, 255 * slow_expected.g, 12);
    EXPECT_NEAR(slow.b, 255 * slow_expected.b, 12);
    EXPECT_NEAR(fast.r, 255 * fast_expected.r, 12);
    EXPECT_NEAR(fast.g, 255 * fast_expected.g, 12);
    EXPECT_NEAR(fast.b, 255 * fast_expected.b, 12);
    const double distance =
        std::abs(slow.r - fast.r) + std::abs(slow.g - fast.g) + std::abs(slow.b - fast.b);
    EXPECT_GT(distance, 200.0);
    // A wall grain centre is grey.
    const test::Pixel wall = pixel_at(0.2, 0.0, 0.0);
    EXPECT_EQ(wall.r, wall.g);
    EXPECT_EQ(wall.g, wall.b);
    EXPECT_LT(wall.r, 200);
    // Between the grains the pipe is white.
    const test::Pixel empty = pixel_at(0.2, 0.025, 0.0);
    EXPECT_GT(empty.grey(), 250.0);
}

TEST(PipeSnapshot, FoldedPipeHasOneStripPerSixthAndColouredGrains) {
    const auto dir = test::scratch_dir("folded");
    ParticleTable t;
    for (int i = 0; i < 60; ++i)
        t.push_back({0.01 + 0.02 * i, 0.025, 0.01, i < 30 ? 0.1 : 2.0, 0, 0, 0.3 * i, false});
    SnapshotOptions o;
    o.png_pixels_per_point = 1.0;
    render_pipe_snapshot(t, 1000, {1.2, 0.05}, dir / "folded.png", o);
    PngProbe png(dir / "folded.png");
    EXPECT_EQ(png.width(), 900);
    // Six strips of 0.2 m, 0.052 m high (D plus 2 % margins, no wall grains) + 30 pt gap each,
    // under a 56 pt header.
    const double scale = (900.0 - 40.0 - 100.0) / 0.2;
    const double strip = 0.052 * scale + 30.0;
    EXPECT_NEAR(png.height(), 56.0 + 6 * strip + 16.0, 2.0);
    // Strip 0 holds slow grains (dark), strip 5 fast ones (bright).
    const int y_mid0 = static_cast<int>(56.0 + 0.5 * 0.052 * scale);
    const int y_mid5 = static_cast<int>(56.0 + 5 * strip + 0.5 * 0.052 * scale);
    const int x =
        static_cast<int>(40.0 + 0.05 * scale);  // x = 0.05 m into the strip: a grain centre ± line
    const double slow = png.mean_grey(x - 3, y_mid0 - 8, x + 3, y_mid0 - 4);
    const double fast = png.mean_grey(x - 3, y_mid5 - 8, x + 3, y_mid5 - 4);
    EXPECT_LT(slow, 100.0);
    EXPECT_GT(fast, 150.0);
}

TEST(PipeSnapshot, SpeedScaleComesFromMovingGrains) {
    ParticleTable t{{0, 0, 0.01, 9.0, 0, 0, 0, true},
                    {0, 0, 0.01, 1.0, 0, 0, 0, false},
                    {0, 0, 0.01, 2.0, 0, 0, 0, false}};
    const SpeedScale s = speed_scale_of(t);
    EXPECT_DOUBLE_EQ(s.min_m_s, 1.0);
    EXPECT_DOUBLE_EQ(s.max_m_s, 2.0);
    const SpeedScale fixed = speed_scale_of(t, {0.0, 5.0});
    EXPECT_DOUBLE_EQ(fixed.max_m_s, 5.0);
}

TEST(PipeSnapshot, OneSpeedRangeOverManyTables) {
    ParticleTable a{{0, 0, 0.01, 9.0, 0, 0, 0, true}, {0, 0, 0.01, 0.0, 0, 0, 0, false}};
    ParticleTable b{{0, 0, 0.01, 1.5, 0, 0, 0, false}, {0, 0, 0.01, -0.2, 0, 0, 0, false}};
    SpeedScale r = widen_speed_range({}, a);
    EXPECT_DOUBLE_EQ(r.min_m_s, 0.0);
    EXPECT_DOUBLE_EQ(r.max_m_s, 0.0);
    r = widen_speed_range(r, b);
    EXPECT_DOUBLE_EQ(r.min_m_s, -0.2);
    EXPECT_DOUBLE_EQ(r.max_m_s, 1.5);
    // The frame at rest on the run's scale: its grains get the slow end's colour.
    const SpeedScale s = speed_scale_from_range(r);
    EXPECT_DOUBLE_EQ(s.min_m_s, -0.2);
    EXPECT_DOUBLE_EQ(s.max_m_s, 1.5);
    EXPECT_DOUBLE_EQ(speed_scale_from_range(widen_speed_range({}, a)).max_m_s, 0.05);  // padded
}

TEST(PipeSnapshot, SlowGrainsColourBarHasNoFloatingMultiplier) {
    const auto dir = test::scratch_dir("snapshot-slow");
    ParticleTable t;
    for (int i = 0; i < 300; ++i)
        t.push_back({0.01 + 0.022 * i, 0.025, 0.01, 0.001 * (i % 7) - 0.003, 0, 0, 0, false});
    SnapshotOptions o;
    o.png_pixels_per_point = 1.0;
    render_pipe_snapshot(t, 0, {6.66, 0.05}, dir / "slow.png", o);
    PngProbe png(dir / "slow.png");
    // Above the colour bar (x 812 .. 826, from y 56), right of the centred title.
    EXPECT_EQ(
        png.count_where(805, 28, 895, 54, [](const test::Pixel& p) { return p.grey() < 150; }), 0);
}

}  // namespace
}  // namespace granpipe::render
