// `granpipe analyze DIR`: measures the paper's claims on one run directory and writes
// DIR/analysis.json. Sections (docs/analysis.md, "analysis.json"): transition, regime,
// plugs, distances, spatial_spectrum, time_spectrum, velocity_profile. A section that
// lacks data (too short a run, too few plugs for a power-law fit) says so in place,
// {"available": false, "reason": "..."}, instead of failing the whole analysis.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "run/analysis_json.hpp"

namespace granpipe {

struct AnalysisOptions {
    /// Plug criterion: a density bin is dense if phi >= plug_threshold; 0 (default):
    /// dense_fraction times the densest packing the channel allows
    /// (analysis::dense_packing_fraction; 0.725 in the default pipe).
    double plug_threshold = 0.0;
    double dense_fraction = 0.95;
    /// Plugs shorter than this many grain diameters are not plugs.
    double min_plug_diameters = 3.0;
    /// Claim 6 (plug distances) is also assessed with these dense fractions, each with
    /// scan_bootstrap bootstrap replicates (at most n_bootstrap).
    std::vector<double> scan_dense_fractions{0.9, 0.925, 0.95, 0.975};
    std::size_t scan_bootstrap = 200;
    /// The spectral slope is fitted below the grain passage frequency v / 2<r> divided by
    /// this: the bump the passing grains make starts near half of it.
    double passage_margin = 2.5;
    /// Bootstrap replicates of the power-law goodness of fit (CSN 4.1).
    std::size_t n_bootstrap = 1000;
    std::uint64_t bootstrap_seed = 20090661;
    /// Smallest tail of the power-law fit (CSN: the MLE is good above ~50 points).
    std::size_t min_tail = 50;
    /// Decorrelation: distance samples are taken every `lag` density samples, `lag` the
    /// first lag where the bin-averaged autocorrelation of phi drops below this.
    double decorrelation_level = 0.36787944117144233;  // 1/e
    /// Keep the raw distance values in analysis.json (the ensemble pools them).
    bool keep_distance_values = true;
};

/// Analyses the run in `dir` (see the header comment). Throws InputError only if `dir` is
/// not a run directory or its energy history is unreadable.
AnalysisReport analyze_run_directory(const std::filesystem::path& dir,
                                     const AnalysisOptions& options = {});

/// analyze_run_directory, then DIR/analysis.json written atomically; returns the report.
AnalysisReport write_run_analysis(const std::filesystem::path& dir,
                                  const AnalysisOptions& options = {});

}  // namespace granpipe
