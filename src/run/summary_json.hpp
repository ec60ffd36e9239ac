// summary.json as a struct: how a run ended (README, "Outputs"). The run driver writes it
// last, so a run directory without it holds an interrupted or a running run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "run/provenance.hpp"

namespace granpipe {

struct RunSummary {
    std::string granpipe_version;
    std::string run_id;  ///< as in run.json
    std::string status;  ///< "complete" or "blew_up"
    std::string scenario;
    std::uint64_t seed = 0;
    std::int64_t steps = 0;  ///< the last step run (of a healthy state, if it blew up)
    std::int64_t planned_steps = 0;
    std::int64_t started_from_step = 0;  ///< 0, or the checkpoint's step of a resume
    double time_s = 0.0;
    std::size_t grains = 0;
    std::size_t wall_grains = 0;
    std::string integrator;  ///< "gear" or "verlet"
    double dt_s = 0.0;
    double wall_time_s = 0.0;  ///< spent stepping
    double steps_per_s = 0.0;
    double grain_steps_per_s = 0.0;
    std::int64_t neighbor_rebuilds = 0;
    double total_grain_mass_kg = 0.0;
    std::optional<std::string> blow_up;   ///< the message, when it blew up
    std::optional<double> final_e_kin_J;  ///< the rest: when complete
    std::optional<double> final_e_rot_J;
    std::optional<std::string> analysis;  ///< "done", "skipped", "failed" or "interrupted"
    std::optional<std::string> figures;
    /// The build, command line, host, threads and times (run/provenance.hpp). Every run
    /// writes it; a summary.json written before granpipe recorded it has none, and reads.
    std::optional<RunProvenance> provenance;
};

void to_json(nlohmann::json& j, const RunProvenance& p);
void from_json(const nlohmann::json& j, RunProvenance& p);
void to_json(nlohmann::json& j, const RunSummary& s);
void from_json(const nlohmann::json& j, RunSummary& s);

/// DIR/summary.json; InputError naming the file and key when it is not one.
RunSummary read_run_summary(const std::filesystem::path& dir);

/// Writes DIR/summary.json atomically.
void write_run_summary(const std::filesystem::path& dir, const RunSummary& summary);

}  // namespace granpipe
