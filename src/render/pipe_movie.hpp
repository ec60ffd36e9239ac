// A movie of the pipe: one folded snapshot (render_pipe_snapshot) per frame, written
// as PNG files into a scratch directory and encoded by the ffmpeg program into MP4
// (H.264 via libx264 when ffmpeg has it, else MPEG-4 part 2).
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <string>

#include "render/pipe_snapshot.hpp"
#include "state/particle_table.hpp"

namespace granpipe::render {

struct MovieFrame {
    ParticleTable particles;
    std::int64_t step = 0;
    double time_s = std::numeric_limits<double>::quiet_NaN();  ///< shown in the title if given
};

struct MovieOptions {
    double frames_per_second = 10.0;
    SnapshotOptions snapshot{
        .strip_length_m = 0.0, .speed = {}, .width_pt = 900.0, .png_pixels_per_point = 1.0};
    std::string ffmpeg_program = "ffmpeg";  ///< a name looked up in PATH, or a path
};

/// The ffmpeg executable `program` names (a name looked up in PATH, or a path); throws
/// granpipe::EnvironmentError "ffmpeg not found (apt-get install ffmpeg)" without it.
std::filesystem::path require_ffmpeg(const std::string& program = "ffmpeg");

/// Encodes `frames` into `mp4_path` (written under a temporary name, then renamed).
/// The colour scale for vx is fixed over the whole movie (from all frames unless
/// options.snapshot.speed sets it). Throws granpipe::EnvironmentError when ffmpeg is not
/// found (before drawing anything) or fails (with its exit status and output),
/// std::invalid_argument for no frames.
void render_pipe_movie(std::span<const MovieFrame> frames, const PipeGeometry& pipe,
                       const std::filesystem::path& mp4_path, const MovieOptions& options = {});

}  // namespace granpipe::render
