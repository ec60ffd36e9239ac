#include "run/analysis_json_plugs.hpp"

#include "analysis/json_record.hpp"

namespace granpipe {

GRANPIPE_JSON_FIELDS_EXTENDING(PlugCriterion, analysis::PlugParams, dense_packing_phi, text)
GRANPIPE_JSON_FIELDS(FirstSamplePlugs, step, plugs, mean_phi)
GRANPIPE_JSON_FIELDS(LastSamplePlug, centre_m, length_m, grains, mean_phi, velocity_m_s, track_id)
GRANPIPE_JSON_FIELDS(LastSamplePlugs, step, plugs)
GRANPIPE_JSON_FIELDS_EXTENDING(PlugsTracking, analysis::PlugTrackingSummary, lifetime_s_all,
                               lifetime_s_uncensored, track_velocity_m_s)
GRANPIPE_JSON_FIELDS(PlugVelocities, plug_m_s, plug_error_m_s, com_m_s, relative_m_s, plug_over_com,
                     pattern_m_s)
GRANPIPE_JSON_FIELDS(PlugEvents, merges, splits, nucleations, dissolutions)
GRANPIPE_JSON_FIELDS(PlugsSection, criterion, first_sample, samples, count_per_sample, length_m,
                     grains, mean_phi, last_sample, tracking, velocity, events)

}  // namespace granpipe
