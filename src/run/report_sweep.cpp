#include "run/report_sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "run/report_html.hpp"
#include "run/report_page.hpp"
#include "run/report_sections.hpp"
#include "run/run_files.hpp"
#include "run/summary_json.hpp"
#include "run/sweep.hpp"
#include "run/sweep_collect.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

/// The measures of sweep.json a reader looks at first, with their units.
constexpr std::pair<const char*, const char*> kShownMeasures[] = {
    {"mass_flux_kg_s", "mass flux (kg/s)"},   {"mean_speed_m_s", "mean speed (m/s)"},
    {"mean_area_fraction", "area fraction"},  {"density_fluctuation", "density fluctuation"},
    {"plugs_per_sample", "plugs per sample"},
};

std::string json_text(const nlohmann::json& v) {
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number()) return report_number(v.get<double>());
    return v.dump();
}

/// "mean ± standard error" of one measure of a point, "-" when not measured.
std::string measure_text(const nlohmann::json& m) {
    if (!m.is_object() || !m.contains("mean") || m["mean"].is_null()) return "-";
    std::string text = report_number(m["mean"].get<double>());
    if (m.contains("standard_error") && !m["standard_error"].is_null())
        text += " \u00b1 " + report_number(m["standard_error"].get<double>());
    return text;
}

std::string regimes_text(const nlohmann::json& regimes) {
    std::string text;
    for (const auto& [name, count] : regimes.items())
        text += fmt::format("{}{} {}", text.empty() ? "" : ", ", count.get<long long>(), name);
    return text.empty() ? "-" : text;
}

std::string points_table(const nlohmann::json& sweep) {
    std::vector<std::string> header;
    for (const auto& key : sweep.at("keys")) header.push_back(key.get<std::string>());
    for (const char* h : {"members", "regimes", "smallest margin"}) header.emplace_back(h);
    for (const auto& [name, label] : kShownMeasures) header.emplace_back(label);
    std::vector<std::vector<TableCell>> rows;
    for (const auto& point : sweep.at("points")) {
        std::vector<TableCell> row;
        for (const auto& key : sweep.at("keys"))
            row.push_back({json_text(point.at("values").at(key.get<std::string>())), ""});
        row.push_back({json_text(point.at("members")), ""});
        row.push_back({regimes_text(point.at("regimes")), ""});
        row.push_back({json_text(point.at("smallest_margin")), ""});
        for (const auto& [name, label] : kShownMeasures)
            row.push_back({measure_text(point.at("measures").value(name, nlohmann::json())), ""});
        rows.push_back(std::move(row));
    }
    return plain_table(header, rows);
}

/// The names of the member directories (those holding a run.json), in order.
std::vector<std::string> member_directories(const fs::path& dir) {
    std::vector<std::string> members;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec))
        if (entry.is_directory() && fs::exists(entry.path() / run_files::kRun))
            members.push_back(entry.path().filename().string());
    std::sort(members.begin(), members.end());
    return members;
}

}  // namespace

std::string sweep_page(const fs::path& dir, std::uintmax_t embed_limit_bytes) {
    const auto sweep = load<nlohmann::json>(dir / kSweepJsonFile, [&] {
        std::ifstream in(dir / kSweepJsonFile);
        nlohmann::json j = nlohmann::json::parse(in);
        (void)j.at("keys"), (void)j.at("points");
        return j;
    });
    const std::vector<std::string> members = member_directories(dir);
    std::vector<std::string> items = {fmt::format("{} member directories", members.size())};
    std::string heading = "granpipe sweep";
    if (sweep.value) {
        std::string keys;
        for (const auto& key : sweep.value->at("keys"))
            keys += (keys.empty() ? "" : ", ") + key.get<std::string>();
        heading = fmt::format("sweep of {}", keys.empty() ? "seeds" : keys);
        items.push_back(fmt::format("{} grid points", sweep.value->at("points").size()));
    }
    std::string body = page_header(
        heading, fmt::format("granpipe sweep directory {}", dir.filename().string()), items,
        {{"points", "Grid points"},
         {"figures", "Figures"},
         {"members", "Members"},
         {"version", "Version"},
         {"config", "Definition"}});

    body += report_heading("points", "Regimes and measures per grid point");
    if (sweep.value) {
        body += points_table(*sweep.value);
        body += report_paragraph(
            "Mean \u00b1 standard error over the seeds of a point (sweep.json); the margin is "
            "how far the nearest regime threshold is (docs/regimes.md).",
            "legend");
    } else {
        body += missing_note(
            sweep.present ? fmt::format("sweep.json could not be read ({}).", sweep.problem)
                          : "No sweep.json: the sweep is incomplete; the same `granpipe sweep` "
                            "command finishes it.");
    }
    body += figures_section(dir, "No figures of the sweep.", embed_limit_bytes);

    body += report_heading("members", "Members and timing");
    const MemberRuns runs = member_runs(dir, members);
    body += plain_table(kMemberRunColumns, runs.rows);
    body += report_paragraph(
        fmt::format("{} s of stepping over all members.", report_number(runs.wall_time_s)));
    const std::optional<RunSummary>& first = runs.first;

    body += report_heading("version", "Version and provenance");
    if (first && first->provenance) {
        body += key_value_table(provenance_rows(first->granpipe_version, *first->provenance));
        body += report_paragraph("The build and host of the first member.", "sub");
    } else {
        body += missing_note("No member has a summary.json yet.");
    }
    body += report_heading("config", "Definition");
    const std::optional<std::string> definition = read_text(dir / kSweepDefinitionFile);
    body += definition ? "<details open><summary>sweep.toml</summary>\n" +
                             preformatted(*definition) + "</details>\n"
                       : missing_note("No sweep.toml.");
    return report_page(heading, body);
}

}  // namespace granpipe
