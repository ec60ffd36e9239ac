// Blow-ups found, not written: a time step too long, damping unresolved, absurd speeds or
// gravity, contacts too soft. Each run stops within a few steps with exit status 4 and a
// message naming the step, the grain and the quantity; the outputs end at the last
// healthy state (no row of a bad state in any table), a checkpoint from before is kept,
// and the physics warnings that predicted it are still printed.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_run_util.hpp"
#include "io/csv_table.hpp"

namespace granpipe::testing {
namespace {

struct Case {
    std::string set;                 ///< the --set that blows the run up
    std::vector<std::string> words;  ///< in the message
    int last_step;                   ///< the run is caught by this step
    bool warned;                     ///< a physics warning predicts it
};

/// Runs the case and checks the blow-up's report and what it left behind.
void expect_blow_up(const Case& c) {
    ScratchDir dir;
    const CliResult r =
        run_cli("run --steps 200000 --set " + c.set + " --out r" + kQuiet, dir.path());
    ASSERT_EQ(r.status, 4) << c.set << ": " << r.output;
    for (const auto& w : c.words) EXPECT_NE(r.output.find(w), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("warning") != std::string::npos, c.warned) << r.output;

    const auto s = nlohmann::json::parse(read_text(dir / "r" / "summary.json"));
    EXPECT_EQ(s["status"], "blew_up");
    const std::int64_t good = s["steps"].get<std::int64_t>();
    EXPECT_LE(good, c.last_step) << c.set;
    EXPECT_FALSE(fs::exists(dir / "r" / "final.csv"));
    // Every table finished, no row after the last healthy state, every number finite.
    for (const char* table : {"energies.csv", "density.csv", "profile.csv", "windows.csv"}) {
        ASSERT_TRUE(fs::exists(dir / "r" / table)) << table;
        const NumericTable t = read_numeric_csv(dir / "r" / table);
        ASSERT_FALSE(t.rows.empty()) << table;
        EXPECT_LE(t.rows.back()[0], static_cast<double>(good)) << table;
        for (const auto& row : t.rows)
            for (double v : row) ASSERT_TRUE(std::isfinite(v)) << table << " step " << row[0];
    }
    EXPECT_LE(read_checkpoint(dir / "r" / "checkpoint.bin").step, good);
    EXPECT_NE(r.output.find("the last healthy state"), std::string::npos) << r.output;
}

TEST(CliBlowUp, TimeStepFarTooLong) {
    expect_blow_up({"integration.dt_s=1e-3", {"step 1", "grain", "outside the pipe"}, 200, true});
}

TEST(CliBlowUp, TimeStepTooLong) {
    expect_blow_up({"integration.dt_s=1e-4", {"step 14", "grain"}, 2000, true});
}

TEST(CliBlowUp, TransverseSpeedAbsurd) {
    // The largest speed the validation lets through (R / dt: a radius per step) carries
    // grains through the wall before the contacts can stop them.
    expect_blow_up(
        {"grains.transverse_speed_m_s=1000", {"step 100:", "outside the pipe", "y = "}, 0, false});
}

TEST(CliBlowUp, GravityAbsurd) {
    // The first step's positions run away: that step is the call's last, and the check
    // right after it names it.
    expect_blow_up({"integration.gravity_m_s2=1e200", {"step 1:", "grain"}, 0, false});
}

TEST(CliBlowUp, DampingUnresolved) {
    expect_blow_up({"contact.gamma_n_per_s=3e5", {"grain", "outside the pipe"}, 15000, true});
}

TEST(CliBlowUp, ContactsTooSoft) {
    expect_blow_up({"contact.k_n=1e-3",
                    {"grain", "overlap", "times the smaller radius (at most 0.5)"},
                    19000,
                    false});
}

}  // namespace
}  // namespace granpipe::testing
