// `granpipe analyze DIR [--bootstrap N] [--threshold PHI] [--no-figures]`: measures the
// paper's claims on a finished run and writes DIR/analysis.json (and the analysis
// figures), then DIR/index.html. Runs automatically at the end of `granpipe run` unless
// --no-analysis.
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
#include "run/report_html.hpp"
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

void print_headline(const AnalysisReport& j) {
    if (const FlowSection* flow = j.flow.get(); flow && flow->jammed)
        std::printf("flow: %s\n", flow->criterion.c_str());
    if (const TransitionSection* t = j.transition.get()) {
        std::printf(
            "transition: departure step %lld, peak step %lld; plateau e_kin %.4g J (rel. fluct. "
            "%.3g), e_rot/e_kin %.3g\n",
            static_cast<long long>(t->departure_step), static_cast<long long>(t->peak_step),
            t->plateau_e_kin.mean, t->plateau_e_kin.relative_fluctuation,
            t->plateau_rot_over_kin.mean);
    }
    if (const PlugsSection* p = j.plugs.get()) {
        std::printf(
            "plugs: %.2f per sample; tracked velocity %.4g m/s, pattern %.4g m/s, centre of mass "
            "%.4g m/s; %zu merges, %zu splits\n",
            p->count_per_sample.mean.value_or(0.0), p->velocity.plug_m_s,
            p->velocity.pattern_m_s.median.value_or(0.0), p->velocity.com_m_s, p->events.merges,
            p->events.splits);
    }
    if (const DistancesSection* d = j.distances.get()) {
        if (const analysis::PowerLawAnalysis* f = d->fit.get()) {
            std::printf(
                "distances: n = %zu, power law alpha %.3g +- %.2g (x_min %.3g m), bootstrap p "
                "%.3g: %s\n",
                d->n, f->power_law.alpha, f->power_law.alpha_error, f->power_law.xmin,
                f->goodness_of_fit.p_value, f->verdict.c_str());
        } else {
            std::printf("distances: n = %zu; fit: %s\n", d->n, d->fit.reason().c_str());
        }
    }
    if (const SpatialSection* s = j.spatial_spectrum.get()) {
        std::printf("wavelength: peak %.3g m, p_global %.3g: %s\n", s->peak_wavelength_m,
                    s->p_global, s->dominant ? "dominant" : "no dominant wavelength");
    }
    if (const TimeSpectrumSection* t = j.time_spectrum.get()) {
        if (const SlopeFit* s = t->slope.get()) {
            std::printf(
                "time spectrum: alpha %.3g +- %.2g over %.3g-%.3g Hz (%.2g decades, straight, "
                "below the grain passage %.3g Hz)\n",
                s->alpha, s->alpha_error, s->f_lo_hz, s->f_hi_hz, s->decades, t->grain_passage_hz);
        } else {
            std::printf("time spectrum: no slope: %s\n", t->slope.reason().c_str());
        }
    }
    if (const ProfileSection* v = j.velocity_profile.get()) {
        std::printf("velocity profile: relative curvature %.3g, flatness %.3g: %s\n",
                    v->relative_curvature, v->flatness, v->flat ? "flat" : "not flat");
    }
}

int analyze(const AnalyzeOptions& o) {
    const std::filesystem::path dir(o.directory);
    require_run_files(dir, "analyze",
                      {run_files::kConfig, run_files::kEnergies, run_files::kDensity});
    if (!o.no_figures) require_figure_tools({});  // before analysis.json is written
    const AnalysisReport j = write_run_analysis(dir, o.analysis);
    print_headline(j);
    if (!o.no_figures) {
        const std::string format =
            o.format.empty() ? open_run(dir).config.output.figure_format : o.format;
        FigureRequest request;
        request.format = format;
        request.analysis = &j;
        make_figures(dir, request);
    }
    write_report(dir, ReportKind::Run);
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
