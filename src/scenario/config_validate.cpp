// validate() and collect_warnings(): every range check of docs/config.md.
#include "scenario/config_validate.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <numbers>
#include <string_view>

#include "core/error.hpp"
#include "geometry/grain_placement.hpp"
#include "physics/grain_mass.hpp"
#include "scenario/config_fields.hpp"
#include "scenario/initial_layout.hpp"

namespace granpipe {
namespace {

// Reports a bad value, located at the first of `keys` that has its own origin (a
// constraint between keys is blamed on the key the user most likely changed).
class Checker {
  public:
    explicit Checker(const Config& config) : config_(config) {}

    [[noreturn]] void fail(std::initializer_list<std::string_view> keys,
                           const std::string& message) const {
        const std::string* origin = &config_.sources.base;
        for (const auto key : keys) {
            if (config_.sources.keys.contains(key)) {
                origin = &config_.sources.origin(key);
                break;
            }
        }
        throw InputError(fmt::format("{}: {}", *origin, message));
    }

    template <typename T>
    void require(bool ok, std::string_view key, std::string_view rule, T got) const {
        if (!ok) fail({key}, fmt::format("'{}' must be {} (got {})", key, rule, got));
    }

  private:
    const Config& config_;
};

bool is_name_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_' || c == '.';
}

void check_finite(const Checker& check, const Config& c) {
    visit_fields(c, [&]<typename F>(const FieldInfo& info, F&& field) {
        if constexpr (std::is_same_v<std::remove_cvref_t<F>, double>) {
            if (!std::isfinite(field)) {
                const std::string key = dotted_key(info);
                check.fail({key}, fmt::format("'{}' must be a finite number (got {})", key, field));
            }
        }
    });
}

void check_scenario(const Checker& check, const Config& c) {
    const auto& name = c.scenario.name;
    bool name_ok = !name.empty() && name != "." && name != ".." && name.size() <= kMaxNameLength;
    for (const char ch : name) name_ok = name_ok && is_name_char(ch);
    check.require(name_ok, "scenario.name",
                  fmt::format("a non-empty name of at most {} letters, digits, '-', '_', '.'",
                              kMaxNameLength),
                  fmt::format("\"{}\"", name));
    bool one_line = true;
    for (const char ch : c.scenario.description)
        one_line = one_line && static_cast<unsigned char>(ch) >= 0x20 && ch != 0x7f;
    check.require(one_line, "scenario.description", "one line without control characters",
                  fmt::format("{} characters", c.scenario.description.size()));
    check.require(c.scenario.steps >= 0 && c.scenario.steps <= kMaxSteps, "scenario.steps",
                  fmt::format("in [0, {}]", kMaxSteps), c.scenario.steps);
}

// A double that can be inverted and multiplied by r^2 without over- or underflow: the
// masses and moments of inertia of grains and wall grains.
bool is_representable(double v) {
    return std::isnormal(v) && std::isnormal(1.0 / v);
}

void check_grains(const Checker& check, const Config& c, FileChecks files) {
    const auto& g = c.grains;
    check.require(g.count >= 1, "grains.count", ">= 1", g.count);
    check.require(g.radius_m > 0, "grains.radius_m", "> 0", g.radius_m);
    check.require(g.radius_sigma_rel >= 0 && g.radius_sigma_rel <= 0.3, "grains.radius_sigma_rel",
                  "in [0, 0.3]", g.radius_sigma_rel);
    check.require(g.density_kg_m3 > 0, "grains.density_kg_m3", "> 0", g.density_kg_m3);
    const double m = sphere_mass(smallest_grain_radius(c), g.density_kg_m3);
    const double r_min = smallest_grain_radius(c);
    if (!is_representable(m) || !is_representable(0.4 * m * r_min * r_min) ||
        !std::isfinite(sphere_mass(largest_grain_radius(c), g.density_kg_m3))) {
        check.fail({"grains.radius_m", "grains.density_kg_m3"},
                   fmt::format("'grains.radius_m' = {} m and 'grains.density_kg_m3' = {} give "
                               "grain masses (smallest {} kg) a double cannot hold",
                               g.radius_m, g.density_kg_m3, m));
    }
    // A grain must not move by more than its radius in one step, nor turn by more than
    // a radian: contacts would be stepped over (the same bounds as a state file's rows).
    const double dt = c.integration.dt_s;
    check.require(
        g.transverse_speed_m_s >= 0 && g.transverse_speed_m_s * dt <= r_min,
        "grains.transverse_speed_m_s",
        fmt::format("in [0, smallest radius / integration.dt_s = {:.6g}] m/s", r_min / dt),
        g.transverse_speed_m_s);
    check.require(g.angular_speed_rad_s >= 0 && g.angular_speed_rad_s * dt <= 1.0,
                  "grains.angular_speed_rad_s",
                  fmt::format("in [0, 1 rad / integration.dt_s = {:.6g}] rad/s", 1.0 / dt),
                  g.angular_speed_rad_s);
    if (!g.initial_state.empty() && files == FileChecks::Check) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(g.initial_state, ec))
            check.fail({"grains.initial_state"},
                       fmt::format("'grains.initial_state': no such file '{}'", g.initial_state));
    }
}

void check_pipe(const Checker& check, const Config& c) {
    const auto& p = c.pipe;
    const bool rough = p.wall == WallKind::Rough;
    const double R = c.grains.radius_m;
    // Positions along the pipe keep a precision of about 1e-7 R (doubles carry 16
    // digits), so that overlaps of 1e-3 R are still resolved at x = L.
    check.require(p.length_m > 0 && p.length_m <= kMaxLengthInRadii * R, "pipe.length_m",
                  fmt::format("in (0, {:g} grains.radius_m = {:g}] m", kMaxLengthInRadii,
                              kMaxLengthInRadii * R),
                  p.length_m);
    check.require(
        p.width_m <= kMaxWidthInRadii * R, "pipe.width_m",
        fmt::format("<= {:g} grains.radius_m = {:g} m", kMaxWidthInRadii, kMaxWidthInRadii * R),
        p.width_m);
    check.require(4.0 * largest_grain_radius(c) < p.length_m, "pipe.length_m",
                  fmt::format("> 4 times the largest grain radius = {} m (a grain must not "
                              "touch its own periodic image)",
                              4.0 * largest_grain_radius(c)),
                  p.length_m);
    check.require(rough ? p.wall_radius_m > 0 : p.wall_radius_m >= 0, "pipe.wall_radius_m",
                  rough ? "> 0" : ">= 0", p.wall_radius_m);
    const double wall = rough ? p.wall_radius_m : 0.0;
    const double needed = 2.0 * wall + 2.0 * largest_grain_radius(c);
    if (!(p.width_m > needed)) {
        check.fail(
            {"pipe.width_m", "pipe.wall_radius_m", "grains.radius_m", "grains.radius_sigma_rel"},
            fmt::format("'pipe.width_m' must be > 2 * wall radius + 2 * largest grain "
                        "radius = {} m so that a grain fits (got {})",
                        needed, p.width_m));
    }
    if (!rough) return;
    if (!is_representable(sphere_mass(p.wall_radius_m, c.grains.density_kg_m3)))
        check.fail({"pipe.wall_radius_m", "grains.density_kg_m3"},
                   fmt::format("'pipe.wall_radius_m' = {} m gives wall grains a mass a double "
                               "cannot hold",
                               p.wall_radius_m));
    check.require(p.wall_spacing_min_m > 0, "pipe.wall_spacing_min_m", "> 0", p.wall_spacing_min_m);
    if (!(p.wall_spacing_min_m <= p.wall_spacing_max_m)) {
        check.fail({"pipe.wall_spacing_max_m", "pipe.wall_spacing_min_m"},
                   fmt::format("'pipe.wall_spacing_max_m' must be >= 'pipe.wall_spacing_min_m' "
                               "= {} (got {})",
                               p.wall_spacing_min_m, p.wall_spacing_max_m));
    }
    // A gap wider than 2 (R_wall + r_min) would let the smallest grain slip between
    // two wall grains out of the pipe.
    const double max_gap = 2.0 * (p.wall_radius_m + smallest_grain_radius(c));
    if (!(p.wall_spacing_max_m < max_gap)) {
        check.fail({"pipe.wall_spacing_max_m", "pipe.wall_radius_m", "grains.radius_m",
                    "grains.radius_sigma_rel"},
                   fmt::format("'pipe.wall_spacing_max_m' must be < 2 * (wall radius + smallest "
                               "grain radius) = {} m so that no grain passes through the wall "
                               "(got {})",
                               max_gap, p.wall_spacing_max_m));
    }
    // The period must be a sum of spacings in [min, max]: some n with
    // n min <= L <= n max.
    const double n_max = std::floor(p.length_m / p.wall_spacing_min_m);
    const double n_min = std::ceil(p.length_m / p.wall_spacing_max_m);
    if (n_min > n_max || n_max < 1) {
        check.fail({"pipe.length_m", "pipe.wall_spacing_min_m", "pipe.wall_spacing_max_m"},
                   fmt::format("'pipe.length_m' = {} m cannot be divided into wall grain "
                               "spacings in [{}, {}] m",
                               p.length_m, p.wall_spacing_min_m, p.wall_spacing_max_m));
    }
}

// The grains of a generated state must fit the memory and the initial lane packing
// (geometry/grain_placement.hpp). A state file's count replaces grains.count: its
// particles are checked when the system is built.
void check_fill(const Checker& check, const Config& c, const AvailableMemory& memory) {
    if (!c.grains.initial_state.empty()) return;
    const auto count = static_cast<std::uint64_t>(c.grains.count);
    try {
        check_run_memory(
            fmt::format("'grains.count' = {} in 'pipe.length_m' = {} m", count, c.pipe.length_m),
            count, expected_wall_grains(c), 0, memory);
    } catch (const InputError& e) {
        check.fail({"grains.count", "pipe.length_m"}, e.what());
    }
    // Gaussian radii are known once drawn: the packing then names the count that fits.
    if (c.grains.distribution != RadiusDistribution::Monodisperse && c.grains.radius_sigma_rel > 0)
        return;
    const std::size_t fit = lane_packing_capacity(c.grains.radius_m, initial_channel(c), count + 1);
    if (count > fit) {
        check.fail({"grains.count", "pipe.length_m", "pipe.width_m", "grains.radius_m"},
                   fmt::format("'grains.count' = {}: more grains than the initial lane packing "
                               "fits into the pipe; at most {} fit",
                               count, fit));
    }
}

/// The linear law's keys: a spring constant, or a restitution with a contact time
/// (docs/model.md, N2); none of them with the Hertz law.
void check_linear_law(const Checker& check, const Config& c) {
    const auto& k = c.contact;
    check.require(k.k_n_linear >= 0, "contact.k_n_linear", ">= 0", k.k_n_linear);
    check.require(k.restitution >= 0 && k.restitution <= 1, "contact.restitution", "in (0, 1]",
                  k.restitution);
    check.require(k.contact_time_s >= 0, "contact.contact_time_s", "> 0", k.contact_time_s);
    const bool spring = k.k_n_linear > 0;
    const bool timed = k.restitution > 0 || k.contact_time_s > 0;
    if (k.normal_model != NormalModel::Linear) {
        if (spring || timed) {
            check.fail({"contact.k_n_linear", "contact.restitution", "contact.contact_time_s"},
                       "'contact.k_n_linear', 'contact.restitution' and 'contact.contact_time_s' "
                       "belong to contact.normal_model = \"linear\" (the Hertz law uses "
                       "'contact.k_n')");
        }
        return;
    }
    if (!spring && !timed) {
        check.fail({"contact.normal_model"},
                   "contact.normal_model = \"linear\" needs a stiffness: 'contact.k_n_linear' > 0, "
                   "or 'contact.restitution' with 'contact.contact_time_s'");
    }
    if (spring && timed) {
        check.fail({"contact.k_n_linear", "contact.restitution", "contact.contact_time_s"},
                   "contact.normal_model = \"linear\" takes 'contact.k_n_linear' or "
                   "'contact.restitution' with 'contact.contact_time_s', not both");
    }
    if (timed) {
        check.require(k.restitution > 0, "contact.restitution",
                      "in (0, 1] with 'contact.contact_time_s'", k.restitution);
        check.require(k.contact_time_s > 0, "contact.contact_time_s",
                      "> 0 with 'contact.restitution'", k.contact_time_s);
    }
}

/// The rolling keys: a spring when rolling resistance is on, none without it.
void check_rolling(const Checker& check, const Config& c) {
    const auto& k = c.contact;
    check.require(k.k_roll >= 0, "contact.k_roll", ">= 0", k.k_roll);
    check.require(k.gamma_roll_per_s >= 0, "contact.gamma_roll_per_s", ">= 0", k.gamma_roll_per_s);
    check.require(k.mu_roll >= 0, "contact.mu_roll", ">= 0", k.mu_roll);
    if (k.rolling_model == RollingModel::None) {
        if (k.k_roll != 0 || k.gamma_roll_per_s != 0 || k.mu_roll != 0) {
            check.fail({"contact.k_roll", "contact.gamma_roll_per_s", "contact.mu_roll"},
                       "'contact.k_roll', 'contact.gamma_roll_per_s' and 'contact.mu_roll' "
                       "belong to contact.rolling_model = \"spring_coulomb\"");
        }
        return;
    }
    check.require(k.k_roll > 0, "contact.k_roll",
                  "> 0 with contact.rolling_model = \"spring_coulomb\"", k.k_roll);
}

void check_contact(const Checker& check, const Config& c) {
    const auto& k = c.contact;
    check.require(k.k_n > 0, "contact.k_n", "> 0", k.k_n);
    check.require(k.gamma_n_per_s >= 0, "contact.gamma_n_per_s", ">= 0", k.gamma_n_per_s);
    check.require(k.gamma_s_per_s >= 0, "contact.gamma_s_per_s", ">= 0", k.gamma_s_per_s);
    check.require(k.mu >= 0, "contact.mu", ">= 0", k.mu);
    check_linear_law(check, c);
    check.require(k.k_t_ratio > 0 && k.k_t_ratio <= 1, "contact.k_t_ratio", "in (0, 1]",
                  k.k_t_ratio);
    check_rolling(check, c);
}

void check_integration(const Checker& check, const Config& c) {
    const auto& i = c.integration;
    check.require(i.dt_s >= kMinTimeStep_s && i.dt_s <= kMaxTimeStep_s, "integration.dt_s",
                  fmt::format("in [{:g}, {:g}] s", kMinTimeStep_s, kMaxTimeStep_s), i.dt_s);
    check.require(i.skin_rel > 0 && i.skin_rel <= kMaxSkinRel, "integration.skin_rel",
                  fmt::format("in (0, {:g}]", kMaxSkinRel), i.skin_rel);
}

template <std::size_t N>
bool is_choice(const std::string& value, const std::array<std::string_view, N>& choices) {
    for (const auto& c : choices)
        if (c == value) return true;
    return false;
}

void check_output(const Checker& check, const Config& c) {
    const auto& o = c.output;
    check.require(o.energies_every >= 1, "output.energies_every", ">= 1", o.energies_every);
    check.require(o.density_every >= 1, "output.density_every", ">= 1", o.density_every);
    check.require(o.density_bin_m > 0 && o.density_bin_m <= c.pipe.length_m, "output.density_bin_m",
                  fmt::format("in (0, pipe.length_m = {}]", c.pipe.length_m), o.density_bin_m);
    // The bins are counted in floating point: 1.55e-9 m once overflowed an int.
    const double bins = std::round(c.pipe.length_m / o.density_bin_m);
    if (!(bins <= kMaxDensityBins)) {
        check.fail({"output.density_bin_m", "pipe.length_m"},
                   fmt::format("'output.density_bin_m' = {} m cuts the pipe into {:.4g} bins, "
                               "more than {:g}: it must be >= pipe.length_m / {:g} = {} m",
                               o.density_bin_m, bins, kMaxDensityBins, kMaxDensityBins,
                               c.pipe.length_m / kMaxDensityBins));
    }
    check.require(o.checkpoint_every >= 0, "output.checkpoint_every", ">= 0", o.checkpoint_every);
    check.require(o.snapshot_every >= 0, "output.snapshot_every", ">= 0", o.snapshot_every);
    check.require(o.trajectory_every >= 0, "output.trajectory_every", ">= 0", o.trajectory_every);
    check.require(is_choice(o.trajectory_format, kTrajectoryFormats), "output.trajectory_format",
                  "one of \"vtk\", \"lammps\", \"both\", \"h5md\", \"all\"",
                  fmt::format("\"{}\"", o.trajectory_format));
    check.require(is_choice(o.figure_format, kFigureFormats), "output.figure_format",
                  "one of \"png\", \"svg\", \"pdf\"", fmt::format("\"{}\"", o.figure_format));
}

}  // namespace

double smallest_grain_radius(const Config& c) {
    if (c.grains.distribution == RadiusDistribution::Monodisperse) return c.grains.radius_m;
    return c.grains.radius_m * (1.0 - 3.0 * c.grains.radius_sigma_rel);
}

double largest_grain_radius(const Config& c) {
    if (c.grains.distribution == RadiusDistribution::Monodisperse) return c.grains.radius_m;
    return c.grains.radius_m * (1.0 + 3.0 * c.grains.radius_sigma_rel);
}

void validate(const Config& config, FileChecks files, const AvailableMemory& memory) {
    const Checker check(config);
    check_finite(check, config);
    check_scenario(check, config);
    check_integration(check, config);  // before the grains: their speed bounds use dt
    check_grains(check, config, files);
    check_pipe(check, config);
    check_contact(check, config);
    check_fill(check, config, memory);  // before the output: a long pipe is first too long
    check_output(check, config);
}

double typical_contact_time_s(const Config& c) {
    const double m = sphere_mass(smallest_grain_radius(c), c.grains.density_kg_m3);
    const double m_eff = m / 2.0;
    const auto& contact = c.contact;
    if (contact.normal_model == NormalModel::Linear) {
        if (contact.contact_time_s > 0) return contact.contact_time_s;
        // (N3) pi / omega_d, or pi / omega_0 for a contact damped beyond critical.
        const double omega0 = std::sqrt(contact.k_n_linear / m_eff);
        const double zeta = contact.gamma_n_per_s / (2.0 * omega0);
        return std::numbers::pi / (omega0 * std::sqrt(zeta < 1.0 ? 1.0 - zeta * zeta : 1.0));
    }
    const double k = contact.k_n;
    return 3.218065 * std::pow(m_eff * m_eff / (k * k * kTypicalImpactSpeed_m_s), 0.2);
}

std::vector<std::string> collect_warnings(const Config& c) {
    std::vector<std::string> warnings;
    const double dt = c.integration.dt_s;
    const double t_c = typical_contact_time_s(c);
    if (t_c / dt < kMinStepsPerContact) {
        warnings.push_back(fmt::format(
            "'integration.dt_s' = {} s resolves a head-on contact of the smallest grains at {} "
            "m/s (t_c = {:.3g} s) by only {:.1f} steps (want >= {}); reduce dt",
            dt, kTypicalImpactSpeed_m_s, t_c, t_c / dt, kMinStepsPerContact));
    }
    const auto check_gamma = [&](std::string_view key, double gamma) {
        if (gamma * dt > kMaxGammaDt)
            warnings.push_back(
                fmt::format("'{}' * 'integration.dt_s' = {:.3g} > {}: the damping "
                            "is not resolved by the time step",
                            key, gamma * dt, kMaxGammaDt));
    };
    const ContactConfig& k = c.contact;
    const bool timed_linear = k.normal_model == NormalModel::Linear && k.restitution > 0;
    const double gamma_n = timed_linear
                               ? linear_from_restitution(k.restitution, k.contact_time_s).gamma_n
                               : k.gamma_n_per_s;
    check_gamma("contact.gamma_n_per_s", gamma_n);
    check_gamma("contact.gamma_s_per_s", k.gamma_s_per_s);
    check_gamma("contact.gamma_roll_per_s", k.gamma_roll_per_s);
    if (timed_linear && k.gamma_n_per_s != ContactConfig{}.gamma_n_per_s) {
        warnings.push_back(fmt::format(
            "'contact.gamma_n_per_s' = {} is not used: the linear law's damping rate follows "
            "from 'contact.restitution' and 'contact.contact_time_s' (gamma_N = {:.6g} 1/s)",
            k.gamma_n_per_s, gamma_n));
    }
    return warnings;
}

}  // namespace granpipe
