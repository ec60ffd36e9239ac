#include "run/summary_json.hpp"

#include "analysis/json_record.hpp"
#include "run/result_file.hpp"
#include "run/run_files.hpp"

namespace granpipe {

GRANPIPE_JSON_FIELDS(RunProvenance, git_commit, git_dirty, build_type, compiler, command_line, host,
                     threads, started_utc, ended_utc)

GRANPIPE_JSON_FIELDS(RunSummary, granpipe_version, run_id, status, scenario, seed, steps,
                     planned_steps, started_from_step, time_s, grains, wall_grains, integrator,
                     dt_s, wall_time_s, steps_per_s, grain_steps_per_s, neighbor_rebuilds,
                     total_grain_mass_kg, blow_up, final_e_kin_J, final_e_rot_J, analysis, figures,
                     provenance)

RunSummary read_run_summary(const std::filesystem::path& dir) {
    return read_result_file<RunSummary>(dir / run_files::kSummary);
}

void write_run_summary(const std::filesystem::path& dir, const RunSummary& summary) {
    write_result_file(dir / run_files::kSummary, summary, 2);
}

}  // namespace granpipe
