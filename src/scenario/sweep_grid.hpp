// The grid of a sweep (docs/sweeps.md): axes of config keys, each with its values, from
// `--vary KEY=V1,V2,...` or `--vary KEY=lo:hi:n[:log]` or the `vary` list of a scenario
// file's [sweep] table; the grid points are every combination, the last axis varying
// fastest. A member's Config is the base with the point's values applied as `--set`
// applies them (config_loader.hpp), then its seed, then validate(): the same path, so
// the same messages, naming the --vary argument or the file line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/config.hpp"

namespace granpipe {

struct SweepAxis {
    std::string key;                  ///< dotted config key, e.g. "grains.count"
    std::vector<std::string> values;  ///< each a value as --set reads it
    std::string origin;               ///< "--vary grains.count=100,300" or "scen.toml:12"
};

/// The most members a sweep may have (grid points times seeds).
inline constexpr std::size_t kMaxSweepMembers = 100000;
/// The most points of a range lo:hi:n.
inline constexpr std::size_t kMaxRangePoints = 10000;

/// Parses one axis: "KEY=V1,V2,..." (values as written) or "KEY=lo:hi:n" (n >= 2 values
/// evenly spaced from lo to hi, both included) or "KEY=lo:hi:n:log" (evenly spaced in
/// log, 0 < lo, hi). A range's values are rounded to 12 significant digits and written
/// as integers where they are integral (so an integer key takes a range of integers),
/// else in the shortest form that reads back to the same double. Throws InputError "<origin>: ..."
/// for a malformed spec or two equal values. The key itself is checked when a member is made.
SweepAxis parse_vary(std::string_view spec, std::string origin);

class SweepGrid {
  public:
    SweepGrid() = default;
    /// Throws InputError when a key is varied twice or the grid exceeds kMaxSweepMembers.
    explicit SweepGrid(std::vector<SweepAxis> axes);
    const std::vector<SweepAxis>& axes() const { return axes_; }
    /// The number of points: the product of the axes' sizes (1 without axes).
    std::size_t points() const { return points_; }
    /// The values of point `p` (< points()), one per axis; the last axis varies fastest.
    std::vector<std::string> values_at(std::size_t p) const;
    /// "key=value,key=value" of point p, every character of a key or value outside
    /// [A-Za-z0-9._+=-] replaced by '_' (a directory name); "" without axes.
    std::string label(std::size_t p) const;

  private:
    std::vector<SweepAxis> axes_;
    std::size_t points_ = 1;
};

/// The [sweep] table of a scenario file (docs/sweeps.md): `vary`, a list of strings as
/// --vary takes them; `seeds`; `first_seed`; `bootstrap` (replicates of each member's
/// power-law fit).
struct SweepFileTable {
    std::vector<SweepAxis> axes;
    std::optional<std::size_t> seeds;
    std::optional<std::uint64_t> first_seed;
    std::optional<std::size_t> bootstrap;
};

/// What defines a sweep, besides its base scenario.
struct SweepSettings {
    std::size_t seeds = 1;
    std::uint64_t first_seed = 1;
    std::size_t bootstrap = 200;
};

/// The sweep as a scenario file: a comment, the [sweep] table (every axis with its values
/// listed, so a range and the list of its values are one sweep), then to_toml(base). The
/// same sweep gives the same text, and the text read back (read_sweep_table,
/// load_config_string) gives the same sweep.
std::string sweep_definition_toml(const Config& base, const SweepGrid& grid,
                                  const SweepSettings& settings);

/// The [sweep] table of the TOML file at `path`, or nullopt when `path` is not a file
/// (a built-in scenario's name) or has none. Throws InputError naming the file and line of
/// a malformed table.
std::optional<SweepFileTable> read_sweep_table(const std::filesystem::path& path);

/// The Config of a member: `base` with the values of grid point `point` applied as --set
/// applies them (the origin of each becomes its axis's, so that messages name it), the
/// seed, then validate(). Throws InputError "<axis origin> (KEY=VALUE): ..." when a value
/// does not apply or the result is not a valid scenario, or "the sweep's point KEY=VALUE,
/// ...: <origin>: ..." when validation names a key the grid does not vary.
Config sweep_member_config(const Config& base, const SweepGrid& grid, std::size_t point,
                           std::uint64_t seed);

}  // namespace granpipe
