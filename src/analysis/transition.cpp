// Energy-history transition detector; see transition.hpp.
#include "analysis/transition.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/json_record.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

Transition detect_transition(std::span<const std::int64_t> step, std::span<const double> time_s,
                             std::span<const double> e_kin, std::span<const double> e_rot,
                             const TransitionParams& params) {
    const std::size_t n = e_kin.size();
    if (step.size() != n || time_s.size() != n || (!e_rot.empty() && e_rot.size() != n))
        throw InputError("detect_transition: step, time, e_kin (and e_rot) must have equal length");
    if (n < 4) throw InputError("detect_transition: need at least 4 samples");
    if (!(params.total_mass_kg > 0.0))
        throw InputError("detect_transition: total mass must be > 0");
    Transition tr;
    const double thr = 1.0 - params.tolerance;
    std::size_t below = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double gt = params.gravity_m_s2 * time_s[i];
        const double eff = 0.5 * params.total_mass_kg * gt * gt;
        if (!(eff > 0.0)) continue;
        below = e_kin[i] / eff < thr ? below + 1 : 0;
        if (below >= std::max<std::size_t>(params.min_consecutive, 1)) {
            const std::size_t first = i + 1 - below;
            tr.departed = true;
            tr.departure_step = step[first];
            tr.departure_time_s = time_s[first];
            break;
        }
    }
    const auto peak =
        static_cast<std::size_t>(std::max_element(e_kin.begin(), e_kin.end()) - e_kin.begin());
    tr.peak_step = step[peak];
    tr.peak_time_s = time_s[peak];
    tr.peak_e_kin = e_kin[peak];
    {
        const double gt = params.gravity_m_s2 * time_s[peak];
        const double eff = 0.5 * params.total_mass_kg * gt * gt;
        tr.peak_ratio_to_free_fall = eff > 0.0 ? e_kin[peak] / eff : 0.0;
    }
    const double t_start = time_s[peak] + params.settle_fraction * (time_s[n - 1] - time_s[peak]);
    std::size_t first = peak;
    while (first < n && time_s[first] < t_start) ++first;
    if (n - first >= 8) {
        tr.has_plateau = true;
        tr.plateau_start_step = step[first];
        tr.plateau_end_step = step[n - 1];
        tr.plateau_e_kin = series_statistics(e_kin.subspan(first));
        if (!e_rot.empty()) {
            tr.plateau_e_rot = series_statistics(e_rot.subspan(first));
            std::vector<double> ratio;
            for (std::size_t i = first; i < n; ++i)
                ratio.push_back(e_kin[i] > 0.0 ? e_rot[i] / e_kin[i] : 0.0);
            tr.plateau_rot_over_kin = series_statistics(ratio);
        }
    }
    return tr;
}

std::int64_t first_contact_step(std::span<const std::int64_t> step,
                                std::span<const double> e_transverse, double relative_tolerance) {
    if (step.size() != e_transverse.size())
        throw InputError("first_contact_step: step and energy must have equal length");
    if (step.empty()) return -1;
    const double e0 = e_transverse.front();
    for (std::size_t i = 1; i < step.size(); ++i)
        if (std::fabs(e_transverse[i] - e0) > relative_tolerance * std::fabs(e0)) return step[i];
    return -1;
}

GRANPIPE_JSON_FIELDS(Transition, departed, departure_step, departure_time_s, peak_step, peak_time_s,
                     peak_e_kin, peak_ratio_to_free_fall, has_plateau, plateau_start_step,
                     plateau_end_step, plateau_e_kin, plateau_e_rot, plateau_rot_over_kin)

}  // namespace granpipe::analysis
