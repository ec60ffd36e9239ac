// The report page's parts on synthetic results with known values: escaping, base64, the
// rounding of a number with its uncertainty, and the claims table, whose every number and
// verdict must stand in the results file at the JSON pointer its cell names.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "io/markup_text.hpp"
#include "run/analysis_json.hpp"
#include "run/ensemble_json.hpp"
#include "run/html_text.hpp"
#include "run/report_claims.hpp"
#include "run/report_html.hpp"
#include "run/report_page.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

namespace ga = granpipe::analysis;
using nlohmann::json;

TEST(ReportText, EscapesEveryCharacterThatEndsTextOrAnAttribute) {
    EXPECT_EQ(escape_markup("a<b>&\"c\"'d'"), "a&lt;b&gt;&amp;&quot;c&quot;&apos;d&apos;");
    EXPECT_EQ(escape_markup("plain text, 1.5 m/s"), "plain text, 1.5 m/s");
    EXPECT_EQ(escape_markup("&amp;"), "&amp;amp;");  // escaped once more, not taken as escaped
}

TEST(ReportText, Base64OfTheRfc4648Vectors) {
    EXPECT_EQ(base64_encode(""), "");
    EXPECT_EQ(base64_encode("f"), "Zg==");
    EXPECT_EQ(base64_encode("fo"), "Zm8=");
    EXPECT_EQ(base64_encode("foo"), "Zm9v");
    EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
    EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
    EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
    EXPECT_EQ(base64_encode(std::string("\xff\x00\x80", 3)), "/wCA");
    EXPECT_EQ(data_uri("image/png", "foo"), "data:image/png;base64,Zm9v");
}

TEST(ReportNumbers, UncertaintyToTwoDigitsFromOneOrTwoElseOne) {
    const NumberText a = format_number(1.7391e-3, 6.8e-6);
    EXPECT_EQ(a.value, "1.739");
    EXPECT_EQ(a.uncertainty, "0.007");
    EXPECT_EQ(a.exponent, -3);
    const NumberText b = format_number(379.2, 2.6);
    EXPECT_EQ(b.value, "379.2");
    EXPECT_EQ(b.uncertainty, "2.6");
    EXPECT_EQ(b.exponent, 0);
    const NumberText c = format_number(20912.4, 134.0);  // to the tens
    EXPECT_EQ(c.value, "20910");
    EXPECT_EQ(c.uncertainty, "130");
    const NumberText d = format_number(0.0513, 0.0002);
    EXPECT_EQ(d.value, "0.05130");
    EXPECT_EQ(d.uncertainty, "0.00020");
}

TEST(ReportNumbers, FourDigitsWithoutAnUncertaintyAndCountsInFull) {
    EXPECT_EQ(format_number(1.16712).value, "1.167");
    EXPECT_EQ(format_number(0.036).value, "0.03600");
    EXPECT_EQ(format_number(0.0).value, "0");
    EXPECT_FALSE(format_number(2.5, 0.0).uncertainty);  // a zero error is none
    const NumberText big = format_number(200000.0, std::nullopt, true);
    EXPECT_EQ(big.value, "200000");
    EXPECT_EQ(big.exponent, 0);
    const NumberText tiny = format_number(4.2e-7);
    EXPECT_EQ(tiny.value, "4.200");
    EXPECT_EQ(tiny.exponent, -7);
    EXPECT_EQ(format_number(std::nan("")).value, "none");
}

/// An analysis with every section available and known values where the table reads.
AnalysisReport synthetic_analysis() {
    AnalysisReport r;
    FlowSection flow;
    flow.step = {100000, 200000};
    flow.resting_fraction = {0.01, 0.02};
    flow.criterion = "flowing: <half at rest>";
    r.flow = flow;
    TransitionSection t;
    t.departed = true;
    t.departure_step = 20900;
    t.peak_step = 24600;
    t.peak_ratio_to_free_fall = 0.82;
    t.has_plateau = true;
    t.plateau_e_kin.mean = 1.7391e-3;
    t.plateau_e_kin.standard_error = 6.8e-6;
    t.plateau_e_kin.relative_fluctuation = 0.036;
    t.plateau_rot_over_kin.mean = 0.0513;
    t.plateau_rot_over_kin.standard_error = 0.0002;
    r.transition = t;
    PlugsSection p;
    p.count_per_sample.mean = 16.3;
    p.count_per_sample.standard_error = 0.4;
    p.events.merges = 237;
    p.events.splits = 221;
    p.velocity.pattern_m_s.mean = 1.83;
    p.velocity.pattern_m_s.standard_error = 0.06;
    p.velocity.plug_m_s = 1.43;
    p.velocity.plug_error_m_s = 0.09;
    p.velocity.com_m_s = 1.167;
    r.plugs = p;
    SpatialSection s;
    s.peak_wavelength_m = 1.33;
    s.dominant = true;
    r.spatial_spectrum = s;
    ProfileSection v;
    v.c = -0.17;
    v.c_error = 0.055;
    v.flat = false;
    v.flatness = 0.035;
    r.velocity_profile = v;
    DistancesSection d;
    ga::PowerLawAnalysis fit;
    fit.power_law.alpha = 6.6;
    fit.power_law.alpha_error = 0.3;
    fit.goodness_of_fit.p_value = 0.084;
    fit.goodness_of_fit.p_value_error = 0.009;
    fit.verdict = "rejected";
    d.fit = fit;
    r.distances = d;
    TimeSpectrumSection ts;
    SlopeFit slope;
    slope.alpha = 1.33;
    slope.alpha_error = 0.03;
    ts.slope = slope;
    ts.vs_four_thirds = ga::FourThirdsTest{true, -0.1, true, ""};
    r.time_spectrum = ts;
    return r;
}

/// Every row's value, uncertainty and verdict key stands in `file` (the struct as written).
void expect_rows_point_into(const std::vector<ClaimRow>& rows, const json& file) {
    for (const ClaimRow& row : rows) {
        SCOPED_TRACE(row.quantity + " / " + row.verdict);
        if (row.value) {
            ASSERT_FALSE(row.value_key.empty());
            EXPECT_DOUBLE_EQ(file.at(json::json_pointer(row.value_key)).get<double>(), *row.value);
        }
        if (row.uncertainty) {
            EXPECT_DOUBLE_EQ(file.at(json::json_pointer(row.uncertainty_key)).get<double>(),
                             *row.uncertainty);
        }
        if (!row.verdict_key.empty()) {
            EXPECT_TRUE(file.contains(json::json_pointer(row.verdict_key)));
        }
    }
}

TEST(ReportClaims, RunRowsRestateAnalysisJsonAtTheirPointers) {
    const AnalysisReport r = synthetic_analysis();
    const std::vector<ClaimRow> rows = run_claims(r);
    ASSERT_GE(rows.size(), 15u);
    expect_rows_point_into(rows, json(r));
    auto row_of = [&](const std::string& key) {
        for (const ClaimRow& row : rows)
            if (row.value_key == key || row.verdict_key == key) return row;
        ADD_FAILURE() << "no row of " << key;
        return ClaimRow{};
    };
    EXPECT_EQ(row_of("/transition/departure_step").verdict, "departs from free fall");
    EXPECT_EQ(row_of("/velocity_profile/flat").verdict, "not flat");
    EXPECT_EQ(row_of("/velocity_profile/flat").tone, VerdictTone::NotSupported);
    EXPECT_EQ(row_of("/distances/fit/verdict").verdict, "rejected");
    EXPECT_EQ(row_of("/spatial_spectrum/dominant").verdict, "dominant wavelength");
    EXPECT_EQ(row_of("/time_spectrum/vs_four_thirds/consistent_2sigma").tone,
              VerdictTone::Supported);
    EXPECT_EQ(row_of("/flow/jammed").verdict, "flowing");
}

TEST(ReportClaims, TheTableShowsEachNumberWithItsUncertaintyAndEscapesText) {
    AnalysisReport r = synthetic_analysis();
    r.spatial_spectrum = Section<SpatialSection>::unavailable("only 3 <profiles> & no lag");
    const std::string html = claims_table(run_claims(r), "analysis.json");
    EXPECT_NE(html.find("data-key=\"/transition/plateau_e_kin/mean\" "
                        "data-uncertainty-key=\"/transition/plateau_e_kin/standard_error\">"
                        "(1.739 \u00b1 0.007) \u00d710<sup>\u22123</sup></td>"),
              std::string::npos)
        << html;
    EXPECT_NE(html.find(">16.3 \u00b1 0.4</td>"), std::string::npos);
    EXPECT_NE(html.find("data-key=\"/transition/departure_step\">20900</td>"), std::string::npos);
    EXPECT_NE(html.find("class=\"verdict not-supported\" data-key=\"/distances/fit/verdict\">"
                        "<span>rejected</span>"),
              std::string::npos);
    EXPECT_NE(html.find("only 3 &lt;profiles&gt; &amp; no lag"), std::string::npos);
    EXPECT_NE(html.find("flowing: &lt;half at rest&gt;"), std::string::npos);
    EXPECT_EQ(html.find("<profiles>"), std::string::npos);
    EXPECT_NE(html.find("data-key=\"/spatial_spectrum/available\"><span>not available</span>"),
              std::string::npos);
}

TEST(ReportClaims, EnsembleRowsRestateEnsembleJsonAtTheirPointers) {
    EnsembleResult e;
    e.n_seeds = 3;
    e.seeds = {1, 2, 3};
    e.summary.observables["plateau_e_kin_J"] = {3, 1.739e-3, 2e-5, 1.2e-5};
    e.summary.observables["a/new~one"] = {2, 4.0, 1.0, 0.7};
    e.summary.observables["merges"] = {0, std::nan(""), std::nullopt, std::nullopt};
    e.summary.dominant_wavelength_seeds = {2, 3};
    e.pooled.distances.fit = Section<ga::PowerLawAnalysis>::unavailable("12 distances");
    e.pooled.time_spectrum = Section<PooledSpectrum>::unavailable("too short");
    const std::vector<ClaimRow> rows = ensemble_claims(e);
    expect_rows_point_into(rows, json(e));
    ASSERT_EQ(rows.size(), 6u);
    EXPECT_EQ(rows[0].quantity, "plateau e_kin (J)");  // the known observables first
    EXPECT_EQ(rows[1].verdict, "no seed has it");      // merges: n = 0, no number
    EXPECT_FALSE(rows[1].value);
    EXPECT_EQ(rows[1].verdict_key, "/summary/merges/n");
    EXPECT_EQ(rows[2].value_key, "/summary/a~1new~0one/mean");
    EXPECT_EQ(rows[4].tone, VerdictTone::Unavailable);
}

TEST(ReportPage, ARunDirectoryWithoutResultsSaysWhatItLacks) {
    const test::ScratchDir dir;
    std::ofstream(dir.path() / "config.toml") << "[scenario]\nname = \"<x>\"\n";
    const std::string html = report_html(dir.path(), ReportKind::Run);
    EXPECT_NE(html.find("No analysis"), std::string::npos);
    EXPECT_NE(html.find("No figures"), std::string::npos);
    EXPECT_NE(html.find("No summary.json"), std::string::npos);
    EXPECT_NE(html.find("name = &quot;&lt;x&gt;&quot;"), std::string::npos);
    EXPECT_NE(html.find("name=\"viewport\""), std::string::npos);
    EXPECT_EQ(html.find("http:"), std::string::npos);
    EXPECT_EQ(html.find("https:"), std::string::npos);
    std::ofstream(dir.path() / "analysis.json") << "{\"granpipe_version\": 1}";
    EXPECT_NE(report_html(dir.path(), ReportKind::Run).find("analysis.json could not be read"),
              std::string::npos);
}

TEST(ReportPage, FiguresAreEmbeddedUpToTheLimitAndLinkedBeyond) {
    const test::ScratchDir dir;
    std::filesystem::create_directories(dir.path() / "figures");
    std::ofstream(dir.path() / "figures" / "energy.png", std::ios::binary) << "foo";
    std::ofstream(dir.path() / "figures" / "flow.mp4", std::ios::binary) << "movie";
    const FigureGallery embedded = figure_gallery(dir.path() / "figures", "figures", 3);
    EXPECT_TRUE(embedded.embedded);
    EXPECT_EQ(embedded.images, 1u);
    EXPECT_NE(embedded.html.find("src=\"data:image/png;base64,Zm9v\""), std::string::npos);
    EXPECT_NE(embedded.html.find("href=\"figures/flow.mp4\""), std::string::npos);
    const FigureGallery linked = figure_gallery(dir.path() / "figures", "figures", 2);
    EXPECT_FALSE(linked.embedded);
    EXPECT_NE(linked.html.find("src=\"figures/energy.png\""), std::string::npos);
}

}  // namespace
}  // namespace granpipe
