// compare.json as a struct: two ensembles compared observable by observable, and what
// differs between their scenarios, seeds and versions (docs/analysis.md, section 11).
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/ensemble.hpp"

namespace granpipe {

/// One test: Welch's t on the per-seed values of an observable (with both means), or the
/// two-sample KS test on the pooled distances (with both counts).
struct ObservableTest : analysis::TwoSampleTest {
    std::string test;  ///< "welch_t" or "ks_two_sample"
    std::optional<double> mean_a;
    std::optional<double> mean_b;
    std::optional<std::size_t> n_a;
    std::optional<std::size_t> n_b;
    bool different_bonferroni = false;  ///< p below the family's level over the tests made
};

/// What compare.json says of one side.
struct ComparedSide {
    std::string scenario;
    std::size_t n_seeds = 0;
    std::string directory;
    std::string granpipe_version;
};

struct SeedDifference {
    std::vector<std::uint64_t> a;
    std::vector<std::uint64_t> b;
    std::vector<std::uint64_t> shared;
    bool same = false;
};

struct VersionDifference {
    std::string a;
    std::string b;
    bool same = false;
};

struct EnsembleDifferences {
    /// The scenario keys whose values differ, "key" -> {"a": value, "b": value}; null when
    /// a side's ensemble.json records no config (config_not_recorded_by says which).
    nlohmann::json config;
    std::optional<std::vector<std::string>> config_not_recorded_by;
    SeedDifference seeds;
    VersionDifference granpipe_version;
    std::vector<std::string> measured;  ///< = differing
};

struct ComparisonResult {
    std::string granpipe_version;
    ComparedSide a;
    ComparedSide b;
    EnsembleDifferences differences;
    std::map<std::string, ObservableTest> tests;
    std::size_t n_tests = 0;
    double family_significance = 0.0;
    double per_test_significance = 0.0;
    std::vector<std::string> differing;  ///< the observables that differ significantly
    bool different = false;
    std::string method;
    int exit_status = 0;  ///< granpipe compare's: 0 alike, 1 different
};

void to_json(nlohmann::json& j, const ObservableTest& t);
void from_json(const nlohmann::json& j, ObservableTest& t);
void to_json(nlohmann::json& j, const ComparedSide& s);
void from_json(const nlohmann::json& j, ComparedSide& s);
void to_json(nlohmann::json& j, const SeedDifference& d);
void from_json(const nlohmann::json& j, SeedDifference& d);
void to_json(nlohmann::json& j, const VersionDifference& d);
void from_json(const nlohmann::json& j, VersionDifference& d);
void to_json(nlohmann::json& j, const EnsembleDifferences& d);
void from_json(const nlohmann::json& j, EnsembleDifferences& d);
void to_json(nlohmann::json& j, const ComparisonResult& r);
void from_json(const nlohmann::json& j, ComparisonResult& r);

}  // namespace granpipe
