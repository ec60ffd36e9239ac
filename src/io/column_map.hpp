// The columns of a particle table matched by name: the one rule of the state CSV reader
// and the LAMMPS dump reader. Columns may come in any order; each known column may
// appear once; the required ones must all be there (one error names every missing one);
// a pandas index column (an unnamed first column, or "Unnamed: 0") is ignored; any
// other unknown column is ignored too, and named in one warning line.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace granpipe {

/// A column the reader knows: its name, and whether a table must have it.
struct KnownColumn {
    std::string_view name;
    bool required = false;
};

class ColumnMap {
  public:
    /// Matches the header's names (in file order) to `known`. Throws InputError
    /// "<where>: ..." for a known column named twice, or for missing required ones.
    ColumnMap(std::span<const std::string_view> header, std::span<const KnownColumn> known,
              std::string_view where);

    /// The field index (in a row) of known column `k` (its index in `known`), if present.
    std::optional<std::size_t> field(std::size_t k) const { return field_[k]; }
    /// The field index of a required column.
    std::size_t required_field(std::size_t k) const { return *field_[k]; }
    /// Fields per row (the header's width, ignored columns included).
    std::size_t width() const { return width_; }
    /// The unknown columns, in file order (a pandas index column is not among them).
    const std::vector<std::string>& ignored() const { return ignored_; }
    /// "<source>: ignored columns 'a', 'b' (known: ...)", or nothing when none is.
    std::optional<std::string> warning(std::string_view source) const;

  private:
    std::vector<std::optional<std::size_t>> field_;
    std::size_t width_ = 0;
    std::vector<std::string> ignored_;
    std::string known_names_;
};

/// Whether `name` at position `position` is the index column pandas writes by default.
bool is_pandas_index_column(std::string_view name, std::size_t position);

}  // namespace granpipe
