// Jam detection on synthetic states with known grains at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "analysis/jam.hpp"
#include "core/error.hpp"
#include "core/random.hpp"

namespace ga = granpipe::analysis;

namespace {

/// Axial velocities of n grains: a fraction `resting` of them creeping (|v| < 0.02 m/s),
/// the others falling at 0.5-2 m/s.
std::vector<double> velocities(std::size_t n, double resting, std::uint64_t seed) {
    granpipe::Random rng(seed);
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i)
        v[i] = static_cast<double>(i) < resting * static_cast<double>(n) ? rng.uniform(-0.02, 0.02)
                                                                         : rng.uniform(0.5, 2.0);
    return v;
}

}  // namespace

TEST(Jam, RestingFractionAndRestSpeed) {
    EXPECT_NEAR(ga::rest_speed_m_s(9.81, 0.01), 0.1 * std::sqrt(2 * 9.81 * 0.01), 1e-15);
    EXPECT_NEAR(ga::rest_speed_m_s(9.81, 0.01), 0.0443, 1e-4);
    const double rest = ga::rest_speed_m_s(9.81, 0.01);
    EXPECT_DOUBLE_EQ(ga::resting_fraction(velocities(600, 0.79, 1), rest), 474.0 / 600.0);
    EXPECT_DOUBLE_EQ(ga::resting_fraction(velocities(600, 0.0, 2), rest), 0.0);
    EXPECT_DOUBLE_EQ(ga::resting_fraction(std::vector<double>{-0.05, 0.05, 0.0, -0.01}, rest), 0.5);
    EXPECT_DOUBLE_EQ(ga::resting_fraction(std::vector<double>{}, rest), 0.0);
}

TEST(Jam, ClogThatStaysIsAJamFromItsOnset) {
    // Starts at rest, flows, clogs progressively from 140,000 steps on and stays clogged
    // (the pattern of a poschel1992-gauss seed: 0.79 of the grains at rest at the end).
    const std::vector<std::int64_t> step{0,      20000,  40000,  60000,  80000, 100000,
                                         120000, 140000, 160000, 180000, 200000};
    const std::vector<double> f{1.0, 0.0, 0.01, 0.0, 0.04, 0.04, 0.17, 0.34, 0.51, 0.71, 0.79};
    const ga::JamDetection d = ga::detect_jam(step, f);
    EXPECT_TRUE(d.jammed);
    EXPECT_EQ(d.jammed_from_step, 160000);
    EXPECT_EQ(d.flowing_until_step, 140000);
    const nlohmann::json j = d;
    EXPECT_TRUE(j["jammed"].get<bool>());
}

TEST(Jam, FlowingRunsAndClogsThatBreakAreNotJams) {
    const std::vector<std::int64_t> step{0, 20000, 40000, 60000, 80000};
    // Flowing throughout (the start at rest does not count).
    const ga::JamDetection flowing = ga::detect_jam(step, std::vector<double>{1, 0, 0, 0.1, 0});
    EXPECT_FALSE(flowing.jammed);
    EXPECT_EQ(flowing.flowing_until_step, 80000);
    EXPECT_EQ(flowing.jammed_from_step, -1);
    // A clog at 40,000-60,000 steps that broke up again.
    const ga::JamDetection broke = ga::detect_jam(step, std::vector<double>{1, 0, 0.8, 0.9, 0.2});
    EXPECT_FALSE(broke.jammed);
    EXPECT_EQ(broke.flowing_until_step, 80000);
    // A clog that broke and formed again: the jam counts from the last onset.
    const ga::JamDetection again = ga::detect_jam(step, std::vector<double>{1, 0.9, 0.2, 0.6, 0.7});
    EXPECT_TRUE(again.jammed);
    EXPECT_EQ(again.jammed_from_step, 60000);
    EXPECT_EQ(again.flowing_until_step, 40000);
    // Never flowed: at rest from the start to the end.
    const ga::JamDetection never = ga::detect_jam(step, std::vector<double>{1, 0.9, 0.95, 1, 1});
    EXPECT_TRUE(never.jammed);
    EXPECT_EQ(never.jammed_from_step, 0);
    EXPECT_EQ(never.flowing_until_step, -1);
    // Exactly half at rest is jammed.
    EXPECT_TRUE(
        ga::detect_jam(std::vector<std::int64_t>{0, 10}, std::vector<double>{0, 0.5}).jammed);
}

TEST(Jam, BadInputIsAnInputError) {
    EXPECT_THROW(ga::detect_jam(std::vector<std::int64_t>{}, std::vector<double>{}),
                 granpipe::InputError);
    EXPECT_THROW(ga::detect_jam(std::vector<std::int64_t>{0, 1}, std::vector<double>{0}),
                 granpipe::InputError);
    EXPECT_THROW(ga::detect_jam(std::vector<std::int64_t>{5, 5}, std::vector<double>{0, 0}),
                 granpipe::InputError);
}
