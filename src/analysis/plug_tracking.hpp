// Tracking plugs through successive density samples: plug velocities, lifetimes, merging
// and splitting events, and plug velocity against the centre-of-mass velocity (dense
// regions travel with their own velocity: Lee & Leibig, J. Phys. I France 4, 507 (1994)).
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "analysis/plugs.hpp"
#include "observe/density_series.hpp"

namespace granpipe::analysis {

struct PlugSample {
    std::int64_t step = 0;
    double time_s = 0.0;
    std::vector<Plug> plugs;
};

struct TrackingParams {
    /// An old plug i and a new plug j are candidates if the periodic distance between i's
    /// predicted centre and j's centre is at most (len_i + len_j)/2 + match_slack_m, i.e.
    /// if their predicted extents overlap (or come within the slack). Default 0 m.
    double match_slack_m = 0.0;
    /// Velocity (m/s) used to predict where a plug without a velocity history moved.
    /// NaN (default) = the centre-of-mass velocity of that interval if x_com is given,
    /// else 0.
    double default_velocity_m_s = std::numeric_limits<double>::quiet_NaN();
};

struct PlugTrack {
    std::size_t id = 0;
    std::vector<double> time_s;
    std::vector<double> position_m;  ///< unwrapped centre (continuous across the seam)
    double lifetime_s = 0.0;         ///< last time - first time
    double mean_velocity_m_s =
        0.0;                ///< (last - first unwrapped position) / lifetime; NaN if 1 point
    bool censored = false;  ///< alive at the first or last sample: lifetime is a lower bound
    std::string born_by;    ///< "start", "nucleation", "split"
    std::string ended_by;   ///< "end", "dissolution", "merge"
};

struct PlugEvent {
    std::string type;       ///< "merge" (several -> one) or "split" (one -> several)
    std::int64_t step = 0;  ///< step of the later sample
    double time_s = 0.0;
    double position_m = 0.0;  ///< centre of the resulting (merge) or parent (split) plug, wrapped
    std::size_t multiplicity = 2;  ///< number of plugs merged / produced
};

/// What a tracking measured, beside its tracks and events.
struct PlugTrackingTotals {
    std::size_t n_merges = 0;  ///< sum over merge events of (multiplicity - 1)
    std::size_t n_splits = 0;  ///< sum over split events of (multiplicity - 1)
    std::size_t n_nucleations = 0;
    std::size_t n_dissolutions = 0;
    /// Plug velocity: mean over all one-to-one links of the displacement per interval, in m/s.
    double plug_velocity_m_s = std::numeric_limits<double>::quiet_NaN();
    double plug_velocity_error_m_s =
        std::numeric_limits<double>::quiet_NaN();  ///< std / sqrt(links)
    std::size_t n_links = 0;
    /// Centre-of-mass velocity: unwrapped x_com displacement / elapsed time (NaN without x_com).
    double com_velocity_m_s = std::numeric_limits<double>::quiet_NaN();
    double relative_velocity_m_s = std::numeric_limits<double>::quiet_NaN();  ///< plug - com
};

struct PlugTracking : PlugTrackingTotals {
    std::vector<PlugTrack> tracks;
    std::vector<PlugEvent> events;
};

/// What a file keeps of a track: its span and how it began and ended, not its samples.
struct PlugTrackSummary {
    std::size_t id = 0;
    double first_time_s = 0.0;
    double last_time_s = 0.0;
    std::size_t n_samples = 0;
    double lifetime_s = 0.0;
    double mean_velocity_m_s = 0.0;
    bool censored = false;
    std::string born_by;
    std::string ended_by;
};

/// What a file keeps of a tracking: the totals, the events and each track's summary.
struct PlugTrackingSummary : PlugTrackingTotals {
    std::size_t n_tracks = 0;
    std::vector<PlugTrackSummary> tracks;
    std::vector<PlugEvent> events;
};

PlugTrackSummary summarise(const PlugTrack& track);
PlugTrackingSummary summarise(const PlugTracking& tracking);

/// Tracks plugs through samples (time-ordered). `x_com_m` (optional, one value per sample,
/// wrapped or unwrapped) gives the centre-of-mass velocity used for prediction and
/// comparison. Matching: every old plug points to its nearest candidate new plug (forward)
/// and every new plug to its nearest candidate old plug (backward); a new plug that several
/// old plugs point to is a merge, an old plug that several new plugs point to is a split;
/// mutual one-to-one pointers continue a track. In a merge the most massive parent's track
/// continues; in a split the child nearest the prediction continues the parent's track.
PlugTracking track_plugs(std::span<const PlugSample> samples, double pipe_length_m,
                         std::span<const double> x_com_m = {}, const TrackingParams& params = {});

/// Convenience: find_plugs on every sample of a density field, then track_plugs.
PlugTracking track_plugs(const DensitySeries& field, const PlugParams& plug_params = {},
                         const TrackingParams& params = {});

/// Centre-of-mass velocity from (time, x_com) with x_com unwrapped across the seam (m/s).
double com_velocity(std::span<const double> time_s, std::span<const double> x_com_m,
                    double pipe_length_m);

void to_json(nlohmann::json& j, const PlugEvent& e);
void from_json(const nlohmann::json& j, PlugEvent& e);
void to_json(nlohmann::json& j, const PlugTrackingTotals& t);
void from_json(const nlohmann::json& j, PlugTrackingTotals& t);
void to_json(nlohmann::json& j, const PlugTrackSummary& t);
void from_json(const nlohmann::json& j, PlugTrackSummary& t);
void to_json(nlohmann::json& j, const PlugTrackingSummary& t);
void from_json(const nlohmann::json& j, PlugTrackingSummary& t);

}  // namespace granpipe::analysis
