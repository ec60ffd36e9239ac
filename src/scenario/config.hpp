// The resolved parameters of one run: every number of docs/model.md, in SI units.
// A scenario file (TOML) maps one-to-one onto these structs; see docs/config.md for
// every key, its unit, default and allowed range. Defaults are the paper's run.
#pragma once

#include <cstdint>
#include <string>

#include "integrate/integrator_kind.hpp"
#include "physics/contact_law.hpp"
#include "scenario/config_sources.hpp"

namespace granpipe {

enum class RadiusDistribution { Monodisperse, Gaussian };
enum class InertiaShape { Sphere, Disc };   ///< I = 2/5 m r^2  or  1/2 m r^2
enum class WallKind { Rough, Flat, None };  ///< rows of fixed spheres, two lines, or none
enum class WallMass { Infinite, Density };  ///< m_eff = m_grain, or from rho

struct ScenarioInfo {
    std::string name = "poschel1992";
    std::string description =
        "Poschel (1992): 600 grains in a rough periodic pipe, L = 666 R, D = 5 R";
    std::uint64_t seed = 1;
    std::int64_t steps = 200000;  ///< planned total number of time steps

    bool operator==(const ScenarioInfo&) const = default;
};

struct GrainConfig {
    int count = 600;         ///< N, mobile grains
    double radius_m = 0.01;  ///< R, mean radius (m)
    RadiusDistribution distribution = RadiusDistribution::Monodisperse;
    double radius_sigma_rel = 0.1;  ///< Gaussian: sigma / R (truncated at 3 sigma)
    double density_kg_m3 = 1.0;     ///< rho; m = 4/3 pi r^3 rho
    InertiaShape inertia = InertiaShape::Sphere;
    double transverse_speed_m_s = 0.01;  ///< v_t: initial v_y uniform in [-v_t, v_t]
    double angular_speed_rad_s = 1.0;    ///< initial omega uniform in [-w, w]
    std::string initial_state;           ///< CSV or LAMMPS data file; empty: generate

    bool operator==(const GrainConfig&) const = default;
};

struct PipeConfig {
    double length_m = 6.66;  ///< L, periodic length along x (m)
    double width_m = 0.05;   ///< D, between the wall centre lines (m)
    WallKind wall = WallKind::Rough;
    double wall_radius_m = 0.01 / 3.0;   ///< wall grain radius, R/3 (m)
    double wall_spacing_min_m = 0.0075;  ///< wall grain centre spacing, lower bound (m)
    double wall_spacing_max_m = 0.013;   ///< wall grain centre spacing, upper bound (m)
    bool wall_rows_aligned = true;       ///< both rows at the same x positions
    WallMass wall_mass = WallMass::Infinite;

    bool operator==(const PipeConfig&) const = default;
};

struct ContactConfig {
    double k_n = 1e5;                ///< Hertz constant k_N (N/m^1.5)
    double gamma_n_per_s = 3e3;      ///< normal damping rate gamma_N (1/s), times m_eff
    double gamma_s_per_s = 3e3;      ///< tangential damping rate gamma_S (1/s), times m_eff
    double mu = 0.5;                 ///< Coulomb coefficient
    bool clamp_normal = false;       ///< clamp F_N >= 0 (no attraction at separation)
    bool contact_point_arm = false;  ///< torque arm r_i - xi/2 instead of r_i (conserves L)
    NormalModel normal_model = NormalModel::Hertz;  ///< "hertz" (N1) or "linear" (N2)
    double k_n_linear = 0.0;      ///< linear: spring constant (N/m); 0 with e and t_c
    double restitution = 0.0;     ///< linear: restitution e in (0, 1]; 0: not used
    double contact_time_s = 0.0;  ///< linear: contact duration t_c (s); 0: not used
    TangentialModel tangential_model = TangentialModel::ViscousCoulomb;  ///< T1 or T2
    double k_t_ratio = 0.8;  ///< spring_coulomb: k_t over the normal contact stiffness
    RollingModel rolling_model = RollingModel::None;  ///< none or R1
    double k_roll = 0.0;                              ///< rolling spring (N/m)
    double gamma_roll_per_s = 0.0;                    ///< rolling damping rate (1/s), times m_eff
    double mu_roll = 0.0;                             ///< rolling friction: F_r <= mu_roll |F_N|

    bool operator==(const ContactConfig&) const = default;
};

struct IntegrationConfig {
    IntegratorKind integrator = IntegratorKind::Gear;
    double dt_s = 1e-5;          ///< time step (s)
    double gravity_m_s2 = 9.81;  ///< g, along +x (m/s^2)
    double skin_rel = 0.2;       ///< Verlet-list skin in units of R

    bool operator==(const IntegrationConfig&) const = default;
};

struct OutputConfig {
    int energies_every = 100;               ///< steps between rows of energies.csv
    int density_every = 1000;               ///< steps between density-field rows
    double density_bin_m = 0.02;            ///< density bin length along x (m), 2R
    std::int64_t checkpoint_every = 50000;  ///< steps between checkpoints (0: only at exit)
    std::int64_t snapshot_every = 20000;    ///< steps between particle snapshots (0: off)
    int trajectory_every = 0;               ///< steps between trajectory frames (0: off)
    std::string trajectory_format = "vtk";  ///< "vtk", "lammps", "both", "h5md" or "all"
    bool figures = true;                    ///< draw figures at the end of the run
    std::string figure_format = "png";      ///< "png", "svg" or "pdf"

    bool operator==(const OutputConfig&) const = default;
};

struct Config {
    ScenarioInfo scenario;
    GrainConfig grains;
    PipeConfig pipe;
    ContactConfig contact;
    IntegrationConfig integration;
    OutputConfig output;

    /// Where each key's value came from (file:line, --set, built-in), for error
    /// messages of validate(). Not part of the value: operator== ignores it.
    ConfigSources sources;

    /// Equal when every parameter is equal; `sources` is deliberately not compared.
    bool operator==(const Config& other) const {
        return scenario == other.scenario && grains == other.grains && pipe == other.pipe &&
               contact == other.contact && integration == other.integration &&
               output == other.output;
    }
};

}  // namespace granpipe
