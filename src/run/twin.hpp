// `granpipe twin`: sensitivity to initial conditions (Poschel 1992: slightly different
// initial conditions give the same energy history but very different density waves).
// Two runs of one scenario are stepped in lock-step; the second starts with one grain
// moved by epsilon R along the pipe. Every `sample_every` steps the phase-space
// separation of the two states is recorded; at the end its exponential growth rate (a
// largest-Lyapunov estimate) is fitted, and the energy histories and density fields of
// the two runs (DIR/a, DIR/b, ordinary run directories) are compared.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "run/twin_json.hpp"
#include "scenario/config.hpp"

namespace granpipe {

struct TwinRequest {
    Config config;                    ///< resolved and validated
    std::filesystem::path directory;  ///< created: a/, b/, separation.csv, twin.json, figures/
    double epsilon = 1e-9;            ///< displacement of the perturbed grain, in units of R
    std::size_t grain = 0;            ///< id (input order) of the perturbed grain
    std::int64_t sample_every = 10;   ///< steps between separation samples
    double fit_t_lo_s = 0.0;          ///< explicit fit range if fit_t_hi_s > fit_t_lo_s
    double fit_t_hi_s = 0.0;
    bool analysis = true;  ///< analyse a/ and b/ (analysis.json each)
    bool figures = true;
    bool quiet = false;
};

/// Runs the twins and writes DIR/twin.json (returned) and DIR/separation.csv. Each twin is
/// a run of the run driver (run/run_in_progress.hpp) in DIR/a, DIR/b, the two stepped side
/// by side. The phase-space separation is
/// d = sqrt(sum_i |dr_i|^2/R^2 + |dv_i|^2/(g R) + R^2 domega_i^2/(g R)), dimensionless,
/// d(0) = epsilon (minimal image along the periodic axis). Returns nothing when a stop
/// signal (SIGINT, SIGTERM: 128 + pending_stop_signal()) ended the twins before their last
/// step: each directory is then a resumable run, and there is no twin.json.
std::optional<TwinResult> run_twin(const TwinRequest& request);

}  // namespace granpipe
