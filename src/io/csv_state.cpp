// State CSV reader and writer.
#include "io/csv_state.hpp"

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/column_map.hpp"
#include "io/number_text.hpp"

namespace granpipe {
namespace {

enum Column { kId, kX, kY, kRadius, kVx, kVy, kOmega, kFixed, kAngle, kDensity, kColumnCount };
constexpr std::array<KnownColumn, kColumnCount> kColumns{{{"id", false},
                                                          {"x", true},
                                                          {"y", true},
                                                          {"radius", true},
                                                          {"vx", false},
                                                          {"vy", false},
                                                          {"omega", false},
                                                          {"fixed", false},
                                                          {"angle", false},
                                                          {"density", false}}};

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

/// The number in a field, finite, or an error naming the column.
double finite_field(std::string_view text, std::string_view column, std::string_view where) {
    if (const auto v = parse_finite_double(text)) return *v;
    const char* what = parse_double(text) ? "not a finite number" : "not a number";
    throw InputError(fmt::format("{}: column '{}': {}: '{}'", where, column, what, text));
}

/// One row as a record; `id` gets the row's id column (if the file has one).
ParticleRecord parse_row(std::string_view line, const ColumnMap& columns, std::string_view where,
                         std::int64_t* id) {
    const auto fields = split_commas(line);
    if (fields.size() != columns.width())
        throw InputError(
            fmt::format("{}: expected {} fields, found {}", where, columns.width(), fields.size()));
    std::array<double, kColumnCount> value{};
    for (std::size_t c = kX; c < kColumnCount; ++c) {
        if (const auto f = columns.field(c))
            value[c] = finite_field(fields[*f], kColumns[c].name, where);
    }
    if (const auto f = columns.field(kId)) {
        const auto v = parse_int64(fields[*f]);
        if (!v || *v < 0)
            throw InputError(
                fmt::format("{}: column 'id': not an integer >= 0: '{}'", where, fields[*f]));
        *id = *v;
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

ParticleFile parse_state_file(std::istream& in, std::string_view source_name,
                              const RowLimit& limit) {
    std::string line;
    std::size_t line_number = 0;
    std::optional<ColumnMap> columns;
    ParticleFile file;
    file.source = std::string(source_name);
    std::unordered_map<std::int64_t, std::size_t> line_of_id;
    while (std::getline(in, line)) {
        ++line_number;
        if (is_skipped(line)) continue;
        const std::string where = fmt::format("{}:{}", source_name, line_number);
        if (!columns) {
            const auto names = split_commas(line);
            columns.emplace(names, kColumns, where);
            if (const auto w = columns->warning(where)) file.warnings.push_back(*w);
            continue;
        }
        if (file.particles.size() == limit.max_rows)
            throw InputError(
                fmt::format("{}: more than {} particles: {}", where, limit.max_rows, limit.reason));
        std::int64_t id = 0;
        file.particles.push_back(parse_row(line, *columns, where, &id));
        file.lines.push_back(line_number);
        if (columns->field(kId)) {
            const auto [at, fresh] = line_of_id.emplace(id, line_number);
            if (!fresh)
                throw InputError(fmt::format("{}: id {} appears twice (first at line {})", where,
                                             id, at->second));
            file.ids.push_back(id);
        }
    }
    if (!columns)
        throw InputError(
            fmt::format("{}: empty file, expected the header "
                        "x,y,radius,vx,vy,omega,fixed",
                        source_name));
    if (file.particles.empty())
        throw InputError(fmt::format("{}: no particles (only a header)", source_name));
    return file;
}

ParticleFile read_state_file(const std::filesystem::path& path, const RowLimit& limit) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(
            fmt::format("{}: cannot read state file ({})", path.string(), std::strerror(errno)));
    return parse_state_file(in, path.string(), limit);
}

ParticleTable parse_state_csv(std::istream& in, std::string_view source_name) {
    return parse_state_file(in, source_name).particles;
}

ParticleTable read_state_csv(const std::filesystem::path& path) {
    return read_state_file(path).particles;
}

}  // namespace granpipe
