// A run's figures/ directory replaced as a whole: a new set of figures is drawn into a
// hidden directory beside it and swapped into place only when every figure is drawn, so
// a failed plot leaves the previous figures as they were (and no empty directory), and a
// figure granpipe drew before but not now (a snapshot gone after a resume, an analysis
// figure without an analysis) does not survive as if it were current; the caller names
// the old ones that are (run/figures.cpp). The names of the figures granpipe drew are
// kept in figures/.granpipe-figures; any other file a user put into figures/ is carried
// over into the new set. Hidden directories a killed plot left are removed by the next.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace granpipe {

class FigureDirectory {
  public:
    /// Creates the hidden directory run_dir/.figures-new-PID (removed again unless
    /// commit() succeeds). Throws EnvironmentError when it cannot be created.
    explicit FigureDirectory(const std::filesystem::path& run_dir);
    FigureDirectory(const FigureDirectory&) = delete;
    FigureDirectory& operator=(const FigureDirectory&) = delete;
    ~FigureDirectory();

    /// Where to draw: the hidden directory.
    const std::filesystem::path& staging() const { return staging_; }
    /// run_dir/figures.
    const std::filesystem::path& final_dir() const { return final_; }
    /// The names of the figures granpipe drew into the current figures/ (its manifest).
    std::vector<std::string> previous_figures() const;

    /// Puts the drawn set in place of figures/. `drawn` are files in staging(); `keep`
    /// names figures of the old set that are still current (drawn in another format, or
    /// a movie, from the same data) and move across. Returns the files of the new set
    /// under final_dir().
    std::vector<std::filesystem::path> commit(const std::vector<std::filesystem::path>& drawn,
                                              const std::vector<std::string>& keep = {});

    /// The name of the list of figures granpipe drew, inside figures/.
    static constexpr const char* kManifest = ".granpipe-figures";

  private:
    std::filesystem::path final_;
    std::filesystem::path staging_;
    bool committed_ = false;
};

}  // namespace granpipe
