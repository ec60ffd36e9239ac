// Streaming numeric CSV writer with resume, and the matching reader.
#include "io/csv_table.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <stdexcept>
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
    throw std::system_error(errno ? errno : EIO, std::generic_category(),
                            "cannot write '" + path.string() + "'");
}

}  // namespace

CsvTableWriter::CsvTableWriter(std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)),
      temp_(AtomicFile::temp_path_for(path_)),
      columns_(std::move(columns)) {
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw_write_error(temp_);
    out_ << header_line(columns_) << '\n';
}

CsvTableWriter::CsvTableWriter(std::filesystem::path path, std::vector<std::string> columns,
                               AppendTag)
    : path_(std::move(path)),
      temp_(AtomicFile::temp_path_for(path_)),
      columns_(std::move(columns)) {
    out_.open(temp_, std::ios::binary | std::ios::app);
    if (!out_) throw_write_error(temp_);
}

CsvTableWriter CsvTableWriter::resume(std::filesystem::path path, std::vector<std::string> columns,
                                      std::int64_t step) {
    const std::filesystem::path temp = AtomicFile::temp_path_for(path);
    std::error_code ec;
    // A finished table is the complete record; a .part is what a crashed run left.
    const std::filesystem::path source = std::filesystem::exists(path, ec) ? path : temp;
    std::ifstream in(source, std::ios::binary);
    if (!in)
        throw InputError(fmt::format("{}: cannot resume the table: neither it nor '{}' exists",
                                     path.string(), temp.string()));
    std::string line;
    std::vector<std::string> kept;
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
        kept.push_back(line);
    }
    if (!have_header)
        throw InputError(fmt::format("{}: cannot resume: no header", source.string()));

    // Rewrite the .part from the kept rows through a temporary of its own, so that a
    // crash now still leaves a consistent .part.
    {
        AtomicFile part(temp);
        part.stream() << header_line(columns) << '\n';
        for (const auto& row : kept) part.stream() << row << '\n';
        part.commit();
    }
    CsvTableWriter writer(std::move(path), std::move(columns), AppendTag{});
    writer.rows_ = kept.size();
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

void CsvTableWriter::add_row(std::span<const double> values) {
    check_width(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        out_ << (i ? "," : "") << format_double(values[i]);
    out_ << '\n';
    ++rows_;
}

void CsvTableWriter::add_row(std::initializer_list<CsvCell> values) {
    check_width(values.size());
    bool first = true;
    for (const auto& cell : values) {
        if (!first) out_ << ',';
        first = false;
        if (const auto* i = std::get_if<std::int64_t>(&cell))
            out_ << *i;
        else
            out_ << format_double(std::get<double>(cell));
    }
    out_ << '\n';
    ++rows_;
}

void CsvTableWriter::flush() {
    out_.flush();
    if (!out_) throw_write_error(temp_);
    sync_path(temp_);
}

void CsvTableWriter::finish() {
    if (finished_) return;
    flush();
    out_.close();
    std::error_code ec;
    std::filesystem::rename(temp_, path_, ec);
    if (ec)
        throw std::system_error(
            ec, "cannot rename '" + temp_.string() + "' to '" + path_.string() + "'");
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
