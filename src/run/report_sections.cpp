#include "run/report_sections.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "io/markup_text.hpp"
#include "run/report_html.hpp"
#include "run/report_page.hpp"
#include "run/run_files.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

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

}  // namespace

std::optional<std::string> read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string report_number(double x) {
    return fmt::format("{:.4g}", x);
}

/// The title, what the directory is, its facts as badges, and links to the parts below.
std::string page_header(const std::string& heading, const std::string& what,
                        const std::vector<std::string>& items,
                        const std::vector<std::pair<std::string, std::string>>& parts) {
    return "<header>\n<h1>" + escape_markup(heading) + "</h1>\n" + report_paragraph(what, "sub") +
           facts(items) + "</header>\n" + navigation(parts);
}

/// What the directory lacks, in a box; a `command` in the text is shown as code.
std::string missing_note(const std::string& text) {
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

std::string figures_section(const fs::path& dir, const std::string& absent,
                            std::uintmax_t embed_limit_bytes) {
    std::string html = report_heading("figures", "Figures");
    const FigureGallery gallery =
        figure_gallery(dir / run_files::kFigures, run_files::kFigures, embed_limit_bytes);
    if (gallery.html.empty()) return html + missing_note(absent);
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

MemberRuns member_runs(const fs::path& dir, const std::vector<std::string>& names) {
    MemberRuns runs;
    for (const std::string& name : names) {
        const fs::path member = dir / name;
        const bool page = fs::exists(member / kReportFile);
        std::vector<TableCell> row = {{name, page ? name + "/" + kReportFile : ""}};
        const auto s = load<RunSummary>(member / run_files::kSummary,
                                        [&] { return read_run_summary(member); });
        if (s.value) {
            row.push_back({s.value->status, ""});
            row.push_back({std::to_string(s.value->steps), ""});
            row.push_back({report_number(s.value->wall_time_s), ""});
            row.push_back({fmt::format("{:.0f}", s.value->steps_per_s), ""});
            runs.wall_time_s += s.value->wall_time_s;
            if (!runs.first) runs.first = s.value;
        } else {
            row.push_back({s.present ? "unreadable summary.json" : "no summary.json", ""});
        }
        runs.rows.push_back(std::move(row));
    }
    return runs;
}

}  // namespace granpipe
