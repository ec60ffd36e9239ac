// The analysis commands through the CLI: `analyze` on a short real run writes every
// section with sane values; `stats powerlaw` recovers a Pareto exponent and rejects bad
// input with exit status 2; `twin` shows the separation growing; `ensemble` pools seeds;
// `compare` tells synthetic ensembles apart (and not identical distributions).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string bin() {
    const char* b = std::getenv("GRANPIPE_BIN");
    return b ? b : "granpipe";
}

fs::path scratch(const std::string& name) {
    const fs::path d =
        fs::temp_directory_path() / fmt::format("granpipe-commands-{}-{}", name, ::getpid());
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

/// Runs `granpipe ARGS` (stdout to `out` if given); returns the exit status.
int granpipe(const std::string& args, const fs::path& out = {}) {
    std::string cmd = bin() + " " + args;
    cmd += out.empty() ? " > /dev/null 2>&1" : fmt::format(" > '{}' 2>/dev/null", out.string());
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Runs `granpipe ARGS` with stderr into `err`; returns the exit status.
int granpipe_stderr(const std::string& args, const fs::path& err) {
    const std::string cmd = fmt::format("{} {} > /dev/null 2> '{}'", bin(), args, err.string());
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

json read_json(const fs::path& p) {
    std::ifstream in(p);
    return json::parse(in);
}

/// A shared 60,000-step default run (the transition happens near 25,000 steps).
const fs::path& short_run() {
    static const fs::path dir = [] {
        const fs::path d = scratch("run") / "r";
        EXPECT_EQ(granpipe(fmt::format("run --steps 60000 --out '{}' -q --no-figures", d.string())),
                  0);
        return d;
    }();
    return dir;
}

}  // namespace

TEST(AnalyzeCommand, RunWritesAnalysisWithEverySection) {
    const json j = read_json(short_run() / "analysis.json");  // written by `run` itself
    for (const char* k : {"run", "transition", "regime", "plugs", "distances", "spatial_spectrum",
                          "time_spectrum", "velocity_profile"}) {
        EXPECT_TRUE(j.contains(k)) << k;
    }
    const json& t = j["transition"];
    ASSERT_TRUE(t["available"].get<bool>());
    EXPECT_TRUE(t["departed"].get<bool>());
    EXPECT_GT(t["peak_step"].get<int>(), 15000);
    EXPECT_LT(t["peak_step"].get<int>(), 60000);
    EXPECT_LE(t["departure_step"].get<int>(), t["peak_step"].get<int>());
    EXPECT_GT(t["plateau_e_kin"]["mean"].get<double>(), 0.0);
    EXPECT_LT(t["plateau_rot_over_kin"]["mean"].get<double>(), 0.5);  // E_r stays small
    ASSERT_TRUE(j["plugs"]["available"].get<bool>());
    EXPECT_GT(j["plugs"]["count_per_sample"]["mean"].get<double>(), 1.0);
    EXPECT_GT(j["plugs"]["velocity"]["com_m_s"].get<double>(), 0.0);  // falling along +x
    ASSERT_TRUE(j["distances"]["available"].get<bool>());
    EXPECT_GT(j["distances"]["n"].get<int>(), 10);
    EXPECT_TRUE(j["distances"]["fit"].contains("available"));  // fitted or says why not
    const json& ts = j["time_spectrum"];
    ASSERT_TRUE(ts["available"].get<bool>());
    EXPECT_FALSE(ts["psd"]["power"].empty());
    EXPECT_TRUE(ts["slope"].contains("available"));  // fitted, or says why not
    ASSERT_TRUE(j["velocity_profile"]["available"].get<bool>());
    EXPECT_GT(j["velocity_profile"]["constant_m_s"].get<double>(), 0.0);
    ASSERT_TRUE(j["spatial_spectrum"]["available"].get<bool>());
    EXPECT_GT(j["spatial_spectrum"]["peak_wavelength_m"].get<double>(), 0.0);
}

TEST(AnalyzeCommand, ReanalysisWithOptionsAndFigures) {
    if (!GRANPIPE_HAS_RENDER) GTEST_SKIP() << "built without figures (GRANPIPE_BUILD_RENDER=OFF)";
    const fs::path d = short_run();
    ASSERT_EQ(granpipe(fmt::format("analyze '{}' --bootstrap 50 --threshold 0.7", d.string())), 0);
    const json j = read_json(d / "analysis.json");
    EXPECT_DOUBLE_EQ(j["options"]["plug_threshold"].get<double>(), 0.7);
    for (const char* f : {"plug_distances.png", "time_spectrum.png", "velocity_profile.png",
                          "spatial_spectrum.png", "energy.png"}) {
        EXPECT_TRUE(fs::exists(d / "figures" / f)) << f;
    }
}

TEST(AnalyzeCommand, MissingDataIsReportedInsteadOfFailing) {
    const fs::path d = scratch("tiny") / "r";
    ASSERT_EQ(granpipe(fmt::format("run --steps 3000 --out '{}' -q --no-figures", d.string())), 0);
    // Still free fall: no transition; and a power-law fit that cannot have its tail.
    ASSERT_EQ(granpipe(fmt::format("analyze '{}' --no-figures --min-tail 100000", d.string())), 0);
    const json j = read_json(d / "analysis.json");
    EXPECT_FALSE(j["transition"]["departed"].get<bool>());
    EXPECT_NE(j["regime"]["criterion"].get<std::string>().find("no transition"), std::string::npos);
    const json& dist = j["distances"];
    const json& why = dist["available"].get<bool>() ? dist["fit"] : dist;
    EXPECT_FALSE(why["available"].get<bool>());
    EXPECT_FALSE(why["reason"].get<std::string>().empty());
    EXPECT_EQ(granpipe("analyze /nonexistent/run/dir"), 2);
}

TEST(AnalyzeCommand, PlugsByDensePackingAndBandVelocity) {
    ASSERT_EQ(
        granpipe(fmt::format("analyze '{}' --no-figures --bootstrap 50", short_run().string())), 0);
    const json j = read_json(short_run() / "analysis.json");
    // The plug threshold comes from the dense packing of two touching lanes (0.725), not
    // from the mean area fraction (0.653): the homogeneous initial lattice has no plug.
    EXPECT_NEAR(j["options"]["dense_packing_phi"].get<double>(), 0.725, 1e-3);
    EXPECT_NEAR(j["options"]["plug_threshold"].get<double>(), 0.95 * 0.725, 1e-3);
    EXPECT_EQ(j["plugs"]["first_sample"]["step"].get<int>(), 0);
    EXPECT_NEAR(j["plugs"]["first_sample"]["mean_phi"].get<double>(), 0.653, 1e-3);
    EXPECT_EQ(j["plugs"]["first_sample"]["plugs"].get<int>(), 0);
    // Claim 6 under four criteria, each with its verdict or why there is none.
    const json& scan = j["distances"]["threshold_scan"]["rows"];
    ASSERT_EQ(scan.size(), 4u);
    for (const json& row : scan) {
        EXPECT_TRUE(row.contains(row["available"].get<bool>() ? "verdict" : "reason"));
        EXPECT_GT(row["threshold"].get<double>(), 0.65);
    }
    // The bands' velocity is resolved between the 0 and 2 m/s of whole bins per sample.
    const double v = j["plugs"]["velocity"]["pattern_m_s"]["median"].get<double>();
    EXPECT_GT(v, 1.2);
    EXPECT_LT(v, 2.5);
    EXPECT_GT(std::fabs(v - 2.0), 1e-6);
    EXPECT_FALSE(j["flow"]["jammed"].get<bool>());
    EXPECT_EQ(j["regime"]["end_step"].get<int>(), 60000);
    // 0.35 s of plug regime cannot resolve a decade below the grain passage frequency.
    const json& ts = j["time_spectrum"];
    EXPECT_NEAR(ts["grain_passage_hz"].get<double>(), 60.0, 10.0);
    EXPECT_FALSE(ts["slope"]["available"].get<bool>());
    EXPECT_NE(ts["slope"]["reason"].get<std::string>().find("run longer"), std::string::npos);
    EXPECT_FALSE(ts["local_slope"]["alpha"].empty());
}

TEST(AnalyzeCommand, JammedGaussianSeedReportsOnlyItsFlowingPart) {
    // poschel1992-gauss seed 1 clogs: from 160,000 steps on most grains are at rest (79 % at
    // 200,000). Its flow statistics must come from the flowing part only.
    const fs::path d = scratch("jam") / "r";
    ASSERT_EQ(granpipe(fmt::format("run poschel1992-gauss --seed 1 --out '{}' -q --no-figures "
                                   "--no-analysis",
                                   d.string())),
              0);
    ASSERT_EQ(granpipe(fmt::format("analyze '{}' --no-figures --bootstrap 20", d.string())), 0);
    const json j = read_json(d / "analysis.json");
    const json& flow = j["flow"];
    EXPECT_TRUE(flow["jammed"].get<bool>());
    EXPECT_EQ(flow["jammed_from_step"].get<int>(), 160000);
    EXPECT_EQ(flow["flowing_until_step"].get<int>(), 140000);
    EXPECT_NEAR(flow["resting_fraction"].back().get<double>(), 0.79, 0.02);
    EXPECT_EQ(j["regime"]["end_step"].get<int>(), 140000);
    EXPECT_EQ(j["transition"]["plateau_end_step"].get<int>(), 140000);
    // While it flowed, plugs moved down the pipe (+x), not at -1.17 m/s.
    EXPECT_GT(j["plugs"]["velocity"]["plug_m_s"].get<double>(), 0.0);
    EXPECT_GT(j["plugs"]["velocity"]["pattern_m_s"]["median"].get<double>(), 0.0);
    EXPECT_LE(j["plugs"]["tracking"]["tracks"].back()["last_time_s"].get<double>(), 1.4 + 1e-9);
}

TEST(AnalyzeCommand, UnreadableInputsExitTwoNamingFileAndLine) {
    const fs::path d = scratch("bad") / "r";
    fs::copy(short_run(), d, fs::copy_options::recursive);
    const std::string before = read_text(d / "analysis.json");
    auto corrupt = [&](const char* file, int line, const std::string& text) {
        const fs::path p = d / file;
        std::ifstream in(p);
        std::string all, row;
        for (int n = 1; std::getline(in, row); ++n) all += (n == line ? text : row) + "\n";
        in.close();
        std::ofstream(p) << all;
    };
    const fs::path err = d.parent_path() / "err.txt";
    const fs::path saved = d.parent_path() / "density.csv";
    fs::copy_file(d / "density.csv", saved);
    corrupt("density.csv", 5, "4000,0.04,not-a-number");
    EXPECT_EQ(granpipe_stderr(fmt::format("analyze '{}' --no-figures", d.string()), err), 2);
    EXPECT_NE(read_text(err).find("density.csv:5"), std::string::npos) << read_text(err);
    fs::copy_file(saved, d / "density.csv", fs::copy_options::overwrite_existing);
    corrupt("windows.csv", 7, "60,0.0006,nan,3,4,4");
    EXPECT_EQ(granpipe_stderr(fmt::format("analyze '{}' --no-figures", d.string()), err), 2);
    EXPECT_NE(read_text(err).find("windows.csv:7"), std::string::npos) << read_text(err);
    fs::remove(d / "windows.csv");
    EXPECT_EQ(granpipe_stderr(fmt::format("analyze '{}' --no-figures", d.string()), err), 2);
    EXPECT_NE(read_text(err).find("windows.csv"), std::string::npos) << read_text(err);
    EXPECT_EQ(read_text(d / "analysis.json"), before);  // nothing written over
}

TEST(AnalyzeCommand, NoAnalysisFlag) {
    const fs::path d = scratch("noanalysis") / "r";
    ASSERT_EQ(granpipe(fmt::format("run --steps 2000 --out '{}' -q --no-figures --no-analysis",
                                   d.string())),
              0);
    EXPECT_FALSE(fs::exists(d / "analysis.json"));
}

TEST(StatsCommand, PowerlawRecoversParetoExponent) {
    const fs::path d = scratch("stats");
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    {
        std::ofstream out(d / "pareto.txt");
        out << "# Pareto, alpha = 2.5, x_min = 1\n";
        for (int i = 0; i < 3000; ++i)
            out << fmt::format("{:.17g}\n", std::pow(1.0 - u(rng), -1.0 / 1.5));
    }
    ASSERT_EQ(
        granpipe(fmt::format("stats powerlaw '{}' --bootstrap 100", (d / "pareto.txt").string()),
                 d / "fit.json"),
        0);
    const json j = read_json(d / "fit.json");
    EXPECT_NEAR(j["power_law"]["alpha"].get<double>(), 2.5, 0.15);
    EXPECT_GT(j["goodness_of_fit"]["p_value"].get<double>(), 0.1);  // not rejected
    EXPECT_NE(j["verdict"].get<std::string>(), "rejected");
    EXPECT_TRUE(j.contains("vs_exponential"));
    EXPECT_TRUE(j.contains("truncated_power_law"));
    {
        std::ofstream out(d / "bad.txt");
        out << "1.0\nabc\n";
    }
    EXPECT_EQ(granpipe(fmt::format("stats powerlaw '{}'", (d / "bad.txt").string())), 2);
    EXPECT_EQ(granpipe(fmt::format("stats powerlaw '{}'", (d / "missing.txt").string())), 2);
}

TEST(TwinCommand, SeparationGrows) {
    const fs::path d = scratch("twin") / "t";
    ASSERT_EQ(granpipe(fmt::format(
                  "twin --steps 30000 --epsilon 1e-9 --out '{}' -q --no-figures --no-analysis",
                  d.string())),
              0);
    const json j = read_json(d / "twin.json");
    EXPECT_NEAR(j["initial_separation"].get<double>(), 1e-9, 1e-12);
    EXPECT_GT(j["final_separation"].get<double>(), 1e3 * j["initial_separation"].get<double>());
    ASSERT_TRUE(j["divergence"]["available"].get<bool>());
    EXPECT_GT(j["divergence"]["rate_per_s"].get<double>(), 0.0);
    EXPECT_TRUE(fs::exists(d / "separation.csv"));
    EXPECT_TRUE(fs::exists(d / "a" / "energies.csv"));
    EXPECT_TRUE(fs::exists(d / "b" / "density.csv"));
    EXPECT_EQ(granpipe(fmt::format("twin --steps 100 --epsilon -1 --out '{}'", (d / "x").string())),
              2);
}

TEST(EnsembleCommand, PoolsSeeds) {
    const fs::path d = scratch("ensemble") / "e";
    ASSERT_EQ(granpipe(fmt::format("ensemble --seeds 2 --jobs 2 --steps 40000 --seed-bootstrap 20 "
                                   "--bootstrap 50 --out '{}' -q "
                                   "--no-figures",
                                   d.string())),
              0);
    const json j = read_json(d / "ensemble.json");
    EXPECT_EQ(j["n_seeds"].get<int>(), 2);
    EXPECT_EQ(j["per_seed"]["peak_step"].size(), 2u);
    EXPECT_EQ(j["summary"]["plateau_e_kin_J"]["n"].get<int>(), 2);
    EXPECT_GT(j["pooled"]["distances"]["n"].get<int>(), 0);
    EXPECT_TRUE(fs::exists(d / "seed-0001" / "analysis.json"));
    EXPECT_TRUE(fs::exists(d / "seed-0002" / "analysis.json"));
}

namespace {

void write_synthetic(const fs::path& dir, double shift, std::uint64_t seed) {
    fs::create_directories(dir);
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n(1.0, 0.1);
    std::exponential_distribution<double> ex(1.0 / (0.3 + shift));
    // Every key of an ensemble.json (compare refuses one without), no pooled fits.
    const json none{{"available", false}, {"reason", "synthetic"}};
    json e{{"scenario", fmt::format("synthetic-{}", shift)},
           {"n_seeds", 16},
           {"steps", 100000},
           {"radius_distribution", "monodisperse"},
           {"directory", dir.string()},
           {"granpipe_version", "synthetic"},
           {"summary", {{"dominant_wavelength_seeds", {{"dominant", 0}, {"of", 0}}}}},
           {"pooled",
            {{"distances", {{"n", 800}, {"pipe_length_m", 6.66}, {"fit", none}}},
             {"time_spectrum", none}}}};
    for (int i = 0; i < 16; ++i) {
        e["seeds"].push_back(seed * 100 + i);
        e["per_seed"]["plateau_e_kin_J"].push_back(n(rng) + shift);
        e["per_seed"]["peak_step"].push_back(30000 + 1000 * n(rng));
    }
    for (int i = 0; i < 800; ++i) e["pooled"]["distances"]["values_m"].push_back(ex(rng));
    std::ofstream(dir / "ensemble.json") << e.dump();
}

}  // namespace

TEST(CompareCommand, SyntheticEnsembles) {
    const fs::path d = scratch("compare");
    write_synthetic(d / "a", 0.0, 1);
    write_synthetic(d / "a2", 0.0, 2);
    write_synthetic(d / "shifted", 0.5, 3);
    ASSERT_EQ(granpipe(fmt::format("compare '{}' '{}'", (d / "a").string(), (d / "a2").string()),
                       d / "same.json"),
              0);
    const json same = read_json(d / "same.json");
    EXPECT_FALSE(same["different"].get<bool>());
    EXPECT_EQ(same["n_tests"].get<int>(), 3);
    ASSERT_EQ(  // diff's status: 1 when the two sides differ
        granpipe(fmt::format("compare '{}' '{}'", (d / "a").string(), (d / "shifted").string()),
                 d / "diff.json"),
        1);
    const json diff = read_json(d / "diff.json");
    EXPECT_TRUE(diff["different"].get<bool>());
    EXPECT_TRUE(diff["tests"]["plateau_e_kin_J"]["different_bonferroni"].get<bool>());
    EXPECT_TRUE(diff["tests"]["distance_distribution"]["different_bonferroni"].get<bool>());
    EXPECT_FALSE(diff["tests"]["peak_step"]["different_bonferroni"].get<bool>());
    EXPECT_EQ(granpipe(fmt::format("compare '{}' '{}'", (d / "a").string(),
                                   (d / "nothing.json").string())),
              2);
}
