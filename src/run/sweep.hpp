// `granpipe sweep`: a grid of config keys times seeds, every member an ordinary run
// directory inside the sweep's directory (docs/sweeps.md). The directory holds the
// sweep's definition (sweep.toml: the base scenario and the grid, written first and
// atomically), so that the same command run again finishes only what is missing, resumes
// interrupted members from their checkpoints, and a different sweep into it is refused.
// Members run in threads of this process (`jobs` at a time, each with its share of the
// OpenMP threads: a member's bits do not depend on its thread count) and, under MPI, on
// the ranks (run/sweep_ranks.hpp): member i belongs to rank i mod K. The tables
// (sweep.csv, sweep.json: run/sweep_collect.hpp) are made from the member directories.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "run/analysis_report.hpp"
#include "scenario/config.hpp"
#include "scenario/sweep_grid.hpp"

namespace granpipe {

struct SweepMember {
    std::size_t point = 0;  ///< the grid point
    std::uint64_t seed = 0;
    std::string name;  ///< its directory inside the sweep's
    Config config;     ///< validated
};

/// A sweep ready to run: its members (point-major, seeds inner) and what the tables name.
struct SweepPlan {
    std::filesystem::path directory;
    std::string definition;                              ///< the text of DIR/sweep.toml
    std::vector<std::string> keys;                       ///< the varied keys, in axis order
    std::vector<std::vector<std::string>> point_values;  ///< [point][axis]
    std::vector<SweepMember> members;
    SweepSettings settings;
};

/// A member's directory name: the grid point's label (scenario/sweep_grid.hpp) and
/// ",seed=S", or "seed=S" without axes; "point-P,seed=S" when the label is longer than
/// kLongestMemberLabel characters.
inline constexpr std::size_t kLongestMemberLabel = 200;
std::string sweep_member_name(const std::string& label, std::size_t point, std::uint64_t seed);

/// The plan of the sweep of `grid` over `base` into `dir`: every member's Config made and
/// validated (scenario/sweep_grid.hpp), all of them before any runs, with its name, and
/// the definition's text. Throws InputError naming the --vary argument or file line of a
/// value that is refused, or the seeds out of range.
SweepPlan make_sweep_plan(const std::filesystem::path& dir, const Config& base,
                          const SweepGrid& grid, const SweepSettings& settings);

/// The file of the sweep's definition in its directory.
inline constexpr const char* kSweepDefinitionFile = "sweep.toml";

/// Makes `dir` the directory of this sweep: creates it and writes sweep.toml when it does
/// not exist or is empty; accepts it when its sweep.toml holds `definition` exactly.
/// Throws InputError (nothing written) when it holds a different sweep (naming the first
/// line that differs) or is a non-empty directory of something else. Also refuses two
/// members with the same directory name.
void claim_sweep_directory(const SweepPlan& plan);

struct SweepOptions {
    std::size_t jobs = 1;  ///< members at a time in this process
    bool quiet = false;    ///< no progress line
    AnalysisOptions analysis;
    int rank = 0;   ///< this process's rank ...
    int ranks = 1;  ///< ... of these (MPI); member i is rank (i mod ranks)'s
};

struct SweepProgress {
    std::size_t mine = 0;         ///< members of this rank
    std::size_t done_before = 0;  ///< of them, already complete when the sweep started
    std::size_t ran = 0;          ///< run from the start
    std::size_t resumed = 0;      ///< continued from a checkpoint
    std::size_t analysed = 0;     ///< complete runs whose analysis was missing, analysed
    int exit_code = 0;            ///< 0, or 128 + signal when a stop signal interrupted it
};

/// Runs this rank's members that are not complete (claim_sweep_directory first). A stop
/// signal (SIGINT, SIGTERM: run/signals.hpp) ends the running members resumably, starts
/// no more, and returns 128 + signal. A member that blows up is complete (its
/// summary.json says so). Throws InputError or EnvironmentError naming the member when
/// one fails otherwise (after the others running have finished).
SweepProgress run_sweep_members(const SweepPlan& plan, const SweepOptions& options);

/// Whether the member's directory holds a complete, analysed run (or one that blew up).
bool sweep_member_complete(const std::filesystem::path& member_dir);

}  // namespace granpipe
