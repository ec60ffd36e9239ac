// The plug sections of analysis.json (docs/analysis.md): the plugs of the regime's density
// samples, found, measured and tracked (claims 3-5), and the distances between
// neighbouring plugs with their power-law assessment (claim 6), also under other plug
// criteria. run/analysis_report.cpp assembles them with the other sections.
#pragma once

#include <cstddef>

#include "observe/density_series.hpp"
#include "run/analysis_json.hpp"
#include "run/analysis_report.hpp"
#include "run/run_data.hpp"

namespace granpipe {

/// The densest area fraction the run's channel allows (two touching lanes by default).
double dense_packing_phi(const RunData& run);

/// The plugs of `regime` (the density samples of the plug regime) by the criterion of
/// `options`; `all`: every sample, whose first must show none. InputError with fewer than
/// two samples.
PlugsSection plugs_section(const RunData& run, const DensitySeries& all,
                           const DensitySeries& regime, const AnalysisOptions& options);

/// Neighbour distances of the plugs of every `lag_samples`-th sample of `regime` (the lag
/// at which the density field decorrelates; `decorrelated`: whether it did within the
/// record), their CSN power-law assessment and the scan over other plug criteria.
DistancesSection distances_section(const RunData& run, const DensitySeries& regime,
                                   std::size_t lag_samples, bool decorrelated,
                                   const AnalysisOptions& options);

}  // namespace granpipe
