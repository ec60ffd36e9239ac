// analysis.json "plugs": the plug criterion, plugs per sample and their sizes, the plugs
// of the first and the last sample, the tracking, the velocities and the events.
// docs/analysis.md, section 8.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/pattern_velocity.hpp"
#include "analysis/plug_tracking.hpp"
#include "analysis/plugs.hpp"
#include "analysis/sample_summary.hpp"

namespace granpipe {

/// The plug criterion, with the densest packing it was derived from and in words.
struct PlugCriterion : analysis::PlugParams {
    double dense_packing_phi = 0.0;
    std::string text;
};

/// The plugs the criterion finds in the run's first sample (none in a homogeneous start).
struct FirstSamplePlugs {
    std::int64_t step = 0;
    std::size_t plugs = 0;
    double mean_phi = 0.0;
};

/// A plug of the last sample, with the velocity and id of the track it belongs to.
struct LastSamplePlug {
    double centre_m = 0.0;
    double length_m = 0.0;
    double grains = 0.0;
    double mean_phi = 0.0;
    std::optional<double> velocity_m_s;  ///< absent: no track ends at the last sample
    std::optional<std::size_t> track_id;
};

struct LastSamplePlugs {
    std::int64_t step = 0;
    std::vector<LastSamplePlug> plugs;
};

/// The tracking, with summaries of the tracks' lifetimes (s) and velocities (m/s).
struct PlugsTracking : analysis::PlugTrackingSummary {
    analysis::SampleSummary lifetime_s_all;
    analysis::SampleSummary lifetime_s_uncensored;
    analysis::SampleSummary track_velocity_m_s;
};

/// Velocities along the axis (m/s): tracked plugs, centre of mass, the dense bands.
struct PlugVelocities {
    double plug_m_s = 0.0;
    double plug_error_m_s = 0.0;
    double com_m_s = 0.0;
    double relative_m_s = 0.0;
    double plug_over_com = 0.0;
    analysis::PatternVelocitySummary pattern_m_s;
};

struct PlugEvents {
    std::size_t merges = 0;
    std::size_t splits = 0;
    std::size_t nucleations = 0;
    std::size_t dissolutions = 0;
};

struct PlugsSection {
    PlugCriterion criterion;
    FirstSamplePlugs first_sample;
    std::size_t samples = 0;  ///< density samples in the plug regime
    analysis::SampleSummary count_per_sample;
    analysis::SampleSummary length_m;
    analysis::SampleSummary grains;
    analysis::SampleSummary mean_phi;
    LastSamplePlugs last_sample;
    PlugsTracking tracking;
    PlugVelocities velocity;
    PlugEvents events;
};

void to_json(nlohmann::json& j, const PlugCriterion& c);
void from_json(const nlohmann::json& j, PlugCriterion& c);
void to_json(nlohmann::json& j, const FirstSamplePlugs& s);
void from_json(const nlohmann::json& j, FirstSamplePlugs& s);
void to_json(nlohmann::json& j, const LastSamplePlug& p);
void from_json(const nlohmann::json& j, LastSamplePlug& p);
void to_json(nlohmann::json& j, const LastSamplePlugs& s);
void from_json(const nlohmann::json& j, LastSamplePlugs& s);
void to_json(nlohmann::json& j, const PlugsTracking& t);
void from_json(const nlohmann::json& j, PlugsTracking& t);
void to_json(nlohmann::json& j, const PlugVelocities& v);
void from_json(const nlohmann::json& j, PlugVelocities& v);
void to_json(nlohmann::json& j, const PlugEvents& e);
void from_json(const nlohmann::json& j, PlugEvents& e);
void to_json(nlohmann::json& j, const PlugsSection& s);
void from_json(const nlohmann::json& j, PlugsSection& s);

}  // namespace granpipe
