// Results files as structs: each struct written and read back gives the same JSON (one
// serialisation, both ways), and a document that lacks a key, has it renamed or holds a
// value of the wrong type is refused naming the file and the key, never read as a default.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "run/analysis_json.hpp"
#include "run/compare_json.hpp"
#include "run/ensemble_json.hpp"
#include "run/result_file.hpp"
#include "run/run_data.hpp"
#include "run/summary_json.hpp"
#include "run/twin_json.hpp"
#include "scenario/config_writer.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

namespace ga = granpipe::analysis;
using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Written, parsed and read back, `value` writes the same text again.
template <typename T>
void expect_round_trip(const T& value) {
    const std::string text = json(value).dump(1);
    const T back = result_from_json<T>(json::parse(text), "result.json");
    EXPECT_EQ(json(back).dump(1), text);
}

/// `value` as its file holds it.
template <typename T>
json written(const T& value) {
    return json::parse(json(value).dump());
}

/// The InputError message of reading `document` as a T.
template <typename T>
std::string refusal(const json& document) {
    return test::input_error([&] { (void)result_from_json<T>(document, "result.json"); });
}

ga::SampleSummary sample(double first) {
    const std::vector<double> x{first, first + 1.0, first + 3.0};
    return ga::summarise_sample(x);
}

PlugsSection plugs() {
    PlugsSection p;
    p.criterion.threshold = 0.69;
    p.criterion.dense_packing_phi = 0.725;
    p.criterion.text = "dense";
    p.first_sample = {0, 0, 0.653};
    p.samples = 36;
    p.count_per_sample = sample(1.0);
    p.length_m = sample(0.06);
    p.last_sample.step = 60000;
    p.last_sample.plugs = {{1.5, 0.06, 7.2, 0.74, 1.9, 3}, {4.0, 0.04, 5.0, 0.73, {}, {}}};
    p.tracking.n_tracks = 1;
    p.tracking.tracks = {{3, 0.25, 0.6, 36, 0.35, 1.9, true, "start", "end"}};
    p.tracking.events = {{"merge", 41000, 0.41, 2.5, 2}};
    p.tracking.n_merges = 1;
    p.tracking.plug_velocity_m_s = kNaN;  // no links: written as null, read as NaN
    p.tracking.lifetime_s_all = sample(0.35);
    p.velocity.com_m_s = 1.46;
    p.velocity.pattern_m_s.n = 2;
    p.velocity.pattern_m_s.median = 1.63;
    p.velocity.pattern_m_s.ridge.lag_s = {0.01, 0.2};
    p.events.merges = 1;
    return p;
}

DistancesSection distances() {
    DistancesSection d;
    d.n = 3;
    d.pipe_length_m = 6.66;
    d.values_m = std::vector<double>{0.5, 1.2, 4.96};
    d.log_histogram = ga::LogHistogram{{0.4, 1.0, 5.0}, {0.63, 2.2}, {1, 2}, {0.8, 0.5}};
    ga::PowerLawAnalysis fit;
    fit.power_law.alpha = 2.1;
    fit.power_law.n_tail = 2;
    fit.goodness_of_fit.p_value = 0.3;
    fit.truncated_vs_plain.log_likelihood_ratio = 0.25;
    fit.vs_lognormal.favoured = "lognormal";
    fit.verdict = "plausible_but_not_unique";
    d.fit = fit;
    d.decorrelation = {"first lag", 4, 4000, true};
    d.summary_m = sample(0.5);
    d.threshold_scan.bootstrap = 200;
    d.threshold_scan.rows.push_back(
        {0.9, 0.65, 2.5, 90, ScanFit{"rejected", 2.0, 0.3, 60, 1.2, 0.01, "power_law", "none"}});
    d.threshold_scan.rows.push_back(
        {0.975, 0.71, 0.5, 12, Section<ScanFit>::unavailable("12 distances")});
    return d;
}

AnalysisReport report() {
    AnalysisReport r;
    r.granpipe_version = "0.1.0";
    r.run = {"runs/x", "poschel1992",  7,    60000, 1e-5,   600,
             0.01,     "monodisperse", 6.66, 0.05,  0.0433, 0.0025};
    r.options.scan_dense_fractions = {0.9, 0.95};
    r.options.bootstrap_seed = 20090661;
    auto flow =
        extended<FlowSection>(ga::JamDetection{{20000, 60000}, {0.1, 0.2}, false, -1, -1, 0.5});
    flow.criterion = "flowing";
    r.flow = flow;
    auto transition = extended<TransitionSection>(ga::Transition{});
    transition.departed = true;
    transition.peak_step = 25000;
    transition.plateau_rot_over_kin.mean = kNaN;
    transition.first_contact_step = 1200;
    r.transition = transition;
    r.regime = {25000, 60000, "at or after the peak"};
    r.plugs = plugs();
    r.distances = distances();
    auto spatial = extended<SpatialSection>(ga::SpatialSpectrum{});
    spatial.mode = {0, 1, 2};
    spatial.wavelength_m = {std::numeric_limits<double>::infinity(), 6.66, 3.33};
    spatial.test = "F test";
    r.spatial_spectrum = spatial;
    TimeSpectrumSection t;
    t.psd.frequency_hz = {0.0, 1.0};
    t.local_slope.alpha = {1.2};
    auto slope = extended<SlopeFit>(ga::SpectralSlope{});
    slope.alpha = 1.3;
    slope.range_method = "automatic";
    t.slope = slope;
    t.vs_four_thirds = ga::FourThirdsTest{true, -0.4, true, ""};
    r.time_spectrum = t;
    r.velocity_profile = Section<ProfileSection>::unavailable("12 samples after the transition");
    return r;
}

TEST(ResultJson, AnalysisReportRoundTrips) {
    const AnalysisReport r = report();
    expect_round_trip(r);
    const json j = written(r);
    EXPECT_EQ(j["transition"]["available"], true);
    EXPECT_TRUE(j["transition"]["plateau_rot_over_kin"]["mean"].is_null());  // NaN
    EXPECT_EQ(j["velocity_profile"],
              (json{{"available", false}, {"reason", "12 samples after the transition"}}));
    EXPECT_FALSE(j["plugs"]["last_sample"]["plugs"][1].contains("velocity_m_s"));
    EXPECT_EQ(j["spatial_spectrum"]["wavelength_m"][0], 0.0);  // JSON has no infinity
    const AnalysisReport back = result_from_json<AnalysisReport>(j, "analysis.json");
    EXPECT_TRUE(std::isnan(back.transition->plateau_rot_over_kin.mean));
    EXPECT_TRUE(std::isinf(back.spatial_spectrum->wavelength_m[0]));
    EXPECT_EQ(back.plugs->last_sample.plugs[0].track_id, 3u);
    EXPECT_FALSE(back.plugs->last_sample.plugs[1].velocity_m_s.has_value());
    EXPECT_EQ(back.distances->threshold_scan.rows[1].fit.reason(), "12 distances");
    EXPECT_EQ(back.distances->fit->truncated_vs_plain.log_likelihood_ratio, 0.25);
    EXPECT_EQ(back.time_spectrum->vs_four_thirds->z, -0.4);
}

TEST(ResultJson, RunSummaryRoundTripsCompleteAndBlownUp) {
    RunSummary s;
    s.run_id = "0123";
    s.status = "complete";
    s.seed = 18446744073709551615ULL;
    s.steps = 60000;
    s.final_e_kin_J = 1e-3;
    s.final_e_rot_J = 1e-5;
    s.analysis = "done";
    s.figures = "skipped";
    expect_round_trip(s);
    RunSummary b = s;
    b.status = "blew_up";
    b.final_e_kin_J.reset();
    b.final_e_rot_J.reset();
    b.analysis.reset();
    b.figures.reset();
    b.blow_up = "step 5: grain 3 left the pipe";
    expect_round_trip(b);
    EXPECT_FALSE(json(b).contains("final_e_kin_J"));
}

RunProvenance provenance() {
    RunProvenance p;
    p.git_commit = "b7b4c222ce3f6ffed9a3363cd8ec12061940eb12";
    p.git_dirty = true;
    p.build_type = "Release";
    p.compiler = "GNU 12.2.0";
    p.command_line = {"granpipe", "run", "--steps", "100"};
    p.host = "node7";
    p.threads = 2;
    p.started_utc = "2026-12-17T12:30:00Z";
    p.ended_utc = "2026-12-17T12:31:05Z";
    return p;
}

TEST(ResultJson, RunSummaryCarriesItsProvenanceAndReadsOlderFilesWithout) {
    RunSummary s;
    s.status = "complete";
    s.provenance = provenance();
    expect_round_trip(s);
    const json j = written(s);
    EXPECT_EQ(j["provenance"]["command_line"], (json{"granpipe", "run", "--steps", "100"}));
    EXPECT_EQ(j["provenance"]["git_dirty"], true);
    EXPECT_EQ(j["provenance"]["threads"], 2);
    // A summary.json of a granpipe that recorded no provenance reads, without one.
    json old = j;
    old.erase("provenance");
    EXPECT_FALSE(result_from_json<RunSummary>(old, "summary.json").provenance.has_value());
    // Once there, the provenance is read as strictly as the rest.
    json partial = j;
    partial["provenance"].erase("host");
    EXPECT_EQ(refusal<RunSummary>(partial), "result.json: key '/provenance/host' is missing");
    json wrong = j;
    wrong["provenance"]["command_line"] = "granpipe run";
    EXPECT_EQ(refusal<RunSummary>(wrong),
              "result.json: key '/provenance/command_line' is a string, not an array");
}

TEST(ResultJson, ARunDirectoryWithAnOlderSummaryOpens) {
    const test::ScratchDir dir;
    dir.write("config.toml", to_toml(Config{}));
    RunSummary s;
    s.total_grain_mass_kg = 0.25;
    json summary = s;
    ASSERT_FALSE(summary.contains("provenance"));
    dir.write("summary.json", summary.dump());
    EXPECT_EQ(open_run(dir.path()).total_grain_mass_kg, 0.25);
}

EnsembleResult ensemble() {
    EnsembleResult e;
    e.n_seeds = 2;
    e.seeds = {1, 2};
    e.scenario = "poschel1992";
    e.steps = 20000;
    e.radius_distribution = "monodisperse";
    e.per_seed["peak_step"] = {SeedValue::count(20000), SeedValue::count(21000)};
    e.per_seed["plug_velocity_m_s"] = {SeedValue::measured(kNaN), SeedValue::measured(0.99)};
    e.summary.observables["peak_step"] = {2, 20500.0, 707.1, 500.0};
    e.summary.observables["plug_velocity_m_s"] = {1, 0.99, {}, {}};
    e.summary.dominant_wavelength_seeds = {1, 2};
    e.pooled.distances.n = 2;
    e.pooled.distances.values_m = std::vector<double>{0.5, 0.7};
    e.pooled.distances.fit = Section<ga::PowerLawAnalysis>::unavailable("2 pooled distances");
    PooledSpectrum t;
    t.seeds = 2;
    t.psd = {{0.0, 78.125}, {1e-4, 1e-3}};
    t.slope = Section<ga::SpectralSlope>::unavailable("run longer");
    e.pooled.time_spectrum = t;
    e.directory = "ens";
    e.granpipe_version = "0.1.0";
    e.config = json{{"contact.mu", 0.5}};
    return e;
}

TEST(ResultJson, EnsembleResultRoundTripsWithStepsAsIntegers) {
    const EnsembleResult e = ensemble();
    expect_round_trip(e);
    const json j = written(e);
    EXPECT_TRUE(j["per_seed"]["peak_step"][0].is_number_integer());  // 20000, not 20000.0
    EXPECT_TRUE(j["per_seed"]["plug_velocity_m_s"][0].is_null());    // the seed lacks it
    EXPECT_EQ(j["summary"]["dominant_wavelength_seeds"], (json{{"dominant", 1}, {"of", 2}}));
    EXPECT_EQ(j["summary"]["plug_velocity_m_s"], (json{{"n", 1}, {"mean", 0.99}}));
    EnsembleResult old = e;
    old.config.reset();  // as an ensemble.json from before config was recorded
    expect_round_trip(old);
}

TEST(ResultJson, ComparisonAndTwinResultsRoundTrip) {
    ComparisonResult c;
    auto t = extended<ObservableTest>(ga::TwoSampleTest{2.5, 7.9, 0.04, 0.01, false});
    t.test = "welch_t";
    t.mean_a = 1.0;
    t.mean_b = 1.2;
    c.tests["plug_length_m"] = t;
    c.differences.config = nullptr;
    c.differences.config_not_recorded_by = std::vector<std::string>{"b"};
    c.differences.seeds = {{1, 2}, {2, 3}, {2}, false};
    c.n_tests = 1;
    c.exit_status = 1;
    expect_round_trip(c);

    TwinResult w;
    w.seed = 3;
    w.epsilon = 1e-9;
    auto d = extended<DivergenceFit>(ga::Divergence{});
    d.rate_per_s = 272.1;
    d.range_method = "automatic";
    d.e_folding_steps = 367.5;
    w.divergence = d;
    w.energy.a = ga::Transition{};
    w.energy.b = Section<ga::Transition>::unavailable("too short");
    w.energy.max_relative_e_kin_difference = 0.001;
    w.density_correlation = DensityCorrelation{{0.0, 0.01}, {1.0, 0.9}, kNaN, 0.95};
    expect_round_trip(w);
    EXPECT_TRUE(written(w)["density_correlation"]["time_below_half_s"].is_null());
}

TEST(ResultJson, AMissingOrRenamedKeyIsRefusedNamingIt) {
    json j = report();
    j["transition"].erase("peak_step");
    EXPECT_EQ(refusal<AnalysisReport>(j), "result.json: key '/transition/peak_step' is missing");

    j = report();
    j["distances"]["fit"]["power_law"]["alfa"] = j["distances"]["fit"]["power_law"]["alpha"];
    j["distances"]["fit"]["power_law"].erase("alpha");
    EXPECT_EQ(refusal<AnalysisReport>(j),
              "result.json: key '/distances/fit/power_law/alpha' is missing");

    j = report();
    j["plugs"].erase("available");
    EXPECT_EQ(refusal<AnalysisReport>(j), "result.json: key '/plugs/available' is missing");

    j = report();
    j["distances"]["threshold_scan"]["rows"][0].erase("bootstrap_p");
    EXPECT_EQ(refusal<AnalysisReport>(j),
              "result.json: key '/distances/threshold_scan/rows/0/bootstrap_p' is missing");

    json e = ensemble();
    e.erase("pooled");
    EXPECT_EQ(refusal<EnsembleResult>(e), "result.json: key '/pooled' is missing");

    json t = TwinResult{};
    t["energy"].erase("max_relative_e_kin_difference");
    EXPECT_EQ(refusal<TwinResult>(t),
              "result.json: key '/energy/max_relative_e_kin_difference' is missing");
}

TEST(ResultJson, AValueOfTheWrongTypeIsRefusedNamingIt) {
    json j = report();
    j["run"]["seed"] = "7";
    EXPECT_EQ(refusal<AnalysisReport>(j),
              "result.json: key '/run/seed' is a string, not an integer");
    j = report();
    j["run"]["seed"] = -7;
    EXPECT_NE(refusal<AnalysisReport>(j).find("'/run/seed' is an integer, not a non-negative"),
              std::string::npos);
    j = report();
    j["transition"]["peak_step"] = 25000.5;
    EXPECT_EQ(refusal<AnalysisReport>(j),
              "result.json: key '/transition/peak_step' is a number with a fraction, not an "
              "integer");
    j = report();
    j["plugs"]["velocity"] = json::array();
    EXPECT_EQ(refusal<AnalysisReport>(j),
              "result.json: key '/plugs/velocity' is an array, not an object");
    json e = ensemble();
    e["per_seed"]["plug_velocity_m_s"][1] = "0.99";
    EXPECT_EQ(refusal<EnsembleResult>(e),
              "result.json: key '/per_seed/plug_velocity_m_s/1' is a string, not a number");
}

TEST(ResultJson, AFileThatIsNotJsonOrLacksAKeyIsAnInputErrorNamingTheFile) {
    const test::ScratchDir dir;
    const auto broken = dir.write("analysis.json", "{\"run\": [");
    EXPECT_NE(test::input_error([&] {
                  (void)read_analysis_report(broken);
              }).find("analysis.json: not a JSON document"),
              std::string::npos);
    // A run directory whose summary.json lacks the mass the analysis needs.
    dir.write("config.toml", to_toml(Config{}));
    json summary = RunSummary{};
    summary.erase("total_grain_mass_kg");
    dir.write("summary.json", summary.dump());
    const std::string why = test::input_error([&] { (void)open_run(dir.path()); });
    EXPECT_NE(why.find("summary.json: key '/total_grain_mass_kg' is missing"), std::string::npos)
        << why;
    EXPECT_NE(test::input_error([&] {
                  (void)read_ensemble(dir.path());
              }).find("it is a run directory, not an ensemble"),
              std::string::npos);
}

}  // namespace
}  // namespace granpipe
