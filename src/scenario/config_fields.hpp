// The one list of scenario keys: table, key, C++ field, unit/meaning. The loader,
// --set overrides, to_toml() and validate() all walk this list, so a key cannot exist
// in one of them and be missing in another.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "scenario/config.hpp"

namespace granpipe {

/// One spelling of an enum value in a scenario file.
template <typename E>
struct EnumName {
    E value;
    std::string_view name;
};

inline constexpr std::array<EnumName<RadiusDistribution>, 2> kDistributionNames{{
    {RadiusDistribution::Monodisperse, "monodisperse"},
    {RadiusDistribution::Gaussian, "gaussian"},
}};
inline constexpr std::array<EnumName<InertiaShape>, 2> kInertiaNames{{
    {InertiaShape::Sphere, "sphere"},
    {InertiaShape::Disc, "disc"},
}};
inline constexpr std::array<EnumName<WallKind>, 3> kWallKindNames{{
    {WallKind::Rough, "rough"},
    {WallKind::Flat, "flat"},
    {WallKind::None, "none"},
}};
inline constexpr std::array<EnumName<WallMass>, 2> kWallMassNames{{
    {WallMass::Infinite, "infinite"},
    {WallMass::Density, "density"},
}};
inline constexpr std::array<EnumName<IntegratorKind>, 2> kIntegratorNames{{
    {IntegratorKind::Gear, "gear"},
    {IntegratorKind::VelocityVerlet, "verlet"},
}};
inline constexpr std::array<EnumName<NormalModel>, 2> kNormalModelNames{{
    {NormalModel::Hertz, "hertz"},
    {NormalModel::Linear, "linear"},
}};
inline constexpr std::array<EnumName<TangentialModel>, 2> kTangentialModelNames{{
    {TangentialModel::ViscousCoulomb, "viscous_coulomb"},
    {TangentialModel::SpringCoulomb, "spring_coulomb"},
}};
inline constexpr std::array<EnumName<RollingModel>, 2> kRollingModelNames{{
    {RollingModel::None, "none"},
    {RollingModel::SpringCoulomb, "spring_coulomb"},
}};
/// "both": vtk and lammps (as before h5md came); "all": every format.
inline constexpr std::array<std::string_view, 5> kTrajectoryFormats{"vtk", "lammps", "both", "h5md",
                                                                    "all"};
inline constexpr std::array<std::string_view, 3> kFigureFormats{"png", "svg", "pdf"};

/// An enum field with its file spellings; `Ref` is `E&` or `const E&`.
template <typename Ref, std::size_t N>
struct EnumField {
    Ref value;
    const std::array<EnumName<std::remove_cvref_t<Ref>>, N>& names;
};

/// A string field restricted to a fixed set of words.
template <typename Ref, std::size_t N>
struct ChoiceField {
    Ref value;
    const std::array<std::string_view, N>& choices;
};

/// A string field holding a path (relative paths are resolved on loading).
template <typename Ref>
struct PathField {
    Ref value;
};

// References, not copies: the visitor reads or assigns the Config's member.
template <typename E, std::size_t N>
EnumField(E&, const std::array<EnumName<std::remove_const_t<E>>, N>&) -> EnumField<E&, N>;
template <typename S, std::size_t N>
ChoiceField(S&, const std::array<std::string_view, N>&) -> ChoiceField<S&, N>;
template <typename S>
PathField(S&) -> PathField<S&>;

/// Where a key lives and what it means, for messages and the comments of to_toml().
struct FieldInfo {
    std::string_view table;  ///< "grains"
    std::string_view key;    ///< "count"
    std::string_view doc;    ///< unit and meaning, one line
};

/// Calls `visit(info, field)` for every key, in file order. `field` is a reference to
/// the member (double, int, std::int64_t, std::uint64_t, bool, std::string) or an
/// EnumField / ChoiceField / PathField wrapping one. `C` is Config or const Config.
template <typename C, typename Visitor>
requires std::is_same_v<std::remove_const_t<C>, Config>
void visit_fields(C& c, Visitor&& visit) {
    auto& s = c.scenario;
    visit(FieldInfo{"scenario", "name", "run name (letters, digits, '-', '_', '.')"}, s.name);
    visit(FieldInfo{"scenario", "description", "one line for humans"}, s.description);
    visit(FieldInfo{"scenario", "seed", "seed of the one random generator (integer >= 0)"}, s.seed);
    visit(FieldInfo{"scenario", "steps", "planned total number of time steps"}, s.steps);

    auto& g = c.grains;
    visit(FieldInfo{"grains", "count", "N, number of mobile grains"}, g.count);
    visit(FieldInfo{"grains", "radius_m", "R, mean grain radius (m)"}, g.radius_m);
    visit(FieldInfo{"grains", "distribution", "radii: \"monodisperse\" or \"gaussian\""},
          EnumField{g.distribution, kDistributionNames});
    visit(FieldInfo{"grains", "radius_sigma_rel",
                    "gaussian: sigma/R, radii truncated at R +- 3 sigma"},
          g.radius_sigma_rel);
    visit(FieldInfo{"grains", "density_kg_m3", "rho (kg/m^3), m = 4/3 pi r^3 rho"},
          g.density_kg_m3);
    visit(FieldInfo{"grains", "inertia", "\"sphere\" (I = 2/5 m r^2) or \"disc\" (I = 1/2 m r^2)"},
          EnumField{g.inertia, kInertiaNames});
    visit(FieldInfo{"grains", "transverse_speed_m_s",
                    "v_t: initial v_y uniform in [-v_t, v_t] (m/s)"},
          g.transverse_speed_m_s);
    visit(FieldInfo{"grains", "angular_speed_rad_s", "initial omega uniform in [-w, w] (rad/s)"},
          g.angular_speed_rad_s);
    visit(FieldInfo{"grains", "initial_state",
                    "CSV or LAMMPS data file to start from; \"\": generate"},
          PathField{g.initial_state});

    auto& p = c.pipe;
    visit(FieldInfo{"pipe", "length_m", "L, periodic length along x (m)"}, p.length_m);
    visit(FieldInfo{"pipe", "width_m", "D, between the wall centre lines (m)"}, p.width_m);
    visit(FieldInfo{"pipe", "wall",
                    "\"rough\" (rows of fixed grains), \"flat\" (two lines) or \"none\""},
          EnumField{p.wall, kWallKindNames});
    visit(FieldInfo{"pipe", "wall_radius_m", "radius of the wall grains (m)"}, p.wall_radius_m);
    visit(FieldInfo{"pipe", "wall_spacing_min_m", "wall grain centre spacing, lower bound (m)"},
          p.wall_spacing_min_m);
    visit(FieldInfo{"pipe", "wall_spacing_max_m", "wall grain centre spacing, upper bound (m)"},
          p.wall_spacing_max_m);
    visit(FieldInfo{"pipe", "wall_rows_aligned", "both wall rows at the same x positions"},
          p.wall_rows_aligned);
    visit(
        FieldInfo{"pipe", "wall_mass", "\"infinite\" (m_eff = m_grain) or \"density\" (from rho)"},
        EnumField{p.wall_mass, kWallMassNames});

    auto& k = c.contact;
    visit(FieldInfo{"contact", "k_n", "Hertz constant k_N (N/m^1.5)"}, k.k_n);
    visit(FieldInfo{"contact", "gamma_n_per_s", "normal damping rate gamma_N (1/s), times m_eff"},
          k.gamma_n_per_s);
    visit(
        FieldInfo{"contact", "gamma_s_per_s", "tangential damping rate gamma_S (1/s), times m_eff"},
        k.gamma_s_per_s);
    visit(FieldInfo{"contact", "mu", "Coulomb friction coefficient"}, k.mu);
    visit(FieldInfo{"contact", "clamp_normal", "clamp F_N >= 0 (no attraction at separation)"},
          k.clamp_normal);
    visit(FieldInfo{"contact", "contact_point_arm",
                    "tangential lever arm r - xi/2 (exact angular momentum) instead of r"},
          k.contact_point_arm);
    visit(FieldInfo{"contact", "normal_model", "\"hertz\" (k_N xi^1.5) or \"linear\" (k xi)"},
          EnumField{k.normal_model, kNormalModelNames});
    visit(FieldInfo{"contact", "k_n_linear", "linear: spring constant k (N/m); 0 with e and t_c"},
          k.k_n_linear);
    visit(FieldInfo{"contact", "restitution", "linear: restitution e of every contact (0: unset)"},
          k.restitution);
    visit(FieldInfo{"contact", "contact_time_s", "linear: duration t_c of every contact (s)"},
          k.contact_time_s);
    visit(FieldInfo{"contact", "tangential_model",
                    "\"viscous_coulomb\" (the paper's) or \"spring_coulomb\" (with history)"},
          EnumField{k.tangential_model, kTangentialModelNames});
    visit(FieldInfo{"contact", "k_t_ratio",
                    "spring_coulomb: k_t over the normal contact stiffness dF_N/dxi"},
          k.k_t_ratio);
    visit(FieldInfo{"contact", "rolling_model", "\"none\" or \"spring_coulomb\" (with history)"},
          EnumField{k.rolling_model, kRollingModelNames});
    visit(FieldInfo{"contact", "k_roll", "rolling spring k_r (N/m)"}, k.k_roll);
    visit(FieldInfo{"contact", "gamma_roll_per_s", "rolling damping rate (1/s), times m_eff"},
          k.gamma_roll_per_s);
    visit(FieldInfo{"contact", "mu_roll", "rolling friction: F_r <= mu_roll |F_N|"}, k.mu_roll);

    auto& i = c.integration;
    visit(FieldInfo{"integration", "integrator", "\"gear\" (predictor-corrector) or \"verlet\""},
          EnumField{i.integrator, kIntegratorNames});
    visit(FieldInfo{"integration", "dt_s", "time step (s)"}, i.dt_s);
    visit(FieldInfo{"integration", "gravity_m_s2", "g, along +x (m/s^2)"}, i.gravity_m_s2);
    visit(FieldInfo{"integration", "skin_rel", "Verlet-list skin in units of R"}, i.skin_rel);

    auto& o = c.output;
    visit(FieldInfo{"output", "energies_every", "steps between rows of energies.csv"},
          o.energies_every);
    visit(FieldInfo{"output", "density_every", "steps between density-field rows"},
          o.density_every);
    visit(FieldInfo{"output", "density_bin_m", "density bin length along x (m)"}, o.density_bin_m);
    visit(FieldInfo{"output", "checkpoint_every", "steps between checkpoints (0: only at exit)"},
          o.checkpoint_every);
    visit(FieldInfo{"output", "snapshot_every",
                    "steps between particle snapshots in snapshots/ (0: off)"},
          o.snapshot_every);
    visit(FieldInfo{"output", "trajectory_every", "steps between trajectory frames (0: off)"},
          o.trajectory_every);
    visit(FieldInfo{"output", "trajectory_format",
                    "\"vtk\", \"lammps\", \"both\", \"h5md\" or \"all\""},
          ChoiceField{o.trajectory_format, kTrajectoryFormats});
    visit(FieldInfo{"output", "figures", "draw figures at the end of the run"}, o.figures);
    visit(FieldInfo{"output", "figure_format", "\"png\", \"svg\" or \"pdf\""},
          ChoiceField{o.figure_format, kFigureFormats});
}

/// The table names, in file order.
inline constexpr std::array<std::string_view, 6> kConfigTables{"scenario", "grains",      "pipe",
                                                               "contact",  "integration", "output"};

/// "grains.count" from table and key.
inline std::string dotted_key(const FieldInfo& info) {
    std::string k(info.table);
    k += '.';
    k += info.key;
    return k;
}

/// File spelling of an enum value.
template <typename E, std::size_t N>
std::string_view enum_name(E value, const std::array<EnumName<E>, N>& names) {
    for (const auto& n : names)
        if (n.value == value) return n.name;
    return "?";
}

}  // namespace granpipe
