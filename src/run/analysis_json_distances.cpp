#include "run/analysis_json_distances.hpp"

#include "analysis/json_record.hpp"

namespace granpipe {

namespace {

template <typename J, typename R, typename Field>
void scan_row_fields(J& j, R& r, Field field) {
    field(j, "dense_fraction", r.dense_fraction);
    field(j, "threshold", r.threshold);
    field(j, "plugs_per_sample", r.plugs_per_sample);
    field(j, "n", r.n);
}

}  // namespace

GRANPIPE_JSON_FIELDS(DistanceSet, n, pipe_length_m, values_m, log_histogram, fit)
GRANPIPE_JSON_FIELDS(DistanceDecorrelation, method, lag_samples, lag_steps, reached)
GRANPIPE_JSON_FIELDS(ScanFit, verdict, alpha, xmin_m, n_tail, tail_decades, bootstrap_p,
                     vs_exponential, vs_lognormal)
GRANPIPE_JSON_FIELDS(ThresholdScan, bootstrap, rows)
GRANPIPE_JSON_FIELDS_EXTENDING(DistancesSection, DistanceSet, decorrelation, samples_used,
                               threshold, summary_m, threshold_scan)

void to_json(nlohmann::json& j, const ScanRow& r) {
    j = r.fit;
    scan_row_fields(j, r, json_record::Put{});
}

void from_json(const nlohmann::json& j, ScanRow& r) {
    json_record::read(j, r.fit);
    scan_row_fields(j, r, json_record::Get{});
}

}  // namespace granpipe
