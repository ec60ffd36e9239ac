// Averaged spatial power spectrum and peak-prominence test; see spatial_spectrum.hpp.
#include "analysis/spatial_spectrum.hpp"

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <limits>

#include "analysis/fft.hpp"
#include "analysis/json_record.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

SpatialSpectrum spatial_power_spectrum(std::span<const std::vector<double>> profiles,
                                       double bin_width_m, const SpatialPeakParams& params) {
    if (profiles.empty()) throw InputError("spatial_power_spectrum: no profiles");
    const std::size_t nb = profiles.front().size();
    if (nb < 16) throw InputError("spatial_power_spectrum: need at least 16 bins");
    if (!(bin_width_m > 0.0)) throw InputError("spatial_power_spectrum: bin width must be > 0");
    SpatialSpectrum s;
    s.pipe_length_m = bin_width_m * static_cast<double>(nb);
    s.n_profiles = profiles.size();
    const std::size_t nk = nb / 2 + 1;
    s.power.assign(nk, 0.0);
    std::vector<double> buf(nb);
    for (const auto& p : profiles) {
        if (p.size() != nb) throw InputError("spatial_power_spectrum: profiles of unequal length");
        double m = 0.0;
        for (double v : p) m += v;
        m /= static_cast<double>(nb);
        for (std::size_t b = 0; b < nb; ++b) buf[b] = p[b] - m;
        const auto spec = real_fft(buf);
        for (std::size_t k = 0; k < nk; ++k) s.power[k] += std::norm(spec[k]);
    }
    // Normalisation: sum_k P_k dq = (1/nb) sum_b (phi_b - mean)^2, with dq = 1/L and the
    // one-sided factor 2 except at m = 0 and the Nyquist mode.
    const double dq = 1.0 / s.pipe_length_m;
    const double norm = 1.0 / (static_cast<double>(nb) * static_cast<double>(nb) * dq *
                               static_cast<double>(profiles.size()));
    s.mode.resize(nk);
    s.wavenumber_per_m.resize(nk);
    s.wavelength_m.resize(nk);
    for (std::size_t k = 0; k < nk; ++k) {
        const bool edge = k == 0 || (nb % 2 == 0 && k == nb / 2);
        s.power[k] *= norm * (edge ? 1.0 : 2.0);
        s.mode[k] = k;
        s.wavenumber_per_m[k] = static_cast<double>(k) * dq;
        s.wavelength_m[k] = k == 0 ? std::numeric_limits<double>::infinity()
                                   : s.pipe_length_m / static_cast<double>(k);
    }

    // Candidates: 1 <= m <= m_last, excluding the Nyquist ordinate (chi^2 with 1 dof).
    const std::size_t m_last = (nb % 2 == 0) ? nb / 2 - 1 : nb / 2;
    std::size_t best = 1;
    for (std::size_t k = 2; k <= m_last; ++k)
        if (s.power[k] > s.power[best]) best = k;
    s.peak_mode = best;
    s.peak_wavelength_m = s.wavelength_m[best];
    const std::size_t h = std::max<std::size_t>(params.neighbours, 1);
    double bg = 0.0;
    std::size_t n_bg = 0;
    for (std::size_t d = 1; d <= h; ++d) {
        if (best > d) {  // left neighbour best-d >= 1
            bg += s.power[best - d];
            ++n_bg;
        }
        if (best + d <= m_last) {
            bg += s.power[best + d];
            ++n_bg;
        }
    }
    s.peak_at_edge = n_bg < 2 * h;
    const double M = params.effective_samples > 0.0 ? params.effective_samples
                                                    : static_cast<double>(profiles.size());
    if (n_bg > 0 && bg > 0.0) {
        bg /= static_cast<double>(n_bg);
        s.prominence = s.power[best] / bg;
        s.p_local = gsl_cdf_fdist_Q(s.prominence, 2.0 * M, 2.0 * static_cast<double>(n_bg) * M);
        const double K = static_cast<double>(m_last);
        // 1 - (1 - p)^K without cancellation.
        s.p_global = -std::expm1(K * std::log1p(-std::min(s.p_local, 1.0 - 1e-16)));
    } else {
        s.prominence = std::numeric_limits<double>::infinity();
        s.p_local = s.p_global = 0.0;
    }
    s.dominant = s.p_global < params.significance;
    return s;
}

namespace {

template <typename J, typename S, typename Field>
void spectrum_fields(J& j, S& s, Field field) {
    field(j, "mode", s.mode);
    field(j, "wavenumber_per_m", s.wavenumber_per_m);
    field(j, "wavelength_m", s.wavelength_m);
    field(j, "power", s.power);
    field(j, "pipe_length_m", s.pipe_length_m);
    field(j, "n_profiles", s.n_profiles);
    field(j, "peak_mode", s.peak_mode);
    field(j, "peak_wavelength_m", s.peak_wavelength_m);
    field(j, "prominence", s.prominence);
    field(j, "p_local", s.p_local);
    field(j, "p_global", s.p_global);
    field(j, "peak_at_edge", s.peak_at_edge);
    field(j, "dominant", s.dominant);
}

}  // namespace

// JSON has no infinity: the wavelength of mode 0 (the mean) is written as 0.
void to_json(nlohmann::json& j, const SpatialSpectrum& s) {
    j = nlohmann::json::object();
    spectrum_fields(j, s, json_record::Put{});
    if (!s.wavelength_m.empty()) j["wavelength_m"][0] = 0.0;
}

void from_json(const nlohmann::json& j, SpatialSpectrum& s) {
    spectrum_fields(j, s, json_record::Get{});
    if (!s.wavelength_m.empty()) s.wavelength_m[0] = std::numeric_limits<double>::infinity();
}

}  // namespace granpipe::analysis
