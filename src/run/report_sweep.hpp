// The report page of a sweep directory (run/report_html.hpp, docs/report.md): per grid
// point its regimes, smallest margin and the main measures with their standard errors
// (sweep.json), the figures, every member linked to its own page, the definition
// (sweep.toml) and the build of the first member.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace granpipe {

std::string sweep_page(const std::filesystem::path& dir, std::uintmax_t embed_limit_bytes);

}  // namespace granpipe
