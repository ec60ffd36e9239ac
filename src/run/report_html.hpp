// index.html of a result directory: the page a person opens (docs/report.md). One page per
// kind of directory, made from the files the directory holds (a run: config.toml,
// summary.json, analysis.json, figures/; an ensemble: ensemble.json, figures/, the seeds'
// summary.json; a sweep: sweep.toml, sweep.json, figures/, the members' summary.json)
// and nothing else, so writing it again gives the same page. What a
// directory lacks (no analysis, no figures, no summary yet), the page says. Written last,
// after the figures and the analysis, by the commands that change them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace granpipe {

enum class ReportKind {
    Run,       ///< a run directory (granpipe run, resumed, analysed or plotted again)
    Ensemble,  ///< an ensemble directory (granpipe ensemble): ensemble.json, seed-*/
    Sweep,     ///< a sweep directory (granpipe sweep): sweep.toml, sweep.json, members/
};

/// The file name of the report in its directory.
inline constexpr const char* kReportFile = "index.html";

/// Figures are embedded as data: URIs while the images shown total at most this; a larger
/// set is linked relative to the page (figures/NAME) instead (docs/report.md).
inline constexpr std::uintmax_t kReportEmbedLimitBytes = 24u << 20;

/// The page of `dir`. A results file that cannot be read (a missing or malformed
/// analysis.json) is said on the page, not thrown; EnvironmentError when a figure cannot
/// be read.
std::string report_html(const std::filesystem::path& dir, ReportKind kind,
                        std::uintmax_t embed_limit_bytes = kReportEmbedLimitBytes);

/// Writes DIR/index.html atomically (io/atomic_file.hpp) and returns its path;
/// EnvironmentError when it cannot be written.
std::filesystem::path write_report(const std::filesystem::path& dir, ReportKind kind);

}  // namespace granpipe
