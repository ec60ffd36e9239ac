// Internal to render/: write a file under a temporary name in the same directory and
// rename it into place when complete, so a reader never sees half a figure.
// (To be replaced by the shared io AtomicFile.)
#pragma once

#include <filesystem>

namespace granpipe::render::internal {

class TempOutput {
  public:
    /// Chooses a hidden temporary name next to final_path that keeps its extension
    /// (tools such as ffmpeg pick the container from it).
    explicit TempOutput(std::filesystem::path final_path);
    TempOutput(const TempOutput&) = delete;
    TempOutput& operator=(const TempOutput&) = delete;
    /// Removes the temporary file unless commit() succeeded.
    ~TempOutput();

    const std::filesystem::path& temp_path() const { return temp_path_; }
    const std::filesystem::path& final_path() const { return final_path_; }

    /// Renames the temporary file onto the final path; throws std::runtime_error if
    /// the temporary file is missing or the rename fails.
    void commit();

  private:
    std::filesystem::path final_path_;
    std::filesystem::path temp_path_;
    bool committed_ = false;
};

}  // namespace granpipe::render::internal
