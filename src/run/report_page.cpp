#include "run/report_page.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/error.hpp"
#include "io/markup_text.hpp"
#include "run/html_text.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

// Phone first: one column, tables that scroll sideways inside their box, images no wider
// than the screen; from 760 px the figures sit two to a row.
constexpr const char* kStyle = R"css(
:root{--fg:#1c2330;--muted:#5a6473;--line:#d9dee5;--panel:#f4f6f9;--accent:#24507a;
--ok:#17692e;--ok-bg:#e3f3e7;--no:#a8241a;--no-bg:#fbe7e5;--maybe:#7a5200;--maybe-bg:#fdf1d3}
*{box-sizing:border-box}
html{-webkit-text-size-adjust:100%}
body{margin:0;color:var(--fg);background:#fff;
font:16px/1.5 system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif}
main{max-width:1180px;margin:0 auto;padding:12px 14px 40px}
header{border-bottom:3px solid var(--accent);padding:6px 0 10px;margin-bottom:8px}
h1{font-size:1.5em;line-height:1.2;margin:.2em 0;color:var(--accent)}
h2{font-size:1.2em;margin:1.6em 0 .5em;padding-bottom:.2em;border-bottom:1px solid var(--line)}
p{margin:.4em 0}
.sub{color:var(--muted)}
.facts{display:flex;flex-wrap:wrap;gap:6px;margin:8px 0 0;padding:0;list-style:none}
.facts li{background:var(--panel);border:1px solid var(--line);border-radius:14px;padding:1px 10px;
font-size:.9em}
nav{margin:8px 0;font-size:.92em}
nav a{margin-right:12px}
a{color:var(--accent)}
.scroll{overflow-x:auto;-webkit-overflow-scrolling:touch;border:1px solid var(--line);border-radius:6px}
table{border-collapse:collapse;width:100%;font-size:.92em}
.legend{color:var(--muted);font-size:.85em;margin:4px 2px}
th,td{text-align:left;vertical-align:top;padding:6px 9px;border-bottom:1px solid var(--line)}
th{background:var(--panel);white-space:nowrap;font-weight:600}
tr:last-child td,tr:last-child th{border-bottom:0}
table.kv th{width:1%;background:none}
td.claim{font-weight:600;white-space:nowrap}
td.statement{min-width:11em}
td.statement .quantity{display:block;color:var(--muted);font-size:.88em}
td.value{white-space:nowrap;font-variant-numeric:tabular-nums}
td.note{color:var(--muted);font-size:.9em;min-width:16em}
td.verdict span{display:inline-block;white-space:nowrap;font-weight:600;border-radius:4px;
padding:0 7px}
td.supported span{color:var(--ok);background:var(--ok-bg)}
td.not-supported span{color:var(--no);background:var(--no-bg)}
td.inconclusive span{color:var(--maybe);background:var(--maybe-bg)}
td.measured span{color:var(--muted);font-weight:400}
td.unavailable span{color:var(--muted);font-weight:400;font-style:italic}
@media (max-width:640px){
body{font-size:15px}
main{padding:10px 10px 32px}
table.claims,table.claims tbody{display:block}
table.claims thead{display:none}
table.claims tr{display:grid;grid-template-columns:2.4em auto 1fr;column-gap:8px;row-gap:2px;
padding:8px 6px;border-bottom:1px solid var(--line)}
table.claims tr:last-child{border-bottom:0}
table.claims td{border:0;padding:0;min-width:0}
table.claims td.claim{grid-row:1 / span 3}
table.claims td.statement{grid-column:2 / span 2}
table.claims td.value{grid-column:2;white-space:normal}
table.claims td.verdict{grid-column:3}
table.claims td.note{grid-column:2 / span 2;min-width:0}
}
.gallery{display:grid;grid-template-columns:1fr;gap:18px}
@media (min-width:760px){.gallery{grid-template-columns:1fr 1fr}}
figure{margin:0}
figure img{display:block;max-width:100%;height:auto;border:1px solid var(--line);border-radius:4px}
figcaption{color:var(--muted);font-size:.85em;margin-top:3px;overflow-wrap:anywhere}
.missing{background:var(--maybe-bg);border-left:4px solid var(--maybe);padding:8px 12px;
border-radius:4px}
pre{background:var(--panel);border:1px solid var(--line);border-radius:6px;padding:10px 12px;
overflow-x:auto;font-size:.85em;line-height:1.4;margin:0}
code{font-size:.92em}
details summary{cursor:pointer;color:var(--accent);margin:4px 0}
footer{margin-top:2em;color:var(--muted);font-size:.85em}
)css";

// Reports how many images decoded; a test reads the attribute from the dumped DOM.
constexpr const char* kScript =
    "window.addEventListener('load',function(){var m=document.images,n=0;"
    "for(var i=0;i<m.length;i++){if(m[i].complete&&m[i].naturalWidth>0)n++;}"
    "document.body.setAttribute('data-images-loaded',n+'/'+m.length);});";

std::string attribute(const char* name, const std::string& value) {
    return value.empty() ? std::string() : fmt::format(" {}=\"{}\"", name, escape_markup(value));
}

/// The value cell's content: "1.739 ± 0.007", "(1.739 ± 0.007) ×10<sup>−3</sup>".
std::string number_html(const ClaimRow& row) {
    if (!row.value) return "";
    const NumberText t = format_number(*row.value, row.uncertainty, row.integral);
    std::string body = escape_markup(t.value);
    if (t.uncertainty) body += " \u00b1 " + escape_markup(*t.uncertainty);
    if (t.exponent == 0) return body;
    if (t.uncertainty) body = "(" + body + ")";
    const std::string exponent =
        t.exponent < 0 ? fmt::format("\u2212{}", -t.exponent) : fmt::format("{}", t.exponent);
    return body + " \u00d710<sup>" + exponent + "</sup>";
}

/// The figures granpipe draws, in the gallery's order (the paper's figures first, in the
/// paper's order, then the analysis figures), with what each shows; a file is known by the
/// longest prefix of its stem. Other files follow by name.
struct KnownFigure {
    const char* prefix;
    const char* caption;
};
constexpr KnownFigure kKnownFigures[] = {
    {"energy", "Energy history (the paper's Fig. 4)"},
    {"spacetime_lab", "Density in space and time, lab frame (Fig. 5)"},
    {"spacetime_comoving", "Density in space and time, in the frame of the dense bands"},
    {"snapshot", "The pipe at one step, folded (grains coloured by speed)"},
    {"enlargement", "Enlargement of part of the pipe (Fig. 3)"},
    {"density_profile", "Area fraction along the pipe, final state"},
    {"plug_distances", "Distances between plugs and the fits to their tail (claim 6)"},
    {"spatial_spectrum", "Spatial spectrum of the density (claim 2c)"},
    {"time_spectrum", "Spectrum in time of the grain counts in fixed windows"},
    {"time_spectrum_slope", "Local slope of the spectrum in time"},
    {"velocity_profile", "Axial velocity across the pipe (claim 3)"},
};

/// The index into kKnownFigures of the longest prefix of `stem`; its size when none.
std::size_t known_figure(const std::string& stem) {
    std::size_t best = std::size(kKnownFigures);
    std::size_t best_length = 0;
    for (std::size_t k = 0; k < std::size(kKnownFigures); ++k) {
        const std::string prefix = kKnownFigures[k].prefix;
        if (stem.rfind(prefix, 0) == 0 && prefix.size() > best_length) {
            best = k;
            best_length = prefix.size();
        }
    }
    return best;
}

std::string caption_of(const fs::path& file) {
    const std::size_t k = known_figure(file.stem().string());
    const std::string name = file.filename().string();
    return k < std::size(kKnownFigures) ? std::string(kKnownFigures[k].caption) + " \u00b7 " + name
                                        : name;
}

std::string read_bytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw EnvironmentError(fmt::format("{}: cannot be read", file.string()));
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

const char* image_mime(const fs::path& file) {
    const std::string ext = file.extension().string();
    if (ext == ".png") return "image/png";
    if (ext == ".svg") return "image/svg+xml";
    return nullptr;
}

}  // namespace

std::string report_page(const std::string& title, const std::string& body) {
    return fmt::format(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
        "img-src data: file: 'self'; style-src 'unsafe-inline'; script-src 'unsafe-inline'\">\n"
        "<meta name=\"generator\" content=\"granpipe\">\n"
        "<title>{}</title>\n<style>{}</style>\n<script>{}</script>\n</head>\n"
        "<body>\n<main>\n{}</main>\n</body>\n</html>\n",
        escape_markup(title), kStyle, kScript, body);
}

std::string report_heading(const std::string& id, const std::string& heading) {
    return fmt::format("<h2{}>{}</h2>\n", attribute("id", id), escape_markup(heading));
}

std::string report_paragraph(const std::string& text, const std::string& css_class) {
    return fmt::format("<p{}>{}</p>\n", attribute("class", css_class), escape_markup(text));
}

std::string claims_table(const std::vector<ClaimRow>& rows, const std::string& file) {
    std::string html =
        "<div class=\"scroll\"><table class=\"claims\">\n<thead><tr><th>Claim</th><th>The paper, "
        "and what is measured</th>"
        "<th>Measured</th><th>Verdict</th><th>Note</th></tr></thead>\n<tbody>\n";
    for (const ClaimRow& row : rows) {
        html += fmt::format(
            "<tr><td class=\"claim\">{}</td><td class=\"statement\">{}{}</td>"
            "<td class=\"value\"{}{}>{}</td>"
            "<td class=\"verdict {}\"{}><span>{}</span></td><td class=\"note\">{}</td></tr>\n",
            escape_markup(row.claim), escape_markup(row.statement),
            row.quantity.empty()
                ? ""
                : "<span class=\"quantity\">" + escape_markup(row.quantity) + "</span>",
            attribute("data-key", row.value ? row.value_key : ""),
            attribute("data-uncertainty-key", row.uncertainty ? row.uncertainty_key : ""),
            number_html(row), tone_class(row.tone), attribute("data-key", row.verdict_key),
            escape_markup(row.verdict), escape_markup(row.note));
    }
    return html + "</tbody>\n</table></div>\n" +
           report_paragraph(
               fmt::format("Each number and verdict as {} holds it; \u00b1 one standard error. "
                           "The verdicts are the analysis's own tests (docs/analysis.md); "
                           "\"measured\": a number without a test.",
                           file),
               "legend");
}

std::string key_value_table(const std::vector<std::pair<std::string, std::string>>& rows,
                            const std::pair<std::string, std::string>& header) {
    std::vector<std::vector<TableCell>> cells;
    for (const auto& [key, value] : rows) cells.push_back({{key, ""}, {value, ""}});
    std::vector<std::string> names;
    if (!header.first.empty() || !header.second.empty()) names = {header.first, header.second};
    return plain_table(names, cells);
}

std::string plain_table(const std::vector<std::string>& header,
                        const std::vector<std::vector<TableCell>>& rows) {
    // In a table without a header, the first column names the row (class kv).
    std::string html = header.empty() ? "<div class=\"scroll\"><table class=\"kv\">\n"
                                      : "<div class=\"scroll\"><table>\n";
    if (!header.empty()) {
        html += "<thead><tr>";
        for (const std::string& h : header) html += "<th>" + escape_markup(h) + "</th>";
        html += "</tr></thead>\n";
    }
    html += "<tbody>\n";
    for (const auto& row : rows) {
        html += "<tr>";
        for (std::size_t k = 0; k < row.size(); ++k) {
            const TableCell& cell = row[k];
            const std::string text =
                cell.href.empty() ? escape_markup(cell.text)
                                  : fmt::format("<a href=\"{}\">{}</a>", escape_markup(cell.href),
                                                escape_markup(cell.text));
            html += header.empty() && k == 0 ? "<th>" + text + "</th>" : "<td>" + text + "</td>";
        }
        html += "</tr>\n";
    }
    return html + "</tbody>\n</table></div>\n";
}

std::string preformatted(const std::string& text) {
    return "<pre>" + escape_markup(text) + "</pre>\n";
}

FigureGallery figure_gallery(const fs::path& figures_dir, const std::string& link_prefix,
                             std::uintmax_t embed_limit_bytes) {
    FigureGallery gallery;
    std::error_code ec;
    if (!fs::is_directory(figures_dir, ec)) return gallery;
    std::vector<fs::path> images;
    std::vector<fs::path> others;
    for (const auto& entry : fs::directory_iterator(figures_dir)) {
        const std::string name = entry.path().filename().string();
        if (!entry.is_regular_file() || name.empty() || name[0] == '.') continue;
        (image_mime(entry.path()) ? images : others).push_back(entry.path());
    }
    auto order = [](const fs::path& a, const fs::path& b) {
        const std::size_t ra = known_figure(a.stem().string());
        const std::size_t rb = known_figure(b.stem().string());
        return ra != rb ? ra < rb : a.filename() < b.filename();
    };
    std::sort(images.begin(), images.end(), order);
    std::sort(others.begin(), others.end(), order);
    for (const fs::path& f : images) gallery.image_bytes += fs::file_size(f);
    gallery.images = images.size();
    gallery.embedded = gallery.image_bytes <= embed_limit_bytes;
    if (images.empty() && others.empty()) return gallery;

    std::string html;
    if (!images.empty()) {
        html += "<div class=\"gallery\">\n";
        for (const fs::path& f : images) {
            const std::string name = f.filename().string();
            const std::string src = gallery.embedded ? data_uri(image_mime(f), read_bytes(f))
                                                     : link_prefix + "/" + name;
            html += fmt::format(
                "<figure><img src=\"{}\" alt=\"{}\" loading=\"eager\"><figcaption>{}</figcaption>"
                "</figure>\n",
                escape_markup(src), escape_markup(f.stem().string()), escape_markup(caption_of(f)));
        }
        html += "</div>\n";
    }
    if (!others.empty()) {
        html += "<p>Other files: ";
        for (std::size_t k = 0; k < others.size(); ++k) {
            const std::string name = others[k].filename().string();
            html += fmt::format("{}<a href=\"{}\">{}</a>", k ? ", " : "",
                                escape_markup(link_prefix + "/" + name), escape_markup(name));
        }
        html += "</p>\n";
    }
    gallery.html = std::move(html);
    return gallery;
}

}  // namespace granpipe
