// The figures of a run, drawn from its directory into DIR/figures/: the energy history
// (the paper's Fig. 5), the space-time density diagram in the lab and the co-moving
// frame (Fig. 4), folded snapshots of the pipe and an enlargement (Fig. 3), the final
// density profile, and on request a movie from the snapshots.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace granpipe {

struct FigureRequest {
    std::string format = "png";                   ///< "png", "svg" or "pdf"
    bool movie = false;                           ///< also figures/flow.mp4 from snapshots/
    std::optional<std::int64_t> transition_step;  ///< marked on the energy plot
};

/// Draws every figure the run's data allow; returns the files written.
std::vector<std::filesystem::path> make_figures(const std::filesystem::path& run_dir,
                                                const FigureRequest& request);

}  // namespace granpipe
