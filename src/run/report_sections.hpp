// The sections that the report pages of a run, an ensemble and a sweep share
// (run/report_html.hpp): a results file read strictly or why not, the page's header, a
// box saying what the directory lacks, the figures, the build and host of a run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "run/report_page.hpp"
#include "run/summary_json.hpp"

namespace granpipe {

/// A results file read strictly, or why it could not be.
template <typename T>
struct Loaded {
    std::optional<T> value;
    std::string problem;  ///< empty when read, or when the file is absent
    bool present = false;
};

template <typename T, typename Read>
Loaded<T> load(const std::filesystem::path& file, Read read) {
    Loaded<T> loaded;
    std::error_code ec;
    loaded.present = std::filesystem::exists(file, ec);
    if (!loaded.present) return loaded;
    try {
        loaded.value = read();
    } catch (const std::exception& e) {
        loaded.problem = e.what();
    }
    return loaded;
}

/// The text of `file`, or nothing when it cannot be read.
std::optional<std::string> read_text(const std::filesystem::path& file);

/// A number as the pages show one: four significant digits.
std::string report_number(double x);

/// The title, what the directory is, its facts as badges, and links (id, text) to the
/// sections below.
std::string page_header(const std::string& heading, const std::string& what,
                        const std::vector<std::string>& items,
                        const std::vector<std::pair<std::string, std::string>>& parts);

/// What the directory lacks, in a box; a `command` in the text is shown as code.
std::string missing_note(const std::string& text);

/// The "Figures" section: the gallery of DIR/figures, or `absent` in a box.
std::string figures_section(const std::filesystem::path& dir, const std::string& absent,
                            std::uintmax_t embed_limit_bytes);

/// The runs inside an ensemble or sweep directory, a table row each: the directory
/// (linked to its index.html when it has one), status, steps, wall time, steps/s from its
/// summary.json (or why there is none); the wall time summed, the first summary read.
struct MemberRuns {
    std::vector<std::vector<TableCell>> rows;
    double wall_time_s = 0.0;
    std::optional<RunSummary> first;
};
MemberRuns member_runs(const std::filesystem::path& dir, const std::vector<std::string>& names);

/// The header of member_runs' rows.
inline const std::vector<std::string> kMemberRunColumns = {"directory", "status", "steps",
                                                           "wall time (s)", "steps/s"};

/// The rows of the "Version and provenance" table.
std::vector<std::pair<std::string, std::string>> provenance_rows(const std::string& version,
                                                                 const RunProvenance& p);

}  // namespace granpipe
