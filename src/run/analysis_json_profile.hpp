// analysis.json "velocity_profile": the axial velocity across the pipe in the plug
// regime, with the parabola and the constant fitted to it. docs/analysis.md, section 8.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/velocity_profile.hpp"

namespace granpipe {

struct ProfileSection : analysis::VelocityProfile {
    std::size_t samples = 0;  ///< profile samples in the plug regime
    std::int64_t first_step = 0;
    std::string method;
};

void to_json(nlohmann::json& j, const ProfileSection& s);
void from_json(const nlohmann::json& j, ProfileSection& s);

}  // namespace granpipe
