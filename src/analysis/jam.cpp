// Jammed runs; see jam.hpp.
#include "analysis/jam.hpp"

#include <cmath>

#include "analysis/json_record.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

double resting_fraction(std::span<const double> vx_m_s, double rest_speed_m_s) {
    if (vx_m_s.empty()) return 0.0;
    std::size_t resting = 0;
    for (double v : vx_m_s) resting += std::fabs(v) < rest_speed_m_s ? 1 : 0;
    return static_cast<double>(resting) / static_cast<double>(vx_m_s.size());
}

double rest_speed_m_s(double gravity_m_s2, double radius_m) {
    return 0.1 * std::sqrt(2.0 * std::fabs(gravity_m_s2) * radius_m);
}

JamDetection detect_jam(std::span<const std::int64_t> step, std::span<const double> fraction,
                        const JamParams& params) {
    if (step.empty() || step.size() != fraction.size())
        throw InputError("detect_jam: need one resting fraction per state, at least one state");
    for (std::size_t i = 1; i < step.size(); ++i)
        if (step[i] <= step[i - 1]) throw InputError("detect_jam: states out of step order");
    JamDetection d;
    d.step.assign(step.begin(), step.end());
    d.resting_fraction.assign(fraction.begin(), fraction.end());
    d.jammed_fraction = params.jammed_fraction;
    auto jammed = [&](std::size_t i) { return fraction[i] >= params.jammed_fraction; };
    const std::size_t n = step.size();
    d.jammed = jammed(n - 1);
    if (!d.jammed) {
        d.flowing_until_step = step[n - 1];
        return d;
    }
    std::size_t first = n - 1;  // the final run of jammed states is [first, n)
    while (first > 0 && jammed(first - 1)) --first;
    d.jammed_from_step = step[first];
    d.flowing_until_step = first > 0 ? step[first - 1] : -1;
    return d;
}

GRANPIPE_JSON_FIELDS(JamDetection, jammed, jammed_fraction, flowing_until_step, jammed_from_step,
                     step, resting_fraction)

}  // namespace granpipe::analysis
