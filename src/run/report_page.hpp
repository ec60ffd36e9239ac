// The parts of a report page (index.html, run/report_html.hpp): the page with its inline
// style and script, a table of claims, a table of keys and values, a gallery of figures.
// Every part escapes the strings it is given; the page loads nothing from elsewhere
// (its Content-Security-Policy allows images from data: URIs and beside the page, inline
// style and script, nothing from the network).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "run/report_claims.hpp"

namespace granpipe {

/// A page: `title` (escaped) with `body` (HTML). Its script marks <body> with
/// data-images-loaded="N/M" once the page has loaded: N of its M images decoded.
std::string report_page(const std::string& title, const std::string& body);

/// <h2 id=ID>HEADING</h2>.
std::string report_heading(const std::string& id, const std::string& heading);

/// <p class=CLASS>TEXT</p>, escaped.
std::string report_paragraph(const std::string& text, const std::string& css_class = "");

/// The claims table: claim, statement, quantity, value ± uncertainty, verdict, note. The
/// value and verdict cells carry the JSON pointers of what they show (data-key,
/// data-uncertainty-key) into `file` (named in the caption).
std::string claims_table(const std::vector<ClaimRow>& rows, const std::string& file);

/// A two-column table; `header` names the columns (both escaped, as the rows).
std::string key_value_table(const std::vector<std::pair<std::string, std::string>>& rows,
                            const std::pair<std::string, std::string>& header = {"", ""});

/// A table of `rows` under `header`, every cell escaped; a cell with `href` set is a link.
struct TableCell {
    std::string text;
    std::string href;  ///< relative link; empty: plain text
};
std::string plain_table(const std::vector<std::string>& header,
                        const std::vector<std::vector<TableCell>>& rows);

/// <pre>TEXT</pre>, escaped.
std::string preformatted(const std::string& text);

/// The figures of `figures_dir`, the ones granpipe drew first in the order it drew them
/// (its manifest, run/figure_directory.hpp), then any other file in name order. PNG and
/// SVG figures are shown: embedded as data: URIs when the shown files total at most
/// `embed_limit_bytes`, else linked relative to the page (`link_prefix`/NAME); other files
/// (PDF, a movie) are listed as links. Empty when the directory has no file.
struct FigureGallery {
    std::string html;
    std::size_t images = 0;
    std::uintmax_t image_bytes = 0;  ///< of the image files shown
    bool embedded = false;
};
FigureGallery figure_gallery(const std::filesystem::path& figures_dir,
                             const std::string& link_prefix, std::uintmax_t embed_limit_bytes);

}  // namespace granpipe
