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
#include "run/run_files.hpp"
#include "run/summary_json.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

/// A results file read strictly, or why it could not be.
template <typename T>
struct Loaded {
    std::optional<T> value;
    std::string problem;  ///< empty when read, or when the file is absent
    bool present = false;
};

template <typename T, typename Read>
Loaded<T> load(const fs::path& file, Read read) {
    Loaded<T> loaded;
    std::error_code ec;
    loaded.present = fs::exists(file, ec);
    if (!loaded.present) return loaded;
    try {
        loaded.value = read();
    } catch (const std::exception& e) {
        loaded.problem = e.what();
    }
    return loaded;
}

std::optional<std::string> read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string number(double x) {
    return fmt::format("{:.4g}", x);
}

std::string facts(const std::vector<std::string>& items) {
    std::string html = "<ul class=\"facts\">";
    for (const std::string& item : items) html += "<li>" + escape_markup(item) + "</li>";
    return html + "</ul>\n";
}

std::string navigation(const std::vector<std::pair<std::string, std::string>>& parts) {
    std::string html = "<nav>";
    for (const auto& [id, text] : parts)
        html += fmt::format("<a href=\"#{}\">{}</a>", escape_markup(id), escape_markup(text));
    return html + "</nav>\n";
}

/// The title, what the directory is, its facts as badges, and links to the parts below.
std::string page_header(const std::string& heading, const std::string& what,
                        const std::vector<std::string>& items,
                        const std::vector<std::pair<std::string, std::string>>& parts) {
    return "<header>\n<h1>" + escape_markup(heading) + "</h1>\n" + report_paragraph(what, "sub") +
           facts(items) + "</header>\n" + navigation(parts);
}

/// What the directory lacks, in a box; a `command` in the text is shown as code.
std::string missing(const std::string& text) {
    std::string html = "<p class=\"missing\">";
    bool in_code = false;
    for (const char c : escape_markup(text)) {
        if (c == '`') {
            html += in_code ? "</code>" : "<code>";
            in_code = !in_code;
        } else {
            html += c;
        }
    }
    return html + (in_code ? "</code>" : "") + "</p>\n";
}

std::string figures_part(const fs::path& dir, const std::string& absent,
                         std::uintmax_t embed_limit_bytes) {
    std::string html = report_heading("figures", "Figures");
    const FigureGallery gallery =
        figure_gallery(dir / run_files::kFigures, run_files::kFigures, embed_limit_bytes);
    if (gallery.html.empty()) return html + missing(absent);
    if (!gallery.embedded) {
        html += report_paragraph(fmt::format(
            "The {} images total {:.1f} MB, more than a page should carry: they are linked "
            "from figures/, so keep this page beside that directory.",
            gallery.images, static_cast<double>(gallery.image_bytes) / 1e6));
    }
    return html + gallery.html;
}

std::vector<std::pair<std::string, std::string>> provenance_rows(const std::string& version,
                                                                 const RunProvenance& p) {
    std::string command;
    for (const std::string& arg : p.command_line) command += (command.empty() ? "" : " ") + arg;
    return {{"granpipe", version},
            {"git commit", p.git_commit + (p.git_dirty ? " (modified tree)" : "")},
            {"build type", p.build_type},
            {"compiler", p.compiler},
            {"host", p.host},
            {"threads", std::to_string(p.threads)},
            {"command line", command.empty() ? "(not recorded)" : command}};
}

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
                 fmt::format("{} s simulated", number(s->time_s)),
                 fmt::format("{} grains, {} wall grains", s->grains, s->wall_grains),
                 fmt::format("{} integrator, dt = {} s", s->integrator, number(s->dt_s)),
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
            missing(fmt::format("analysis.json could not be read ({}); `granpipe analyze {}` "
                                "measures the claims again.",
                                analysis.problem, dir.string()));
    } else {
        const std::string why =
            summary.value && summary.value->analysis
                ? fmt::format(" (summary.json: analysis {})", *summary.value->analysis)
                : "";
        body +=
            missing(fmt::format("No analysis: this run has no analysis.json{}; "
                                "`granpipe analyze {}` measures the claims.",
                                why, dir.string()));
    }

    const std::string no_figures =
        summary.value && summary.value->figures
            ? fmt::format("No figures (summary.json: figures {}); `granpipe plot {}` draws them.",
                          *summary.value->figures, dir.string())
            : fmt::format("No figures; `granpipe plot {}` draws them.", dir.string());
    body += figures_part(dir, no_figures, embed_limit_bytes);

    std::string timing_html;
    std::string version_html;
    if (const RunSummary* s = summary.value ? &*summary.value : nullptr) {
        std::vector<std::pair<std::string, std::string>> timing = {
            {"started", s->provenance ? s->provenance->started_utc : "(not recorded)"},
            {"ended", s->provenance ? s->provenance->ended_utc : "(not recorded)"},
            {"steps run", fmt::format("{} to {}", s->started_from_step, s->steps)},
            {"wall time stepping", fmt::format("{} s", number(s->wall_time_s))},
            {"steps per second", fmt::format("{:.0f}", s->steps_per_s)},
            {"grain steps per second", fmt::format("{:.3g}", s->grain_steps_per_s)},
            {"neighbour-list rebuilds", std::to_string(s->neighbor_rebuilds)}};
        timing_html = key_value_table(timing);
        version_html = s->provenance
                           ? key_value_table(provenance_rows(s->granpipe_version, *s->provenance))
                           : key_value_table({{"granpipe", s->granpipe_version},
                                              {"provenance", "not recorded in summary.json"}});
        if (s->blow_up) timing_html += missing("The run blew up: " + *s->blow_up);
    } else {
        const std::string why =
            summary.present ? fmt::format("summary.json could not be read ({})", summary.problem)
                            : "No summary.json: the run is incomplete, or still running";
        timing_html = missing(why + ".");
        version_html = timing_html;
    }
    body += report_heading("timing", "Timing") + timing_html;
    body += report_heading("version", "Version and provenance") + version_html;

    body += report_heading("config", "Configuration");
    body += config ? "<details open><summary>config.toml</summary>\n" + preformatted(*config) +
                         "</details>\n"
                   : missing("No config.toml.");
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
        body += missing(ensemble.present
                            ? fmt::format("ensemble.json could not be read ({}).", ensemble.problem)
                            : "No ensemble.json: the ensemble is incomplete, or still running.");
    }
    body += figures_part(dir, "No figures of the pooled results.", embed_limit_bytes);

    body += report_heading("seeds", "Seeds and timing");
    std::vector<std::vector<TableCell>> seeds;
    std::optional<RunSummary> first;
    double wall = 0.0;
    if (e) {
        for (const std::uint64_t seed : e->seeds) {
            const std::string name = seed_directory_name(seed);
            const auto s = load<RunSummary>(dir / name / run_files::kSummary,
                                            [&] { return read_run_summary(dir / name); });
            const bool page = fs::exists(dir / name / kReportFile);
            std::vector<TableCell> row = {{std::to_string(seed), ""},
                                          {name, page ? name + "/" + kReportFile : ""}};
            if (s.value) {
                row.push_back({s.value->status, ""});
                row.push_back({std::to_string(s.value->steps), ""});
                row.push_back({number(s.value->wall_time_s), ""});
                row.push_back({fmt::format("{:.0f}", s.value->steps_per_s), ""});
                wall += s.value->wall_time_s;
                if (!first) first = s.value;
            } else {
                row.push_back({s.present ? "unreadable summary.json" : "no summary.json", ""});
            }
            seeds.push_back(std::move(row));
        }
        body += plain_table({"seed", "directory", "status", "steps", "wall time (s)", "steps/s"},
                            seeds);
        body += report_paragraph(fmt::format("{} s of stepping over all seeds.", number(wall)));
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
        body += missing("The configuration is not recorded in ensemble.json.");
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
    }
    throw std::logic_error("report_html: unknown ReportKind");
}

fs::path write_report(const fs::path& dir, ReportKind kind) {
    const fs::path file = dir / kReportFile;
    write_file_atomically(file, report_html(dir, kind));
    return file;
}

}  // namespace granpipe
