// validate(): every range check, located at the offending key's file and line;
// collect_warnings(): the time-step and damping warnings.
#include "scenario/config_validate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <vector>

#include "scenario/config_fields.hpp"
#include "scenario/config_loader.hpp"
#include "setup/system_builder.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

using test::input_error;

std::string validation_error(const std::string& toml) {
    return input_error([&] { validate(load_config_string(toml, "scen.toml")); });
}

struct RangeCase {
    std::string toml;      // the offending key is on line 2
    std::string expected;  // the whole message
};

class RangeCheck : public ::testing::TestWithParam<RangeCase> {};

TEST_P(RangeCheck, NamesFileLineKeyAndValue) {
    EXPECT_EQ(validation_error(GetParam().toml), GetParam().expected);
}

// One refused value (at least) of every numeric key, and the other rules.
const std::vector<RangeCase> kRangeCases{
    RangeCase{"[scenario]\nname = \"a b\"\n",
              "scen.toml:2: 'scenario.name' must be a non-empty name of at most 100 letters, "
              "digits, '-', '_', '.' (got \"a b\")"},
    RangeCase{"[scenario]\nname = \"\"\n",
              "scen.toml:2: 'scenario.name' must be a non-empty name of at most 100 letters, "
              "digits, '-', '_', '.' (got \"\")"},
    RangeCase{"[scenario]\ndescription = \"two\\nlines\"\n",
              "scen.toml:2: 'scenario.description' must be one line without control "
              "characters (got 9 characters)"},
    RangeCase{"[scenario]\nsteps = -1\n",
              "scen.toml:2: 'scenario.steps' must be in [0, 1000000000000000] (got -1)"},
    RangeCase{"[grains]\ncount = 0\n", "scen.toml:2: 'grains.count' must be >= 1 (got 0)"},
    RangeCase{"[grains]\nradius_m = 0\n", "scen.toml:2: 'grains.radius_m' must be > 0 (got 0)"},
    RangeCase{"[grains]\nradius_sigma_rel = 0.31\n",
              "scen.toml:2: 'grains.radius_sigma_rel' must be in [0, 0.3] (got 0.31)"},
    RangeCase{"[grains]\nradius_sigma_rel = -0.01\n",
              "scen.toml:2: 'grains.radius_sigma_rel' must be in [0, 0.3] (got -0.01)"},
    RangeCase{"[grains]\ndensity_kg_m3 = -1\n",
              "scen.toml:2: 'grains.density_kg_m3' must be > 0 (got -1)"},
    RangeCase{"[grains]\ndensity_kg_m3 = 1e-300\n",
              "scen.toml:2: 'grains.radius_m' = 0.01 m and 'grains.density_kg_m3' = 1e-300 "
              "give grain masses (smallest 4.188790204786391e-306 kg) a double cannot hold"},
    RangeCase{"[grains]\ntransverse_speed_m_s = -1\n",
              "scen.toml:2: 'grains.transverse_speed_m_s' must be in [0, smallest radius / "
              "integration.dt_s = 1000] m/s (got -1)"},
    RangeCase{"[grains]\ntransverse_speed_m_s = 1e6\n",
              "scen.toml:2: 'grains.transverse_speed_m_s' must be in [0, smallest radius / "
              "integration.dt_s = 1000] m/s (got 1000000)"},
    RangeCase{"[grains]\nangular_speed_rad_s = -1\n",
              "scen.toml:2: 'grains.angular_speed_rad_s' must be in [0, 1 rad / "
              "integration.dt_s = 100000] rad/s (got -1)"},
    RangeCase{"[grains]\nradius_m = inf\n",
              "scen.toml:2: 'grains.radius_m' must be a finite number (got inf)"},
    RangeCase{"[contact]\nmu = nan\n",
              "scen.toml:2: 'contact.mu' must be a finite number (got nan)"},
    RangeCase{"[pipe]\nlength_m = -6.66\n",
              "scen.toml:2: 'pipe.length_m' must be in (0, 1e+09 grains.radius_m = 1e+07] m "
              "(got -6.66)"},
    RangeCase{"[pipe]\nlength_m = 2e7\n",
              "scen.toml:2: 'pipe.length_m' must be in (0, 1e+09 grains.radius_m = 1e+07] m "
              "(got 20000000)"},
    RangeCase{"[pipe]\nlength_m = 0.03\n",
              "scen.toml:2: 'pipe.length_m' must be > 4 times the largest grain radius = "
              "0.04 m (a grain must not touch its own periodic image) (got 0.03)"},
    RangeCase{"[pipe]\nwidth_m = 1e8\n",
              "scen.toml:2: 'pipe.width_m' must be <= 20000 grains.radius_m = 200 m (got "
              "100000000)"},
    RangeCase{"[pipe]\nwall_radius_m = 0\n",
              "scen.toml:2: 'pipe.wall_radius_m' must be > 0 (got 0)"},
    RangeCase{"[pipe]\nwall_spacing_min_m = 0\n",
              "scen.toml:2: 'pipe.wall_spacing_min_m' must be > 0 (got 0)"},
    RangeCase{"[pipe]\nwall_spacing_max_m = 0.007\n",
              "scen.toml:2: 'pipe.wall_spacing_max_m' must be >= 'pipe.wall_spacing_min_m' = "
              "0.0075 (got 0.007)"},
    RangeCase{"[contact]\nk_n = 0\n", "scen.toml:2: 'contact.k_n' must be > 0 (got 0)"},
    RangeCase{"[contact]\ngamma_n_per_s = -1\n",
              "scen.toml:2: 'contact.gamma_n_per_s' must be >= 0 (got -1)"},
    RangeCase{"[contact]\ngamma_s_per_s = -1\n",
              "scen.toml:2: 'contact.gamma_s_per_s' must be >= 0 (got -1)"},
    RangeCase{"[contact]\nmu = -0.5\n", "scen.toml:2: 'contact.mu' must be >= 0 (got -0.5)"},
    RangeCase{"[contact]\nnormal_model = \"linear\"\nk_n_linear = -1\n",
              "scen.toml:3: 'contact.k_n_linear' must be >= 0 (got -1)"},
    RangeCase{"[contact]\nnormal_model = \"linear\"\nrestitution = 1.5\ncontact_time_s = 1e-4\n",
              "scen.toml:3: 'contact.restitution' must be in (0, 1] (got 1.5)"},
    RangeCase{"[contact]\nnormal_model = \"linear\"\nrestitution = 0.5\ncontact_time_s = -1\n",
              "scen.toml:4: 'contact.contact_time_s' must be > 0 (got -1)"},
    RangeCase{"[contact]\nnormal_model = \"linear\"\nrestitution = 0.5\n",
              "scen.toml: 'contact.contact_time_s' must be > 0 with 'contact.restitution' (got 0)"},
    RangeCase{"[contact]\nnormal_model = \"linear\"\n",
              "scen.toml:2: contact.normal_model = \"linear\" needs a stiffness: "
              "'contact.k_n_linear' > 0, or 'contact.restitution' with 'contact.contact_time_s'"},
    RangeCase{"[contact]\nnormal_model = \"linear\"\nk_n_linear = 1e3\nrestitution = 0.5\n"
              "contact_time_s = 1e-4\n",
              "scen.toml:3: contact.normal_model = \"linear\" takes 'contact.k_n_linear' or "
              "'contact.restitution' with 'contact.contact_time_s', not both"},
    RangeCase{
        "[contact]\nk_n_linear = 1e3\n",
        "scen.toml:2: 'contact.k_n_linear', 'contact.restitution' and 'contact.contact_time_s' "
        "belong to contact.normal_model = \"linear\" (the Hertz law uses 'contact.k_n')"},
    RangeCase{"[contact]\ntangential_model = \"spring_coulomb\"\nk_t_ratio = 0\n",
              "scen.toml:3: 'contact.k_t_ratio' must be in (0, 1] (got 0)"},
    RangeCase{"[contact]\nk_t_ratio = 1.5\n",
              "scen.toml:2: 'contact.k_t_ratio' must be in (0, 1] (got 1.5)"},
    RangeCase{"[contact]\nrolling_model = \"spring_coulomb\"\nk_roll = -1\n",
              "scen.toml:3: 'contact.k_roll' must be >= 0 (got -1)"},
    RangeCase{"[contact]\nrolling_model = \"spring_coulomb\"\n",
              "scen.toml: 'contact.k_roll' must be > 0 with contact.rolling_model = "
              "\"spring_coulomb\" (got 0)"},
    RangeCase{"[contact]\nrolling_model = \"spring_coulomb\"\nk_roll = 10\ngamma_roll_per_s = -1\n",
              "scen.toml:4: 'contact.gamma_roll_per_s' must be >= 0 (got -1)"},
    RangeCase{"[contact]\nrolling_model = \"spring_coulomb\"\nk_roll = 10\nmu_roll = -0.1\n",
              "scen.toml:4: 'contact.mu_roll' must be >= 0 (got -0.1)"},
    RangeCase{"[contact]\nmu_roll = 0.1\n",
              "scen.toml:2: 'contact.k_roll', 'contact.gamma_roll_per_s' and 'contact.mu_roll' "
              "belong to contact.rolling_model = \"spring_coulomb\""},
    RangeCase{"[contact]\ntangential_model = \"sticky\"\n",
              "scen.toml:2: 'contact.tangential_model' must be one of \"viscous_coulomb\", "
              "\"spring_coulomb\" (got string \"sticky\")"},
    RangeCase{"[integration]\ndt_s = -1e-5\n",
              "scen.toml:2: 'integration.dt_s' must be in [1e-15, 1] s (got -1e-05)"},
    RangeCase{"[integration]\ndt_s = 1e-300\n",
              "scen.toml:2: 'integration.dt_s' must be in [1e-15, 1] s (got 1e-300)"},
    RangeCase{"[integration]\ngravity_m_s2 = inf\n",
              "scen.toml:2: 'integration.gravity_m_s2' must be a finite number (got inf)"},
    RangeCase{"[integration]\nskin_rel = 0\n",
              "scen.toml:2: 'integration.skin_rel' must be in (0, 5] (got 0)"},
    RangeCase{"[integration]\nskin_rel = 1e6\n",
              "scen.toml:2: 'integration.skin_rel' must be in (0, 5] (got 1000000)"},
    RangeCase{"[output]\nenergies_every = 0\n",
              "scen.toml:2: 'output.energies_every' must be >= 1 (got 0)"},
    RangeCase{"[output]\ndensity_every = 0\n",
              "scen.toml:2: 'output.density_every' must be >= 1 (got 0)"},
    RangeCase{"[output]\ndensity_bin_m = 0\n",
              "scen.toml:2: 'output.density_bin_m' must be in (0, pipe.length_m = 6.66] (got 0)"},
    RangeCase{"[output]\ndensity_bin_m = 7\n",
              "scen.toml:2: 'output.density_bin_m' must be in (0, pipe.length_m = 6.66] (got 7)"},
    RangeCase{"[output]\ndensity_bin_m = 1.55e-9\n",
              "scen.toml:2: 'output.density_bin_m' = 1.55e-09 m cuts the pipe into "
              "4.297e+09 bins, more than 1e+06: it must be >= pipe.length_m / 1e+06 = "
              "6.66e-06 m"},
    RangeCase{"[output]\ncheckpoint_every = -1\n",
              "scen.toml:2: 'output.checkpoint_every' must be >= 0 (got -1)"},
    RangeCase{"[output]\nsnapshot_every = -1\n",
              "scen.toml:2: 'output.snapshot_every' must be >= 0 (got -1)"},
    RangeCase{"[output]\ntrajectory_every = -1\n",
              "scen.toml:2: 'output.trajectory_every' must be >= 0 (got -1)"}};

INSTANTIATE_TEST_SUITE_P(EveryKey, RangeCheck, ::testing::ValuesIn(kRangeCases));

TEST(Validate, DefaultsAreValid) {
    EXPECT_NO_THROW(validate(Config{}));
}

TEST(Validate, BuiltInValuesNameTheBuiltInSource) {
    Config c;
    c.grains.count = 0;
    EXPECT_EQ(input_error([&] { validate(c); }),
              "built-in defaults: 'grains.count' must be >= 1 (got 0)");
}

TEST(Validate, ProgrammaticBadChoiceStrings) {
    Config c;
    c.output.trajectory_format = "xyz";
    EXPECT_EQ(input_error([&] { validate(c); }),
              "built-in defaults: 'output.trajectory_format' must be one of \"vtk\", \"lammps\", "
              "\"both\", \"h5md\", \"all\" (got \"xyz\")");
}

TEST(Validate, PipeTooNarrowForAGrain) {
    // 2 * 0.01/3 + 2 * 0.01 = 0.02667 m
    EXPECT_EQ(validation_error("[pipe]\nwidth_m = 0.026\n"),
              "scen.toml:2: 'pipe.width_m' must be > 2 * wall radius + 2 * largest grain radius "
              "= 0.02666666666666667 m so that a grain fits (got 0.026)");
    // The largest Gaussian grain (R + 3 sigma) counts, and the blame goes to the key
    // the file set.
    const std::string m = validation_error(
        "[pipe]\nwidth_m = 0.03\n[grains]\ndistribution = \"gaussian\"\nradius_sigma_rel = 0.3\n");
    EXPECT_EQ(m.rfind("scen.toml:2: 'pipe.width_m' must be >", 0), 0u) << m;
    const std::string blamed = validation_error("[grains]\n\nradius_m = 0.05\n");
    EXPECT_EQ(blamed.rfind("scen.toml:3: 'pipe.width_m' must be >", 0), 0u) << blamed;
}

TEST(Validate, FlatWallNeedsOnlyRoomForTheGrain) {
    EXPECT_NO_THROW(validate(load_config_string(
        "[pipe]\nwall = \"flat\"\nwidth_m = 0.021\nwall_spacing_max_m = 1\n[grains]\ncount = 100\n",
        "scen.toml")));
}

TEST(Validate, WallSpacings) {
    EXPECT_EQ(validation_error("[pipe]\nwall_spacing_max_m = 0.007\n"),
              "scen.toml:2: 'pipe.wall_spacing_max_m' must be >= 'pipe.wall_spacing_min_m' = "
              "0.0075 (got 0.007)");
    // 2 (R/3 + R) = 0.026666... m
    EXPECT_EQ(validation_error("[pipe]\nwall_spacing_max_m = 0.027\n"),
              "scen.toml:2: 'pipe.wall_spacing_max_m' must be < 2 * (wall radius + smallest "
              "grain radius) = 0.02666666666666667 m so that no grain passes through the wall "
              "(got 0.027)");
    // Smaller Gaussian grains shrink the allowed gap: 2 (R/3 + 0.7 R) = 0.02067 m.
    const std::string m = validation_error(
        "[grains]\ndistribution = \"gaussian\"\nradius_sigma_rel = 0.1\n[pipe]\n"
        "wall_spacing_max_m = 0.021\n");
    EXPECT_EQ(m.rfind("scen.toml:5: 'pipe.wall_spacing_max_m' must be < 2 * (wall radius + "
                      "smallest grain radius) = 0.020666666666666667 m",
                      0),
              0u)
        << m;
    // 5 spacings reach 0.0395 m at most, 6 need 0.042 m at least.
    EXPECT_EQ(validation_error("[pipe]\nlength_m = 0.041\nwall_spacing_min_m = 0.007\n"
                               "wall_spacing_max_m = 0.0079\n[output]\ndensity_bin_m = 0.01\n"
                               "[grains]\ncount = 1\n"),
              "scen.toml:2: 'pipe.length_m' = 0.041 m cannot be divided into wall grain "
              "spacings in [0.007, 0.0079] m");
}

TEST(Validate, MoreGrainsThanFit) {
    // The one rule is the initial lane packing's (geometry/grain_placement.hpp): with the
    // defaults two lanes of 331 and 330 grains; the same number the packing reports.
    EXPECT_NO_THROW(validate(load_config_string("[grains]\ncount = 661\n", "scen.toml")));
    EXPECT_EQ(validation_error("[grains]\ncount = 662\n"),
              "scen.toml:2: 'grains.count' = 662: more grains than the initial lane packing fits "
              "into the pipe; at most 661 fit");
    EXPECT_EQ(validation_error("[grains]\ncount = 826\n"),
              "scen.toml:2: 'grains.count' = 826: more grains than the initial lane packing fits "
              "into the pipe; at most 661 fit");
    Config c;
    c.grains.count = 661;
    EXPECT_NO_THROW(generate_particles(c));
    c.grains.count = 662;
    const std::string placed = input_error([&] { generate_particles(c); });
    EXPECT_NE(placed.find("at most 661 fit"), std::string::npos) << placed;
}

TEST(Validate, TheCountOfAStateFileIsNotTheScenariosToCheck) {
    // grains.count is replaced by the file's (checked as geometry when the run is built).
    test::ScratchDir dir;
    const auto state = dir.write("s.csv", "x,y,radius\n1,0.02,0.01\n");
    EXPECT_NO_THROW(validate(load_config_string(
        "[grains]\ncount = 100000\ninitial_state = \"" + state.string() + "\"\n", "scen.toml")));
}

TEST(Validate, TooManyGrainsForTheMachine) {
    Config c;
    c.grains.count = 2000;
    c.pipe.length_m = 6.66 * 4;
    EXPECT_EQ(input_error([&] {
                  validate(c, FileChecks::Check, AvailableMemory{1 << 20, "test"});
              }),
              "built-in defaults: 'grains.count' = 2000 in 'pipe.length_m' = 26.64 m needs about "
              "20909016 bytes (20.9 MB: "
              "2000 grains, 7106 wall grains), more than the 1048576 bytes (1.05 MB) this "
              "machine has available (test)");
}

TEST(Validate, ACheckpointsConfigSkipsTheFileCheck) {
    Config c;
    c.grains.initial_state = "/no/such/state.csv";
    EXPECT_NO_THROW(validate(c, FileChecks::Skip));
    EXPECT_THROW(validate(c), InputError);
}

TEST(Validate, EveryNumericKeyHasARangeCase) {
    // Each numeric key of config_fields.hpp appears in a refused case above (the
    // range checks are complete: a key added without one fails here).
    std::string cases;
    for (const RangeCase& r : kRangeCases) cases += r.expected;
    std::vector<std::string> missing;
    const Config defaults;
    visit_fields(defaults, [&]<typename F>(const FieldInfo& info, F&&) {
        if constexpr (std::is_arithmetic_v<std::remove_cvref_t<F>> &&
                      !std::is_same_v<std::remove_cvref_t<F>, bool>) {
            const std::string key = dotted_key(info);
            if (key != "scenario.seed" && cases.find("'" + key + "'") == std::string::npos)
                missing.push_back(key);
        }
    });
    EXPECT_TRUE(missing.empty()) << ::testing::PrintToString(missing);
}

TEST(Validate, MissingInitialStateFile) {
    EXPECT_EQ(validation_error("[grains]\ninitial_state = \"/no/such/state.csv\"\n"),
              "scen.toml:2: 'grains.initial_state': no such file '/no/such/state.csv'");
}

TEST(Warnings, DefaultsResolveContactsAndDamping) {
    EXPECT_TRUE(collect_warnings(Config{}).empty());
}

// Independent oracle for t_c: integrate the elastic Hertz two-body problem
// m_eff xi'' = -k xi^1.5 from xi = 0, xi' = v until xi returns to 0.
double integrated_contact_time(double m_eff, double k, double v) {
    const double h = 1e-9;
    double xi = 0.0, rate = v, t = 0.0;
    do {
        const double a = -k * std::pow(std::max(xi, 0.0), 1.5) / m_eff;
        rate += 0.5 * h * a;
        xi += h * rate;
        const double a2 = -k * std::pow(std::max(xi, 0.0), 1.5) / m_eff;
        rate += 0.5 * h * a2;
        t += h;
    } while (xi > 0.0);
    return t;
}

TEST(Warnings, TypicalContactTimeMatchesTheTwoBodyProblem) {
    const Config c;
    const double m = 4.0 / 3.0 * M_PI * std::pow(c.grains.radius_m, 3) * c.grains.density_kg_m3;
    const double expected = integrated_contact_time(m / 2.0, c.contact.k_n, 1.0);
    EXPECT_NEAR(typical_contact_time_s(c), expected, 1e-3 * expected);
    EXPECT_NEAR(typical_contact_time_s(c), 1.73e-4, 0.01e-4);  // docs/model.md: about 18 steps
}

TEST(Warnings, CoarseTimeStep) {
    Config c;
    c.integration.dt_s = 2e-5;  // 8.6 steps per contact
    const auto w = collect_warnings(c);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("'integration.dt_s' = 2e-05 s"), std::string::npos) << w[0];
    EXPECT_NE(w[0].find("8.6 steps"), std::string::npos) << w[0];
    c.integration.dt_s = 1.7e-5;  // 10.2 steps
    EXPECT_TRUE(collect_warnings(c).empty());
}

TEST(Warnings, SmallGaussianGrainsShortenTheContact) {
    Config c;
    c.grains.distribution = RadiusDistribution::Gaussian;
    c.grains.radius_sigma_rel = 0.3;  // smallest grain 0.1 R
    EXPECT_EQ(collect_warnings(c).size(), 1u);
}

TEST(Warnings, StiffDamping) {
    Config c;
    c.contact.gamma_n_per_s = 2e4;
    c.contact.gamma_s_per_s = 1e4;
    auto w = collect_warnings(c);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("'contact.gamma_n_per_s'"), std::string::npos) << w[0];
    c.contact.gamma_s_per_s = 1.1e4;
    w = collect_warnings(c);
    ASSERT_EQ(w.size(), 2u);
    EXPECT_NE(w[1].find("'contact.gamma_s_per_s'"), std::string::npos) << w[1];
}

}  // namespace
}  // namespace granpipe
