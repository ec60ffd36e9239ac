// The extension picks the format, the file starts with that format's magic bytes,
// and no temporary file is left behind.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "png_probe.hpp"
#include "render/canvas.hpp"
#include "render/density_profile_plot.hpp"
#include "render/spacetime_diagram.hpp"

namespace granpipe::render {
namespace {

DensitySeries small_field() {
    DensitySeries f;
    f.bin_width_m = 0.1;
    f.step = {0, 1000};
    f.phi = {std::vector<double>(10, 0.3), std::vector<double>(10, 0.6)};
    f.x_com_m = {0.5, 0.6};
    return f;
}

TEST(OutputFormat, ExtensionSelectsFormat) {
    EXPECT_EQ(image_format_for("a/b.png"), ImageFormat::png);
    EXPECT_EQ(image_format_for("a/b"), ImageFormat::png);
    EXPECT_EQ(image_format_for("a/b.SVG"), ImageFormat::svg);
    EXPECT_EQ(image_format_for("b.pdf"), ImageFormat::pdf);
    EXPECT_THROW(image_format_for("b.jpg"), InputError);
}

TEST(OutputFormat, FilesStartWithTheirMagicBytes) {
    const auto dir = test::scratch_dir("magic");
    render_spacetime_lab(small_field(), dir / "st.png");
    render_spacetime_lab(small_field(), dir / "st.svg");
    render_density_profile(small_field(), 1, dir / "profile.pdf");
    EXPECT_EQ(test::first_bytes(dir / "st.png", 8), std::string("\x89PNG\r\n\x1a\n", 8));
    const std::string svg = test::first_bytes(dir / "st.svg", 200);
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_EQ(test::first_bytes(dir / "profile.pdf", 5), "%PDF-");
    // Only the three figures: temporary names were renamed away.
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
    EXPECT_EQ(files, 3);
}

TEST(OutputFormat, FailedFigureLeavesNoFile) {
    const auto dir = test::scratch_dir("failed");
    EXPECT_THROW(render_density_profile(small_field(), 7, dir / "p.png"), std::out_of_range);
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace granpipe::render
