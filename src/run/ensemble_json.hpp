// ensemble.json as a struct: the seeds of one scenario, each observable per seed and
// summarised across them, the distances and time spectra pooled over the seeds, and the
// scenario's every key (docs/analysis.md, section 11).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/spectrum.hpp"
#include "run/analysis_json_distances.hpp"
#include "run/result_section.hpp"

namespace granpipe {

/// One observable across the seeds that have it: with two or more, ensemble_summary
/// (SE = std / sqrt(n): the seeds are independent); with one, its value; with none, a
/// mean of NaN (null in the file).
struct ObservableSummary {
    std::size_t n = 0;
    double mean = 0.0;
    std::optional<double> stddev;
    std::optional<double> standard_error;
};

/// How many of the seeds with a spatial spectrum show a dominant wavelength.
struct DominantSeeds {
    std::size_t dominant = 0;
    std::size_t of = 0;
};

/// "summary": one entry per observable, and the seeds with a dominant wavelength.
struct EnsembleSummaries {
    std::map<std::string, ObservableSummary> observables;
    DominantSeeds dominant_wavelength_seeds;
};

/// A power spectrum as frequencies (Hz) and ordinates.
struct PowerSpectrum {
    std::vector<double> frequency_hz;
    std::vector<double> power;
};

/// The seeds' spectra in time averaged ordinate by ordinate, and fitted again.
struct PooledSpectrum {
    std::size_t seeds = 0;
    PowerSpectrum psd;
    Section<analysis::SpectralSlope> slope;
    std::optional<analysis::FourThirdsTest> vs_four_thirds;  ///< given a slope
};

struct PooledResults {
    DistanceSet distances;
    Section<PooledSpectrum> time_spectrum;
};

/// A seed's value of an observable: a step or a count (an integer in the file), a
/// measured number, or none (null in the file) where the seed lacks it.
struct SeedValue {
    std::optional<double> value;  ///< finite when present
    bool integral = false;

    static SeedValue measured(double v);
    static SeedValue count(std::int64_t v);
    static SeedValue none() { return {}; }
};

/// Per seed, in the order of `seeds`, the value of each observable.
using PerSeedValues = std::map<std::string, std::vector<SeedValue>>;

struct EnsembleResult {
    std::size_t n_seeds = 0;
    std::vector<std::uint64_t> seeds;
    std::string scenario;
    std::int64_t steps = 0;
    std::string radius_distribution;
    PerSeedValues per_seed;
    EnsembleSummaries summary;
    PooledResults pooled;
    std::string directory;
    std::string granpipe_version;
    /// Every scenario key but scenario.seed ("table.key" -> value); absent in the
    /// ensemble.json of a granpipe that did not record it.
    std::optional<nlohmann::json> config;
};

void to_json(nlohmann::json& j, const SeedValue& v);
void from_json(const nlohmann::json& j, SeedValue& v);
void to_json(nlohmann::json& j, const ObservableSummary& s);
void from_json(const nlohmann::json& j, ObservableSummary& s);
void to_json(nlohmann::json& j, const DominantSeeds& d);
void from_json(const nlohmann::json& j, DominantSeeds& d);
void to_json(nlohmann::json& j, const EnsembleSummaries& s);
void from_json(const nlohmann::json& j, EnsembleSummaries& s);
void to_json(nlohmann::json& j, const PowerSpectrum& p);
void from_json(const nlohmann::json& j, PowerSpectrum& p);
void to_json(nlohmann::json& j, const PooledSpectrum& p);
void from_json(const nlohmann::json& j, PooledSpectrum& p);
void to_json(nlohmann::json& j, const PooledResults& p);
void from_json(const nlohmann::json& j, PooledResults& p);
void to_json(nlohmann::json& j, const EnsembleResult& e);
void from_json(const nlohmann::json& j, EnsembleResult& e);

/// The file name of an ensemble's result in its directory.
inline constexpr const char* kEnsembleFile = "ensemble.json";

/// The run directory of a seed in its ensemble's directory: "seed-0007".
std::string seed_directory_name(std::uint64_t seed);

/// DIR/ensemble.json, or the file itself; InputError naming the file and the key when it
/// is missing (saying what DIR holds instead), not JSON, or lacks a key.
EnsembleResult read_ensemble(const std::filesystem::path& dir_or_file);

}  // namespace granpipe
