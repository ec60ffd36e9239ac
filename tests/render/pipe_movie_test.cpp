// A movie of a few frames is an MP4 that ffmpeg wrote; a missing ffmpeg is a clear error.
#include "render/pipe_movie.hpp"

#include <gtest/gtest.h>

#include "png_probe.hpp"

namespace granpipe::render {
namespace {

std::vector<MovieFrame> frames(int n) {
    std::vector<MovieFrame> out;
    for (int k = 0; k < n; ++k) {
        MovieFrame f;
        f.step = 1000 * k;
        for (int i = 0; i < 20; ++i)
            f.particles.push_back(
                {0.03 * i + 0.01 * k, 0.025, 0.01, 0.1 * i, 0, 0, 0.2 * k, false});
        out.push_back(std::move(f));
    }
    return out;
}

TEST(PipeMovie, WritesAnMp4) {
    const auto dir = test::scratch_dir("movie");
    MovieOptions o;
    o.snapshot.width_pt = 400.0;
    render_pipe_movie(frames(3), {0.6, 0.05}, dir / "m.mp4", o);
    const std::string head = test::first_bytes(dir / "m.mp4", 12);
    ASSERT_EQ(head.size(), 12u);
    EXPECT_EQ(head.substr(4, 4), "ftyp");
    EXPECT_GT(std::filesystem::file_size(dir / "m.mp4"), 1000u);
}

TEST(PipeMovie, MissingFfmpegIsAClearError) {
    const auto dir = test::scratch_dir("movie-missing");
    MovieOptions o;
    o.ffmpeg_program = "granpipe-no-such-ffmpeg";
    try {
        render_pipe_movie(frames(1), {0.6, 0.05}, dir / "m.mp4", o);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("granpipe-no-such-ffmpeg"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
    }
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace granpipe::render
