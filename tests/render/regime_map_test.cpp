// The regime map: each cell in its regime's colour, paler the smaller its margin; bad
// maps refused.
#include "render/regime_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "png_probe.hpp"

namespace granpipe::render {
namespace {

using test::Pixel;
using test::PngProbe;

RegimeMap two_cells() {
    RegimeMap m;
    m.x_label = std::string("contact.mu");
    m.columns = {"0", "1"};
    m.rows = {""};
    m.regimes = {"free_fall", "density_waves"};
    m.cells = {{0, 0, 1, 1.0}, {1, 0, 0, 0.0}};  // waves far from, free fall on a threshold
    m.png_pixels_per_point = 1.0;
    return m;
}

TEST(RegimeMap, CellsTakeTheirRegimesColourPalerNearAThreshold) {
    const auto dir = test::scratch_dir("regime-map");
    const auto file = dir / "map.png";
    render_regime_map(two_cells(), file);
    PngProbe png(file);
    ASSERT_EQ(png.width(), 720);
    ASSERT_EQ(png.height(), 480);
    // At 1 pixel per point the map spans x 90 .. 526 and y 40 .. 420: two columns, one row.
    const Pixel waves = png.at(204, 100);
    EXPECT_GT(waves.r, waves.g + 100) << waves.r << " " << waves.g << " " << waves.b;
    EXPECT_LT(waves.grey(), 140.0);  // the full red: margin 1
    const Pixel fall = png.at(432, 100);
    EXPECT_GT(fall.b, fall.r + 20) << fall.r << " " << fall.g << " " << fall.b;
    EXPECT_GT(fall.grey(), 180.0);  // pale blue: margin 0
    std::filesystem::remove_all(dir);
}

TEST(RegimeMap, RefusesMapsItCannotDraw) {
    const auto dir = test::scratch_dir("regime-map-bad");
    RegimeMap m = two_cells();
    m.cells.push_back({2, 0, 0, 1.0});
    EXPECT_THROW(render_regime_map(m, dir / "a.png"), std::invalid_argument);
    m = two_cells();
    m.cells.clear();
    EXPECT_THROW(render_regime_map(m, dir / "b.png"), std::invalid_argument);
    m = two_cells();
    m.regimes.assign(7, "r");
    EXPECT_THROW(render_regime_map(m, dir / "c.png"), std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(dir / "a.png"));
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace granpipe::render
