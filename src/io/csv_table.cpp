// Streaming numeric CSV writer with resume, and the matching reader.
#include "io/csv_table.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/number_text.hpp"

namespace granpipe {
namespace {

std::vector<std::string> split_fields(std::string_view line) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
        const auto comma = line.find(',', start);
        fields.emplace_back(trim_blanks(line.substr(start, comma - start)));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return fields;
}

std::string header_line(const std::vector<std::string>& columns) {
    std::string line;
    for (const auto& c : columns) {
        if (!line.empty()) line += ',';
        line += c;
    }
    return line;
}

bool is_skipped(std::string_view line) {
    line = trim_blanks(line);
    return line.empty() || line.front() == '#';
}

[[noreturn]] void throw_write_error(const std::filesystem::path& path) {
    throw EnvironmentError("cannot write '" + path.string() +
                           "': " + std::strerror(errno ? errno : EIO));
}

/// The rows of one candidate source of a resume, up to the checkpoint's step.
struct KeptRows {
    std::vector<std::string> rows;
    std::optional<double> last_step;  // first column of the last kept row
};

KeptRows read_rows_up_to(const std::filesystem::path& source,
                         const std::vector<std::string>& columns, std::int64_t step) {
    std::ifstream in(source, std::ios::binary);
    if (!in)
        throw InputError(fmt::format("{}: cannot resume the table: cannot read it ({})",
                                     source.string(), std::strerror(errno)));
    KeptRows kept;
    std::string line;
    std::size_t line_number = 0;
    bool have_header = false;
    while (std::getline(in, line)) {
        ++line_number;
        const bool complete = !in.eof();  // a last line without '\n' may be torn
        if (is_skipped(line)) continue;
        if (!have_header) {
            if (split_fields(line) != columns)
                throw InputError(
                    fmt::format("{}:{}: cannot resume: header '{}' differs from "
                                "'{}'",
                                source.string(), line_number, line, header_line(columns)));
            have_header = true;
            continue;
        }
        const auto fields = split_fields(line);
        const auto first = parse_double(fields.front());
        if (!complete || fields.size() != columns.size() || !first) {
            if (!complete) break;  // torn write at the crash: drop it
            throw InputError(fmt::format("{}:{}: cannot resume: malformed row '{}'",
                                         source.string(), line_number, line));
        }
        if (*first > static_cast<double>(step)) break;  // rows are in step order
        kept.rows.push_back(line);
        kept.last_step = *first;
    }
    if (!have_header)
        throw InputError(fmt::format("{}: cannot resume: no header", source.string()));
    return kept;
}

std::string describe_end(const std::filesystem::path& source, const KeptRows& k) {
    return k.last_step ? fmt::format("'{}' ends at step {}", source.string(), *k.last_step)
                       : fmt::format("'{}' has no rows", source.string());
}

}  // namespace

CsvTableWriter::CsvTableWriter(std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)),
      temp_(AtomicFile::temp_path_for(path_)),
      columns_(std::move(columns)) {
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw_write_error(temp_);
    line_ = header_line(columns_);
    write_line();
    mark();
}

CsvTableWriter::CsvTableWriter(std::filesystem::path path, std::vector<std::string> columns,
                               AppendTag)
    : path_(std::move(path)),
      temp_(AtomicFile::temp_path_for(path_)),
      columns_(std::move(columns)) {
    out_.open(temp_, std::ios::binary | std::ios::app);
    if (!out_) throw_write_error(temp_);
}

CsvTableResume CsvTableWriter::prepare_resume(std::filesystem::path path,
                                              std::vector<std::string> columns, std::int64_t step,
                                              std::optional<std::int64_t> last_row_step) {
    // The .part first: when both exist, the finished table is what an earlier part of the
    // run left, and the .part (started from it) holds its rows and the newer ones.
    const std::filesystem::path temp = AtomicFile::temp_path_for(path);
    std::string ends;
    for (const std::filesystem::path& source : {temp, path}) {
        std::error_code ec;
        if (!std::filesystem::exists(source, ec)) continue;
        KeptRows kept = read_rows_up_to(source, columns, step);
        if (last_row_step && kept.last_step != static_cast<double>(*last_row_step)) {
            ends += (ends.empty() ? "" : ", ") + describe_end(source, kept);
            continue;
        }
        return {std::move(path), source, std::move(columns), std::move(kept.rows)};
    }
    if (ends.empty())
        throw InputError(fmt::format("{}: cannot resume the table: neither it nor '{}' exists",
                                     path.string(), temp.string()));
    throw InputError(fmt::format(
        "{}: cannot resume at step {}: the table must reach step {}, but {} (rows are missing)",
        path.string(), step, *last_row_step, ends));
}

CsvTableWriter CsvTableWriter::resume(CsvTableResume plan) {
    // Rewrite the .part from the kept rows through a temporary of its own, so that a
    // crash now still leaves a consistent .part.
    std::uintmax_t bytes = 0;
    {
        AtomicFile part(AtomicFile::temp_path_for(plan.path));
        const std::string header = header_line(plan.columns);
        part.stream() << header << '\n';
        bytes += header.size() + 1;
        for (const auto& row : plan.rows) {
            part.stream() << row << '\n';
            bytes += row.size() + 1;
        }
        part.commit();
    }
    CsvTableWriter writer(std::move(plan.path), std::move(plan.columns), AppendTag{});
    writer.rows_ = plan.rows.size();
    writer.bytes_ = bytes;
    writer.mark();
    return writer;
}

void CsvTableWriter::check_width(std::size_t n) const {
    if (finished_) throw std::logic_error("CsvTableWriter: add_row after finish");
    if (n != columns_.size())
        throw std::invalid_argument(
            fmt::format("CsvTableWriter '{}': row of {} values for {} "
                        "columns",
                        path_.string(), n, columns_.size()));
}

void CsvTableWriter::write_line() {
    line_ += '\n';
    out_ << line_;
    bytes_ += line_.size();
}

void CsvTableWriter::add_row(std::span<const double> values) {
    check_width(values.size());
    line_.clear();
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) line_ += ',';
        line_ += format_double(values[i]);
    }
    write_line();
    ++rows_;
}

void CsvTableWriter::add_row(std::initializer_list<CsvCell> values) {
    check_width(values.size());
    line_.clear();
    for (const auto& cell : values) {
        if (!line_.empty()) line_ += ',';
        if (const auto* i = std::get_if<std::int64_t>(&cell))
            line_ += std::to_string(*i);
        else
            line_ += format_double(std::get<double>(cell));
    }
    write_line();
    ++rows_;
}

void CsvTableWriter::flush() {
    out_.flush();
    if (!out_) throw_write_error(temp_);
    sync_path(temp_);
}

void CsvTableWriter::mark() {
    marked_rows_ = rows_;
    marked_bytes_ = bytes_;
}

void CsvTableWriter::rollback() {
    if (finished_) throw std::logic_error("CsvTableWriter: rollback after finish");
    if (bytes_ == marked_bytes_) return;
    out_.close();
    std::error_code ec;
    std::filesystem::resize_file(temp_, marked_bytes_, ec);
    if (ec) throw EnvironmentError("cannot truncate '" + temp_.string() + "': " + ec.message());
    out_.open(temp_, std::ios::binary | std::ios::app);
    if (!out_) throw_write_error(temp_);
    rows_ = marked_rows_;
    bytes_ = marked_bytes_;
}

void CsvTableWriter::finish() {
    if (finished_) return;
    flush();
    out_.close();
    std::error_code ec;
    std::filesystem::rename(temp_, path_, ec);
    if (ec) throw_rename_error(temp_, path_, ec);
    finished_ = true;
}

NumericTable read_numeric_csv(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(
            fmt::format("{}: cannot read table ({})", path.string(), std::strerror(errno)));
    NumericTable table;
    std::string line;
    std::size_t line_number = 0;
    bool have_header = false;
    while (std::getline(in, line)) {
        ++line_number;
        if (is_skipped(line)) continue;
        auto fields = split_fields(line);
        if (!have_header) {
            table.header = std::move(fields);
            have_header = true;
            continue;
        }
        if (fields.size() != table.header.size())
            throw InputError(fmt::format("{}:{}: expected {} fields, found {}", path.string(),
                                         line_number, table.header.size(), fields.size()));
        std::vector<double> row;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            const auto v = parse_double(fields[i]);
            if (!v)
                throw InputError(fmt::format("{}:{}: column '{}': not a number: '{}'",
                                             path.string(), line_number, table.header[i],
                                             fields[i]));
            row.push_back(*v);
        }
        table.rows.push_back(std::move(row));
    }
    if (!have_header) throw InputError(fmt::format("{}: empty table, no header", path.string()));
    return table;
}

}  // namespace granpipe
