#include "run/ensemble_json.hpp"

#include <fmt/format.h>

#include <cmath>

#include "analysis/json_record.hpp"
#include "core/error.hpp"
#include "run/result_file.hpp"
#include "run/run_files.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

constexpr const char* kDominantSeeds = "dominant_wavelength_seeds";

}  // namespace

SeedValue SeedValue::measured(double v) {
    return std::isfinite(v) ? SeedValue{v, false} : none();
}

SeedValue SeedValue::count(std::int64_t v) {
    return {static_cast<double>(v), true};
}

void to_json(nlohmann::json& j, const SeedValue& v) {
    if (!v.value)
        j = nullptr;
    else if (v.integral)
        j = static_cast<std::int64_t>(*v.value);
    else
        j = *v.value;
}

void from_json(const nlohmann::json& j, SeedValue& v) {
    if (j.is_null()) {
        v = SeedValue::none();
    } else if (j.is_number_integer()) {
        v = SeedValue::count(j.get<std::int64_t>());
    } else {
        double x = 0.0;
        json_record::read(j, x);
        v = SeedValue::measured(x);
    }
}

GRANPIPE_JSON_FIELDS(ObservableSummary, n, mean, stddev, standard_error)
GRANPIPE_JSON_FIELDS(DominantSeeds, dominant, of)
GRANPIPE_JSON_FIELDS(PowerSpectrum, frequency_hz, power)
GRANPIPE_JSON_FIELDS(PooledSpectrum, seeds, psd, slope, vs_four_thirds)
GRANPIPE_JSON_FIELDS(PooledResults, distances, time_spectrum)
GRANPIPE_JSON_FIELDS(EnsembleResult, n_seeds, seeds, scenario, steps, radius_distribution, per_seed,
                     summary, pooled, directory, granpipe_version, config)

// One object: the observables by name, beside the count of seeds with a dominant wavelength.
void to_json(nlohmann::json& j, const EnsembleSummaries& s) {
    j = s.observables;
    json_record::put(j, kDominantSeeds, s.dominant_wavelength_seeds);
}

void from_json(const nlohmann::json& j, EnsembleSummaries& s) {
    json_record::get(j, kDominantSeeds, s.dominant_wavelength_seeds);
    s.observables.clear();
    for (const auto& [name, summary] : j.items()) {
        if (name == kDominantSeeds) continue;
        try {
            json_record::read(summary, s.observables[name]);
        } catch (const JsonKeyError& e) {
            throw e.within(name);
        }
    }
}

namespace {

/// Why a directory has no ensemble.json, from what it holds.
std::string missing_ensemble_reason(const fs::path& dir) {
    if (!fs::is_directory(dir)) return "no such file or directory";
    std::size_t seeds = 0, analysed = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (!entry.is_directory() || !entry.path().filename().string().starts_with("seed-"))
            continue;
        ++seeds;
        if (fs::exists(entry.path() / run_files::kAnalysis)) ++analysed;
    }
    if (seeds > 0)
        return fmt::format(
            "it holds {} seed-<S>/ run directories, {} of them analysed: an ensemble writes "
            "{} only when every seed has run, so this one was stopped before the end (run it "
            "again)",
            seeds, analysed, kEnsembleFile);
    if (fs::exists(dir / run_files::kConfig))
        return "it is a run directory, not an ensemble (granpipe ensemble makes one)";
    return "and no seed-<S>/ run directories: not an ensemble directory";
}

}  // namespace

EnsembleResult read_ensemble(const fs::path& dir) {
    const fs::path file = fs::is_directory(dir) ? dir / kEnsembleFile : dir;
    if (!fs::exists(file))
        throw InputError(fmt::format("{}: no {}; {}", dir.string(), kEnsembleFile,
                                     missing_ensemble_reason(dir)));
    return read_result_file<EnsembleResult>(file);
}

std::string seed_directory_name(std::uint64_t seed) {
    return fmt::format("seed-{:04d}", seed);
}

}  // namespace granpipe
