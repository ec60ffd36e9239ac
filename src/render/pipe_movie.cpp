#include "render/pipe_movie.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/error.hpp"
#include "render/internal_temp_output.hpp"

extern char** environ;

namespace granpipe::render {

namespace {

/// The executable for `program`: itself if it contains '/', else the first match in PATH.
std::filesystem::path find_program(const std::string& program) {
    if (program.find('/') != std::string::npos) {
        if (::access(program.c_str(), X_OK) == 0) return program;
        return {};
    }
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const std::filesystem::path candidate =
            std::filesystem::path(dir.empty() ? "." : dir) / program;
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return {};
}

/// Runs argv[0] with stdout and stderr sent to `log`; returns the exit status.
int run(const std::vector<std::string>& args, const std::filesystem::path& log) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    pid_t pid = 0;
    const int err = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (err != 0)
        throw std::runtime_error(fmt::format("cannot start {}: {}", args[0], std::strerror(err)));
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) throw std::runtime_error(fmt::format("waiting for {} failed", args[0]));
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A scratch directory removed with everything in it on scope exit.
struct ScratchDir {
    std::filesystem::path path;
    ScratchDir() {
        std::string templ =
            (std::filesystem::temp_directory_path() / "granpipe-movie-XXXXXX").string();
        if (::mkdtemp(templ.data()) == nullptr)
            throw std::runtime_error("cannot create a scratch directory");
        path = templ;
    }
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
};

}  // namespace

std::filesystem::path require_ffmpeg(const std::string& program) {
    const std::filesystem::path ffmpeg = find_program(program);
    if (ffmpeg.empty()) {
        throw EnvironmentError(
            fmt::format("{} not found (apt-get install ffmpeg): it encodes the "
                        "movie of the snapshots",
                        program));
    }
    return ffmpeg;
}

void render_pipe_movie(std::span<const MovieFrame> frames, const PipeGeometry& pipe,
                       const std::filesystem::path& mp4_path, const MovieOptions& options) {
    if (frames.empty()) throw std::invalid_argument("movie: no frames");
    const std::filesystem::path ffmpeg = require_ffmpeg(options.ffmpeg_program);

    // One colour scale for the whole movie, so a colour means the same speed in every frame.
    SnapshotOptions snapshot = options.snapshot;
    if (std::isnan(snapshot.speed.min_m_s) || std::isnan(snapshot.speed.max_m_s)) {
        SpeedScale moving;
        for (const MovieFrame& f : frames) moving = widen_speed_range(moving, f.particles);
        snapshot.speed = speed_scale_from_range(moving, snapshot.speed);
    }

    ScratchDir scratch;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        snapshot.time_s = frames[i].time_s;
        render_pipe_snapshot(frames[i].particles, frames[i].step, pipe,
                             scratch.path / fmt::format("frame_{:06d}.png", i), snapshot);
    }

    const std::filesystem::path log = scratch.path / "ffmpeg.log";
    run({ffmpeg.string(), "-hide_banner", "-encoders"}, log);
    const bool have_x264 = read_text(log).find("libx264") != std::string::npos;

    internal::TempOutput out(mp4_path);
    std::vector<std::string> args{ffmpeg.string(), "-hide_banner", "-loglevel", "error", "-y",
                                  "-framerate", fmt::format("{:g}", options.frames_per_second),
                                  "-i", (scratch.path / "frame_%06d.png").string(),
                                  // H.264 in yuv420p needs even dimensions.
                                  "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white", "-pix_fmt",
                                  "yuv420p"};
    if (have_x264) {
        args.insert(args.end(), {"-c:v", "libx264", "-crf", "20", "-preset", "medium"});
    } else {
        args.insert(args.end(), {"-c:v", "mpeg4", "-q:v", "3"});
    }
    args.insert(args.end(), {"-movflags", "+faststart", out.temp_path().string()});
    const int status = run(args, log);
    if (status != 0) {
        throw EnvironmentError(fmt::format("movie {}: ffmpeg failed with status {}: {}",
                                           mp4_path.string(), status, read_text(log)));
    }
    out.commit();
}

}  // namespace granpipe::render
