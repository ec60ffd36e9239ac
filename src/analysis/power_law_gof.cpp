// Semi-parametric bootstrap goodness of fit (CSN 4.1); see power_law_gof.hpp.
#include "analysis/power_law_gof.hpp"

#include <cmath>
#include <vector>

#include "analysis/json_record.hpp"
#include "core/error.hpp"
#include "core/parallel_errors.hpp"
#include "core/random.hpp"

namespace granpipe::analysis {

PowerLawGof power_law_goodness_of_fit(std::span<const double> data, const PowerLawFit& fit,
                                      const PowerLawFitParams& fit_params,
                                      const PowerLawGofParams& params) {
    if (params.n_bootstrap == 0) throw InputError("power_law_goodness_of_fit: n_bootstrap = 0");
    std::vector<double> below;
    std::size_t n_total = 0;
    for (double v : data) {
        if (!(v > 0.0) || !std::isfinite(v)) continue;
        ++n_total;
        if (v < fit.xmin) below.push_back(v);
    }
    const double p_tail =
        static_cast<double>(n_total - below.size()) / static_cast<double>(n_total);
    const double inv_exponent = -1.0 / (fit.alpha - 1.0);
    // The synthetic sets are refitted with the same scan; a fixed x_min stays fixed.
    const PowerLawFitParams synth_params = fit_params;

    const auto nb = static_cast<long>(params.n_bootstrap);
    long exceed = 0;
    ParallelErrors errors;  // a bad_alloc of one synthetic set must not leave the region
#pragma omp parallel for schedule(dynamic) reduction(+ : exceed)
    for (long b = 0; b < nb; ++b) {
        errors.run([&] {
            Random rng(params.seed + static_cast<std::uint64_t>(b));
            std::vector<double> synth(n_total);
            for (double& s : synth) {
                if (below.empty() || rng.uniform() < p_tail) {
                    // Inverse CDF of the power law: x = x_min (1 - u)^(-1/(alpha-1)).
                    s = fit.xmin * std::pow(1.0 - rng.uniform(), inv_exponent);
                } else {
                    const auto idx =
                        static_cast<std::size_t>(rng.uniform() * static_cast<double>(below.size()));
                    s = below[std::min(idx, below.size() - 1)];
                }
            }
            try {
                const PowerLawFit f = fit_power_law(synth, synth_params);
                if (f.ks_distance >= fit.ks_distance) ++exceed;
            } catch (const InputError&) {
                ++exceed;  // degenerate synthetic set: counted against rejection (conservative)
            }
        });
    }
    errors.rethrow_first();
    PowerLawGof g;
    g.n_bootstrap = params.n_bootstrap;
    g.p_value = static_cast<double>(exceed) / static_cast<double>(params.n_bootstrap);
    g.p_value_error =
        std::sqrt(g.p_value * (1.0 - g.p_value) / static_cast<double>(params.n_bootstrap));
    g.rejected = g.p_value <= params.reject_p;
    return g;
}

namespace {

template <typename J, typename G, typename Field>
void gof_fields(J& j, G& g, Field field) {
    field(j, "p_value", g.p_value);
    field(j, "p_value_error", g.p_value_error);
    field(j, "n_bootstrap", g.n_bootstrap);
    field(j, "rejected", g.rejected);
}

}  // namespace

void to_json(nlohmann::json& j, const PowerLawGof& g) {
    j = nlohmann::json::object();
    gof_fields(j, g, json_record::Put{});
    j["method"] = "semi-parametric bootstrap, Clauset-Shalizi-Newman 2009 sec. 4.1";
}

void from_json(const nlohmann::json& j, PowerLawGof& g) {
    gof_fields(j, g, json_record::Get{});
}

}  // namespace granpipe::analysis
