// State CSV reader and writer.
#include "io/csv_state.hpp"

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/number_text.hpp"

namespace granpipe {
namespace {

enum Column { kX, kY, kRadius, kVx, kVy, kOmega, kFixed, kAngle, kDensity, kColumnCount };
constexpr std::array<std::string_view, kColumnCount> kColumnNames{
    "x", "y", "radius", "vx", "vy", "omega", "fixed", "angle", "density"};

std::vector<std::string_view> split_commas(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const auto comma = line.find(',', start);
        fields.push_back(trim_blanks(line.substr(start, comma - start)));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return fields;
}

bool is_skipped(std::string_view line) {
    line = trim_blanks(line);
    return line.empty() || line.front() == '#';
}

// Header: which field index holds each column (-1: absent).
std::array<int, kColumnCount> parse_header(std::string_view line, std::string_view where) {
    std::array<int, kColumnCount> index;
    index.fill(-1);
    const auto fields = split_commas(line);
    for (std::size_t f = 0; f < fields.size(); ++f) {
        std::optional<int> column;
        for (int c = 0; c < kColumnCount; ++c)
            if (kColumnNames[c] == fields[f]) column = c;
        if (!column)
            throw InputError(fmt::format(
                "{}: unknown column '{}' (known: x, y, radius, vx, vy, omega, fixed, angle, "
                "density)",
                where, fields[f]));
        if (index[*column] >= 0)
            throw InputError(fmt::format("{}: column '{}' appears twice", where, fields[f]));
        index[*column] = static_cast<int>(f);
    }
    for (const int required : {kX, kY, kRadius})
        if (index[required] < 0)
            throw InputError(fmt::format("{}: missing column '{}' (x, y and radius are required)",
                                         where, kColumnNames[required]));
    return index;
}

ParticleRecord parse_row(std::string_view line, const std::array<int, kColumnCount>& index,
                         std::size_t field_count, std::string_view where) {
    const auto fields = split_commas(line);
    if (fields.size() != field_count)
        throw InputError(
            fmt::format("{}: expected {} fields, found {}", where, field_count, fields.size()));
    std::array<double, kColumnCount> value{};
    for (int c = 0; c < kColumnCount; ++c) {
        if (index[c] < 0) continue;
        const std::string_view text = fields[static_cast<std::size_t>(index[c])];
        const auto number = parse_double(text);
        if (!number)
            throw InputError(
                fmt::format("{}: column '{}': not a number: '{}'", where, kColumnNames[c], text));
        value[c] = *number;
    }
    if (!(value[kRadius] > 0))
        throw InputError(
            fmt::format("{}: column 'radius' must be > 0 (got {})", where, value[kRadius]));
    if (!(value[kDensity] >= 0))
        throw InputError(
            fmt::format("{}: column 'density' must be >= 0 (got {})", where, value[kDensity]));
    if (value[kFixed] != 0.0 && value[kFixed] != 1.0)
        throw InputError(
            fmt::format("{}: column 'fixed' must be 0 or 1 (got {})", where, value[kFixed]));
    ParticleRecord p;
    p.x = value[kX];
    p.y = value[kY];
    p.radius = value[kRadius];
    p.vx = value[kVx];
    p.vy = value[kVy];
    p.omega = value[kOmega];
    p.angle = value[kAngle];
    p.fixed = value[kFixed] == 1.0;
    p.density = value[kDensity];
    return p;
}

}  // namespace

void write_state_csv(std::ostream& out, const ParticleTable& table, bool with_angle) {
    out << "x,y,radius,vx,vy,omega,fixed" << (with_angle ? ",angle\n" : "\n");
    for (const auto& p : table) {
        out << format_double(p.x) << ',' << format_double(p.y) << ',' << format_double(p.radius)
            << ',' << format_double(p.vx) << ',' << format_double(p.vy) << ','
            << format_double(p.omega) << ',' << (p.fixed ? '1' : '0');
        if (with_angle) out << ',' << format_double(p.angle);
        out << '\n';
    }
}

void write_state_csv(const std::filesystem::path& path, const ParticleTable& table,
                     bool with_angle) {
    AtomicFile file(path);
    write_state_csv(file.stream(), table, with_angle);
    file.commit();
}

ParticleTable parse_state_csv(std::istream& in, std::string_view source_name) {
    std::string line;
    std::size_t line_number = 0;
    std::optional<std::array<int, kColumnCount>> index;
    std::size_t field_count = 0;
    ParticleTable table;
    while (std::getline(in, line)) {
        ++line_number;
        if (is_skipped(line)) continue;
        const std::string where = fmt::format("{}:{}", source_name, line_number);
        if (!index) {
            index = parse_header(line, where);
            field_count = split_commas(line).size();
            continue;
        }
        table.push_back(parse_row(line, *index, field_count, where));
    }
    if (!index)
        throw InputError(
            fmt::format("{}: empty file, expected the header "
                        "x,y,radius,vx,vy,omega,fixed",
                        source_name));
    if (table.empty())
        throw InputError(fmt::format("{}: no particles (only a header)", source_name));
    return table;
}

ParticleTable read_state_csv(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(
            fmt::format("{}: cannot read state file ({})", path.string(), std::strerror(errno)));
    return parse_state_csv(in, path.string());
}

}  // namespace granpipe
