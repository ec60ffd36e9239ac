#include "run/compare_json.hpp"

#include "analysis/json_record.hpp"

namespace granpipe {

GRANPIPE_JSON_FIELDS_EXTENDING(ObservableTest, analysis::TwoSampleTest, test, mean_a, mean_b, n_a,
                               n_b, different_bonferroni)
GRANPIPE_JSON_FIELDS(ComparedSide, scenario, n_seeds, directory, granpipe_version)
GRANPIPE_JSON_FIELDS(SeedDifference, a, b, shared, same)
GRANPIPE_JSON_FIELDS(VersionDifference, a, b, same)
GRANPIPE_JSON_FIELDS(EnsembleDifferences, config, config_not_recorded_by, seeds, granpipe_version,
                     measured)
GRANPIPE_JSON_FIELDS(ComparisonResult, granpipe_version, a, b, differences, tests, n_tests,
                     family_significance, per_test_significance, differing, different, method,
                     exit_status)

}  // namespace granpipe
