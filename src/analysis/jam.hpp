// Jammed runs: a pipe whose grains have come to rest no longer flows, and statistics of
// the flow (plateau energy, plug velocities, spectra, velocity profile) computed over the
// jammed part would describe a flow that is not there (a clogged poschel1992-gauss seed
// reported a plateau and a plug velocity). A grain is at rest when its axial speed is
// below a rest speed; a state is jammed when at least `jammed_fraction` of the grains are
// at rest; a run is jammed when its last state is, and it flowed until the last state
// before that final run of jammed states.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

namespace granpipe::analysis {

struct JamParams {
    /// A state is jammed when at least this fraction of its grains is at rest: most of
    /// the pipe is clogged, and the rest falls onto the clog.
    double jammed_fraction = 0.5;
};

struct JamDetection {
    std::vector<std::int64_t> step;        ///< the states looked at, in step order
    std::vector<double> resting_fraction;  ///< fraction of grains at rest in each
    bool jammed = false;                   ///< the last state is jammed
    /// Step of the last state seen flowing: the last step if not jammed; the state before
    /// the final run of jammed states if jammed; -1 if no state after the first flowed.
    std::int64_t flowing_until_step = -1;
    std::int64_t jammed_from_step = -1;  ///< first state of the final jammed run; -1 if none
    double jammed_fraction = 0.5;
};

/// Fraction of the axial velocities (m/s) with |v_x| < rest_speed_m_s; 0 for none.
double resting_fraction(std::span<const double> vx_m_s, double rest_speed_m_s);

/// The rest speed of grains of radius r in gravity g: 0.1 sqrt(2 g r), a tenth of the
/// speed a grain gains falling through its own radius (0.044 m/s for R = 1 cm).
double rest_speed_m_s(double gravity_m_s2, double radius_m);

/// Jam detection from the resting fractions of states in strictly increasing step order
/// (at least one). A run starts at rest, so a first state that is followed only by jammed
/// states never flowed. Throws granpipe::InputError for empty or unequal inputs or steps
/// out of order.
JamDetection detect_jam(std::span<const std::int64_t> step,
                        std::span<const double> resting_fraction, const JamParams& params = {});

void to_json(nlohmann::json& j, const JamDetection& d);
void from_json(const nlohmann::json& j, JamDetection& d);

}  // namespace granpipe::analysis
