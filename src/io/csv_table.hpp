// Numeric time-series tables (energies.csv, density fields): a streaming writer that
// appears under its real name only when finished, can resume a crashed or finished
// run at a checkpoint step, and a strict reader.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace granpipe {

/// One cell: integers (steps, counts) print as integers, doubles in shortest
/// round-trip form.
using CsvCell = std::variant<std::int64_t, double>;

/// Writes `<path>.part` row by row and renames it to `path` in finish(). If it is
/// destroyed unfinished (a crash, an exception) the `.part` file stays, so that
/// resume() can continue it. Write failures throw std::system_error.
class CsvTableWriter {
  public:
    /// Starts a new table with this header (first column: the step, by convention).
    CsvTableWriter(std::filesystem::path path, std::vector<std::string> columns);

    /// Continues a table after a restart from the checkpoint at `step`: takes the rows
    /// of `path` (or of `<path>.part` when the run died before finishing) whose first
    /// column is <= `step`, drops later rows and a torn last line, and appends from
    /// there. The header must equal `columns`. Throws InputError if there is no table
    /// to resume or it does not match.
    static CsvTableWriter resume(std::filesystem::path path, std::vector<std::string> columns,
                                 std::int64_t step);

    CsvTableWriter(CsvTableWriter&&) = default;
    CsvTableWriter& operator=(CsvTableWriter&&) = default;

    /// Appends one row; the number of values must match the header
    /// (std::invalid_argument otherwise).
    void add_row(std::span<const double> values);
    void add_row(std::initializer_list<CsvCell> values);

    /// Flushes and fsyncs the rows written so far (call before writing a checkpoint, so
    /// that a resume finds every row up to it).
    void flush();

    /// Flushes, fsyncs and renames `<path>.part` to `path`. No rows after this.
    void finish();

    const std::vector<std::string>& columns() const { return columns_; }
    std::size_t rows_written() const { return rows_; }

  private:
    struct AppendTag {};
    CsvTableWriter(std::filesystem::path path, std::vector<std::string> columns, AppendTag);
    void check_width(std::size_t n) const;

    std::filesystem::path path_;
    std::filesystem::path temp_;
    std::vector<std::string> columns_;
    std::ofstream out_;
    std::size_t rows_ = 0;
    bool finished_ = false;
};

/// A whole numeric CSV in memory.
struct NumericTable {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
};

/// Reads a numeric CSV: one header line of names, then rows of numbers with as many
/// fields as the header; '#' comment lines and blank lines are skipped. Throws
/// InputError "<file>:<line>: ..." on a missing file, a non-number or a wrong
/// number of fields.
NumericTable read_numeric_csv(const std::filesystem::path& path);

}  // namespace granpipe
