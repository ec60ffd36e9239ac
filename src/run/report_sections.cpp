#include "run/report_sections.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "io/markup_text.hpp"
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

}  // namespace granpipe
