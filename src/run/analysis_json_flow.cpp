#include "run/analysis_json_flow.hpp"

#include "analysis/json_record.hpp"

namespace granpipe {

GRANPIPE_JSON_FIELDS_EXTENDING(FlowSection, analysis::JamDetection, rest_speed_m_s, criterion)
GRANPIPE_JSON_FIELDS_EXTENDING(TransitionSection, analysis::Transition, criterion,
                               total_grain_mass_kg, first_contact_step)
GRANPIPE_JSON_FIELDS(Regime, start_step, end_step, criterion)

}  // namespace granpipe
