// analysis.json, the course of the run: "flow" (flowing or jammed), "transition" (free
// fall to plug flow) and "regime" (the steps whose samples describe the plug regime).
// docs/analysis.md, section 8.
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/jam.hpp"
#include "analysis/transition.hpp"

namespace granpipe {

/// "flow": the jam detection on the snapshots and final.csv.
struct FlowSection : analysis::JamDetection {
    double rest_speed_m_s = 0.0;  ///< a grain slower than this along the axis is at rest
    std::string criterion;        ///< the verdict in words
};

/// "transition": detect_transition on energies.csv up to the last state seen flowing.
struct TransitionSection : analysis::Transition {
    std::string criterion;
    double total_grain_mass_kg = 0.0;
    std::int64_t first_contact_step = -1;  ///< -1: no contact in the record
};

/// "regime": from start_step to end_step (the run's last step unless it jammed).
struct Regime {
    std::int64_t start_step = 0;
    std::int64_t end_step = std::numeric_limits<std::int64_t>::max();
    std::string criterion;
};

void to_json(nlohmann::json& j, const FlowSection& s);
void from_json(const nlohmann::json& j, FlowSection& s);
void to_json(nlohmann::json& j, const TransitionSection& s);
void from_json(const nlohmann::json& j, TransitionSection& s);
void to_json(nlohmann::json& j, const Regime& r);
void from_json(const nlohmann::json& j, Regime& r);

}  // namespace granpipe
