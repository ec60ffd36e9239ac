// A regime map: the points of a grid of two varied keys as cells, each coloured by its
// flow regime and paler the smaller its margin (docs/regimes.md: the distance to the
// nearest threshold), with the margin written in the cell and a legend of the regimes.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace granpipe::render {

struct RegimeMapCell {
    std::size_t column = 0;  ///< index into RegimeMap::columns
    std::size_t row = 0;     ///< index into RegimeMap::rows
    std::size_t regime = 0;  ///< index into RegimeMap::regimes
    double margin = 1.0;     ///< in [0, 1]; NaN: none (drawn at full colour, no number)
};

struct RegimeMap {
    std::string title;
    std::string x_label, y_label;            ///< the keys
    std::vector<std::string> columns, rows;  ///< the keys' values, left to right, bottom up
    std::vector<std::string> regimes;        ///< names; at most 6 (the palette's colours)
    std::vector<RegimeMapCell> cells;
    double width_pt = 720.0;
    double height_pt = 480.0;
    double png_pixels_per_point = 2.0;
};

/// Writes the map to `path` (.png, .svg or .pdf). Throws std::invalid_argument for no
/// columns, rows or cells, a cell outside them, or more regimes than colours.
void render_regime_map(const RegimeMap& map, const std::filesystem::path& path);

}  // namespace granpipe::render
