// `granpipe analyze DIR [--bootstrap N] [--threshold PHI] [--no-figures]`: measures the
// paper's claims on a finished run and writes DIR/analysis.json (and the analysis
// figures). Runs automatically at the end of `granpipe run` unless --no-analysis.
#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/number_flags.hpp"
#include "cli/run_directory.hpp"
#include "core/error.hpp"
#include "run/analysis_figures.hpp"
#include "run/analysis_report.hpp"
#include "run/figures.hpp"
#include "run/run_data.hpp"
#include "run/run_files.hpp"

namespace granpipe::cli {

namespace {

struct AnalyzeOptions {
    std::string directory;
    AnalysisOptions analysis;
    bool no_figures = false;
    std::string format;
};

void print_headline(const nlohmann::json& j) {
    auto avail = [&](const char* k) { return j.contains(k) && j[k].value("available", false); };
    if (avail("flow") && j["flow"].value("jammed", false))
        std::printf("flow: %s\n", j["flow"].value("criterion", std::string()).c_str());
    if (avail("transition")) {
        const auto& t = j["transition"];
        std::printf(
            "transition: departure step %lld, peak step %lld; plateau e_kin %.4g J (rel. fluct. "
            "%.3g), e_rot/e_kin %.3g\n",
            t["departure_step"].get<long long>(), t["peak_step"].get<long long>(),
            t["plateau_e_kin"].value("mean", 0.0),
            t["plateau_e_kin"].value("relative_fluctuation", 0.0),
            t["plateau_rot_over_kin"].value("mean", 0.0));
    }
    if (avail("plugs")) {
        const auto& p = j["plugs"];
        std::printf(
            "plugs: %.2f per sample; tracked velocity %.4g m/s, pattern %.4g m/s, centre of mass "
            "%.4g m/s; %d merges, %d splits\n",
            p["count_per_sample"].value("mean", 0.0), p["velocity"].value("plug_m_s", 0.0),
            p["velocity"]["pattern_m_s"].value("median", 0.0), p["velocity"].value("com_m_s", 0.0),
            p["events"].value("merges", 0), p["events"].value("splits", 0));
    }
    if (avail("distances")) {
        const auto& f = j["distances"]["fit"];
        if (f.value("available", false)) {
            std::printf(
                "distances: n = %zu, power law alpha %.3g +- %.2g (x_min %.3g m), bootstrap p "
                "%.3g: %s\n",
                j["distances"].value("n", std::size_t{0}), f["power_law"].value("alpha", 0.0),
                f["power_law"].value("alpha_error", 0.0), f["power_law"].value("xmin", 0.0),
                f["goodness_of_fit"].value("p_value", 0.0),
                f.value("verdict", std::string()).c_str());
        } else {
            std::printf("distances: n = %zu; fit: %s\n", j["distances"].value("n", std::size_t{0}),
                        f.value("reason", std::string()).c_str());
        }
    }
    if (avail("spatial_spectrum")) {
        const auto& s = j["spatial_spectrum"];
        std::printf("wavelength: peak %.3g m, p_global %.3g: %s\n",
                    s.value("peak_wavelength_m", 0.0), s.value("p_global", 1.0),
                    s.value("dominant", false) ? "dominant" : "no dominant wavelength");
    }
    if (avail("time_spectrum")) {
        const auto& s = j["time_spectrum"]["slope"];
        if (s.value("available", false)) {
            std::printf(
                "time spectrum: alpha %.3g +- %.2g over %.3g-%.3g Hz (%.2g decades, straight, "
                "below the grain passage %.3g Hz)\n",
                s.value("alpha", 0.0), s.value("alpha_error", 0.0), s.value("f_lo_hz", 0.0),
                s.value("f_hi_hz", 0.0), s.value("decades", 0.0),
                j["time_spectrum"].value("grain_passage_hz", 0.0));
        } else {
            std::printf("time spectrum: no slope: %s\n", s.value("reason", std::string()).c_str());
        }
    }
    if (avail("velocity_profile")) {
        const auto& v = j["velocity_profile"];
        std::printf("velocity profile: relative curvature %.3g, flatness %.3g: %s\n",
                    v.value("relative_curvature", 0.0), v.value("flatness", 0.0),
                    v.value("flat", false) ? "flat" : "not flat");
    }
}

int analyze(const AnalyzeOptions& o) {
    const std::filesystem::path dir(o.directory);
    require_run_files(dir, "analyze",
                      {run_files::kConfig, run_files::kEnergies, run_files::kDensity});
    const nlohmann::json j = write_run_analysis(dir, o.analysis);
    print_headline(j);
    if (!o.no_figures) {
        const std::string format =
            o.format.empty() ? open_run(dir).config.output.figure_format : o.format;
        FigureRequest request;
        request.format = format;
        request.analysis = &j;
        make_figures(dir, request);
    }
    std::printf("granpipe: analysis in %s/%s\n", dir.c_str(), run_files::kAnalysis);
    return 0;
}

}  // namespace

void add_analyze_command(CLI::App& app, Action& action) {
    auto opt = std::make_shared<AnalyzeOptions>();
    auto* cmd = app.add_subcommand(
        "analyze", "Measure the paper's claims on a run directory (writes analysis.json)");
    cmd->add_option("directory", opt->directory, "run directory")->required();
    cmd->add_option("--bootstrap", opt->analysis.n_bootstrap,
                    "bootstrap replicates of the power-law test")
        ->capture_default_str()
        ->check(integer_in(1, 1000000));
    cmd->add_option("--threshold", opt->analysis.plug_threshold,
                    "plug criterion: dense if phi >= this (default: --dense-fraction times the "
                    "channel's dense packing)")
        ->check(real_in(0.0, 1.0));
    cmd->add_option("--dense-fraction", opt->analysis.dense_fraction,
                    "plug criterion: dense if phi >= this fraction of the dense packing")
        ->capture_default_str()
        ->check(real_in(0.5, 1.0));
    cmd->add_option("--min-tail", opt->analysis.min_tail, "smallest power-law tail")
        ->capture_default_str()
        ->check(integer_in(2, 100000000));
    cmd->add_flag("--no-figures", opt->no_figures, "do not draw figures");
    cmd->add_option("--format", opt->format, "figure format (default: the run's)")
        ->check(CLI::IsMember({"png", "svg", "pdf"}));
    cmd->callback([&action, opt] { action = [opt] { return analyze(*opt); }; });
}

}  // namespace granpipe::cli
