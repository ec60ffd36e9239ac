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

/// What the plug criterion needs of a run: its free width and its grains' radii (read
/// from final.csv once, or the scenario's distribution).
struct PlugChannel {
    double free_width_m = 0.0;
    RadiusMoments radius;
};
PlugChannel plug_channel(const RunData& run);

/// The densest area fraction the run's channel allows (two touching lanes by default).
double dense_packing_phi(const PlugChannel& channel);

/// The plugs of `regime` (the density samples of the plug regime) by the criterion of
/// `options`; `all`: every sample, whose first must show none. InputError with fewer than
/// two samples.
PlugsSection plugs_section(const PlugChannel& channel, const DensitySeries& all,
                           const DensitySeries& regime, const AnalysisOptions& options);

/// Neighbour distances of the plugs of every `lag_samples`-th sample of `regime` (the lag
/// at which the density field decorrelates; `decorrelated`: whether it did within the
/// record), their CSN power-law assessment and the scan over other plug criteria.
DistancesSection distances_section(const PlugChannel& channel, const DensitySeries& regime,
                                   std::size_t lag_samples, bool decorrelated,
                                   const AnalysisOptions& options);

}  // namespace granpipe
