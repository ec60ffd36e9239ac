#include "run/analysis_json_profile.hpp"

#include "analysis/json_record.hpp"

namespace granpipe {

GRANPIPE_JSON_FIELDS_EXTENDING(ProfileSection, analysis::VelocityProfile, samples, first_step,
                               method)

}  // namespace granpipe
