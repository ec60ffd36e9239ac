// Numeric time-series tables (energies.csv, density fields): a streaming writer that
// appears under its real name only when finished, can resume a crashed, stopped or
// finished run at a checkpoint step and drop rows written since a mark, and a strict
// reader.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace granpipe {

/// One cell: integers (steps, counts) print as integers, doubles in shortest
/// round-trip form.
using CsvCell = std::variant<std::int64_t, double>;

/// What resuming a table will keep, read and checked but not yet written (a resume
/// checks every file it needs before it changes any: CsvTableWriter::prepare_resume).
struct CsvTableResume {
    std::filesystem::path path;        ///< the table's real name
    std::filesystem::path source;      ///< the file the rows come from (path or its .part)
    std::vector<std::string> columns;  ///< the header
    std::vector<std::string> rows;     ///< the kept rows, as written, without '\n'
};

/// Writes `<path>.part` row by row and renames it to `path` in finish(). If it is
/// destroyed unfinished (a crash, an exception) the `.part` file stays, so that
/// resume() can continue it. Write failures throw EnvironmentError.
class CsvTableWriter {
  public:
    /// Starts a new table with this header (first column: the step, by convention).
    CsvTableWriter(std::filesystem::path path, std::vector<std::string> columns);

    /// Reads what a restart from the checkpoint at `step` keeps of a table, writing
    /// nothing: the rows whose first column is <= `step`, without a torn last line. They
    /// come from `<path>.part` when it exists (it is always the newer: finish() renames it
    /// away, and a resumed run writes a new one from the finished table), else from `path`.
    /// `last_row_step`, when given, is the step of the last row the table must hold (the
    /// last sample at or before `step`); a file that does not reach it is passed over, and
    /// if neither does, the resume is refused. The header must equal `columns`. Throws
    /// InputError if there is no table to resume, it does not match, or rows are missing.
    static CsvTableResume prepare_resume(std::filesystem::path path,
                                         std::vector<std::string> columns, std::int64_t step,
                                         std::optional<std::int64_t> last_row_step = {});
    /// Continues a prepared table: rewrites `<path>.part` with the kept rows (through a
    /// temporary of its own, so a crash now leaves the old or the new .part, both
    /// complete) and appends from there.
    static CsvTableWriter resume(CsvTableResume plan);
    /// prepare_resume and resume in one.
    static CsvTableWriter resume(std::filesystem::path path, std::vector<std::string> columns,
                                 std::int64_t step) {
        return resume(prepare_resume(std::move(path), std::move(columns), step));
    }

    CsvTableWriter(CsvTableWriter&&) = default;
    CsvTableWriter& operator=(CsvTableWriter&&) = default;

    /// Appends one row; the number of values must match the header
    /// (std::invalid_argument otherwise).
    void add_row(std::span<const double> values);
    void add_row(std::initializer_list<CsvCell> values);

    /// Flushes and fsyncs the rows written so far (call before writing a checkpoint, so
    /// that a resume finds every row up to it).
    void flush();

    /// Remembers the rows written so far as good (cheap: no I/O).
    void mark();
    /// Drops every row written since the last mark() (or since the table was started or
    /// resumed): the rows of states found bad afterwards (a blow-up, run/health_check.hpp).
    void rollback();

    /// Flushes, fsyncs and renames `<path>.part` to `path`. No rows after this.
    void finish();

    const std::vector<std::string>& columns() const { return columns_; }
    std::size_t rows_written() const { return rows_; }

  private:
    struct AppendTag {};
    CsvTableWriter(std::filesystem::path path, std::vector<std::string> columns, AppendTag);
    void check_width(std::size_t n) const;
    void write_line();  // line_ + '\n' to the file

    std::filesystem::path path_;
    std::filesystem::path temp_;
    std::vector<std::string> columns_;
    std::ofstream out_;
    std::string line_;             // the row being written (capacity reused)
    std::size_t rows_ = 0;         // rows in the file
    std::uintmax_t bytes_ = 0;     // bytes in the file
    std::size_t marked_rows_ = 0;  // mark()
    std::uintmax_t marked_bytes_ = 0;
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
