// analysis.json "spatial_spectrum" (the wavelength of the density waves) and
// "time_spectrum" (the grain count in fixed windows against frequency, with its slope).
// docs/analysis.md, section 8.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "analysis/spatial_spectrum.hpp"
#include "analysis/spectrum.hpp"
#include "run/result_section.hpp"

namespace granpipe {

struct SpatialSection : analysis::SpatialSpectrum {
    double effective_samples = 0.0;  ///< decorrelated profiles in the peak test
    std::string test;                ///< the peak test in words
};

/// The slope fitted on the straight part of a spectrum in time, with its range's criterion.
struct SlopeFit : analysis::SpectralSlope {
    std::string criterion;
};

struct TimeSpectrumSection {
    double window_length_m = 0.0;
    std::size_t windows = 0;
    std::size_t samples = 0;  ///< window samples in the plug regime
    double dt_s = 0.0;        ///< between samples
    std::int64_t first_step = 0;
    analysis::Psd psd;  ///< averaged over the windows
    analysis::LocalSlopes local_slope;
    double com_velocity_m_s = 0.0;
    double grain_passage_hz = 0.0;  ///< v / 2<r>
    double f_top_hz = 0.0;          ///< the top of the fit range
    Section<SlopeFit> slope;
    std::optional<analysis::FourThirdsTest> vs_four_thirds;  ///< given a slope
};

void to_json(nlohmann::json& j, const SpatialSection& s);
void from_json(const nlohmann::json& j, SpatialSection& s);
void to_json(nlohmann::json& j, const SlopeFit& s);
void from_json(const nlohmann::json& j, SlopeFit& s);
void to_json(nlohmann::json& j, const TimeSpectrumSection& s);
void from_json(const nlohmann::json& j, TimeSpectrumSection& s);

}  // namespace granpipe
