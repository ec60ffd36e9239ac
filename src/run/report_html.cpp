#include "run/report_html.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/markup_text.hpp"
#include "run/analysis_json.hpp"
#include "run/ensemble_json.hpp"
#include "run/report_claims.hpp"
#include "run/report_page.hpp"
#include "run/report_sections.hpp"
#include "run/report_sweep.hpp"
#include "run/run_files.hpp"
#include "run/summary_json.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

std::string run_page(const fs::path& dir, std::uintmax_t embed_limit_bytes) {
    const fs::path summary_file = dir / run_files::kSummary;
    const auto summary = load<RunSummary>(summary_file, [&] { return read_run_summary(dir); });
    const auto analysis = load<AnalysisReport>(dir / run_files::kAnalysis, [&] {
        return read_analysis_report(dir / run_files::kAnalysis);
    });
    const std::optional<std::string> config = read_text(dir / run_files::kConfig);

    std::string scenario = dir.filename().string();
    std::string heading = "granpipe run";
    std::vector<std::string> items;
    if (const RunSummary* s = summary.value ? &*summary.value : nullptr) {
        scenario = s->scenario;
        heading = fmt::format("{} \u00b7 seed {}", s->scenario, s->seed);
        items = {s->status == "complete" ? "complete" : "blew up",
                 fmt::format("{} of {} steps", s->steps, s->planned_steps),
                 fmt::format("{} s simulated", report_number(s->time_s)),
                 fmt::format("{} grains, {} wall grains", s->grains, s->wall_grains),
                 fmt::format("{} integrator, dt = {} s", s->integrator, report_number(s->dt_s)),
                 fmt::format("{:.3g} s of stepping", s->wall_time_s)};
    } else if (const AnalysisReport* a = analysis.value ? &*analysis.value : nullptr) {
        heading = fmt::format("{} \u00b7 seed {}", a->run.scenario, a->run.seed);
    }

    std::string body = page_header(
        heading, fmt::format("granpipe run directory {}", dir.filename().string()), items,
        {{"claims", "Claims"},
         {"figures", "Figures"},
         {"timing", "Timing"},
         {"version", "Version"},
         {"config", "Configuration"}});

    body += report_heading("claims", "The paper's claims, measured");
    if (analysis.value) {
        body += claims_table(run_claims(*analysis.value), run_files::kAnalysis);
    } else if (analysis.present) {
        body +=
            missing_note(fmt::format("analysis.json could not be read ({}); `granpipe analyze {}` "
                                     "measures the claims again.",
                                     analysis.problem, dir.string()));
    } else {
        const std::string why =
            summary.value && summary.value->analysis
                ? fmt::format(" (summary.json: analysis {})", *summary.value->analysis)
                : "";
        body +=
            missing_note(fmt::format("No analysis: this run has no analysis.json{}; "
                                     "`granpipe analyze {}` measures the claims.",
                                     why, dir.string()));
    }

    const std::string no_figures =
        summary.value && summary.value->figures
            ? fmt::format("No figures (summary.json: figures {}); `granpipe plot {}` draws them.",
                          *summary.value->figures, dir.string())
            : fmt::format("No figures; `granpipe plot {}` draws them.", dir.string());
    body += figures_section(dir, no_figures, embed_limit_bytes);

    std::string timing_html;
    std::string version_html;
    if (const RunSummary* s = summary.value ? &*summary.value : nullptr) {
        std::vector<std::pair<std::string, std::string>> timing = {
            {"started", s->provenance ? s->provenance->started_utc : "(not recorded)"},
            {"ended", s->provenance ? s->provenance->ended_utc : "(not recorded)"},
            {"steps run", fmt::format("{} to {}", s->started_from_step, s->steps)},
            {"wall time stepping", fmt::format("{} s", report_number(s->wall_time_s))},
            {"steps per second", fmt::format("{:.0f}", s->steps_per_s)},
            {"grain steps per second", fmt::format("{:.3g}", s->grain_steps_per_s)},
            {"neighbour-list rebuilds", std::to_string(s->neighbor_rebuilds)}};
        timing_html = key_value_table(timing);
        version_html = s->provenance
                           ? key_value_table(provenance_rows(s->granpipe_version, *s->provenance))
                           : key_value_table({{"granpipe", s->granpipe_version},
                                              {"provenance", "not recorded in summary.json"}});
        if (s->blow_up) timing_html += missing_note("The run blew up: " + *s->blow_up);
    } else {
        const std::string why =
            summary.present ? fmt::format("summary.json could not be read ({})", summary.problem)
                            : "No summary.json: the run is incomplete, or still running";
        timing_html = missing_note(why + ".");
        version_html = timing_html;
    }
    body += report_heading("timing", "Timing") + timing_html;
    body += report_heading("version", "Version and provenance") + version_html;

    body += report_heading("config", "Configuration");
    body += config ? "<details open><summary>config.toml</summary>\n" + preformatted(*config) +
                         "</details>\n"
                   : missing_note("No config.toml.");
    body += "<footer>" +
            escape_markup(fmt::format("index.html of {}, written by granpipe from "
                                      "the files of this directory.",
                                      scenario)) +
            "</footer>\n";
    return report_page(heading, body);
}

std::string ensemble_page(const fs::path& dir, std::uintmax_t embed_limit_bytes) {
    const auto ensemble =
        load<EnsembleResult>(dir / kEnsembleFile, [&] { return read_ensemble(dir); });
    const EnsembleResult* e = ensemble.value ? &*ensemble.value : nullptr;
    const std::string heading =
        e ? fmt::format("{} \u00b7 ensemble of {} seeds", e->scenario, e->n_seeds)
          : "granpipe ensemble";
    std::vector<std::string> items;
    if (e) {
        items = {fmt::format("{} seeds", e->n_seeds), fmt::format("{} steps each", e->steps),
                 fmt::format("{} radii", e->radius_distribution)};
    }
    std::string body = page_header(
        heading, fmt::format("granpipe ensemble directory {}", dir.filename().string()), items,
        {{"claims", "Claims"},
         {"figures", "Figures"},
         {"seeds", "Seeds"},
         {"version", "Version"},
         {"config", "Configuration"}});
    body += report_heading("claims", "The paper's claims, across the seeds");
    if (e) {
        body += claims_table(ensemble_claims(*e), kEnsembleFile);
    } else {
        body += missing_note(
            ensemble.present
                ? fmt::format("ensemble.json could not be read ({}).", ensemble.problem)
                : "No ensemble.json: the ensemble is incomplete, or still running.");
    }
    body += figures_section(dir, "No figures of the pooled results.", embed_limit_bytes);

    body += report_heading("seeds", "Seeds and timing");
    std::optional<RunSummary> first;
    if (e) {
        std::vector<std::string> names;
        for (const std::uint64_t seed : e->seeds) names.push_back(seed_directory_name(seed));
        MemberRuns runs = member_runs(dir, names);
        for (std::size_t k = 0; k < runs.rows.size(); ++k)
            runs.rows[k].insert(runs.rows[k].begin(), TableCell{std::to_string(e->seeds[k]), ""});
        std::vector<std::string> header = kMemberRunColumns;
        header.insert(header.begin(), "seed");
        body += plain_table(header, runs.rows);
        body += report_paragraph(
            fmt::format("{} s of stepping over all seeds.", report_number(runs.wall_time_s)));
        first = std::move(runs.first);
    }

    body += report_heading("version", "Version and provenance");
    if (e) {
        if (first && first->provenance) {
            body += key_value_table(provenance_rows(e->granpipe_version, *first->provenance));
            body += report_paragraph(
                fmt::format("The build and host of seed {}, the first seed.", first->seed), "sub");
        } else {
            body += key_value_table({{"granpipe", e->granpipe_version}});
        }
    }
    body += report_heading("config", "Configuration");
    if (e && e->config && e->config->is_object()) {
        std::vector<std::pair<std::string, std::string>> rows;
        for (const auto& [key, value] : e->config->items())
            rows.emplace_back(key, value.is_string() ? value.get<std::string>() : value.dump());
        body += "<details open><summary>every key but scenario.seed (ensemble.json)</summary>\n" +
                key_value_table(rows, {"key", "value"}) + "</details>\n";
    } else {
        body += missing_note("The configuration is not recorded in ensemble.json.");
    }
    return report_page(heading, body);
}

}  // namespace

std::string report_html(const fs::path& dir, ReportKind kind, std::uintmax_t embed_limit_bytes) {
    switch (kind) {
        case ReportKind::Run:
            return run_page(dir, embed_limit_bytes);
        case ReportKind::Ensemble:
            return ensemble_page(dir, embed_limit_bytes);
        case ReportKind::Sweep:
            return sweep_page(dir, embed_limit_bytes);
    }
    throw std::logic_error("report_html: unknown ReportKind");
}

fs::path write_report(const fs::path& dir, ReportKind kind) {
    const fs::path file = dir / kReportFile;
    write_file_atomically(file, report_html(dir, kind));
    return file;
}

}  // namespace granpipe
