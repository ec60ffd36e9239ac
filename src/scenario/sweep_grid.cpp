#include "scenario/sweep_grid.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "core/error.hpp"
#include "scenario/config_loader.hpp"
#include "scenario/config_validate.hpp"
#include "scenario/config_writer.hpp"
#include "scenario/toml_field.hpp"

namespace granpipe {

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> split(std::string_view s, char by) {
    std::vector<std::string_view> parts;
    for (std::size_t start = 0;;) {
        const std::size_t end = s.find(by, start);
        parts.push_back(trim(s.substr(start, end - start)));
        if (end == std::string_view::npos) return parts;
        start = end + 1;
    }
}

std::optional<double> number(std::string_view s) {
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

/// A range's value, rounded to 12 significant digits (so that 0.05:0.07:3 gives 0.06, not
/// the 0.060000000000000005 that the arithmetic gives): an integer where it is one (below
/// 2^53, where doubles hold every integer), else the shortest round-trip form.
std::string range_value(double exact) {
    const double v = std::stod(fmt::format("{:.12g}", exact));
    if (v == std::round(v) && std::abs(v) < 9007199254740992.0)
        return fmt::format("{}", static_cast<std::int64_t>(v));
    return toml_float(v);
}

std::vector<std::string> range_values(std::string_view text, const std::string& origin) {
    const std::vector<std::string_view> part = split(text, ':');
    const auto bad = [&](std::string_view what) {
        return InputError(fmt::format("{}: {} (a range is lo:hi:n or lo:hi:n:log, n in [2, {}])",
                                      origin, what, kMaxRangePoints));
    };
    if (part.size() != 3 && part.size() != 4) throw bad(fmt::format("'{}' is not a range", text));
    const bool log = part.size() == 4;
    if (log && part[3] != "log") throw bad(fmt::format("'{}' where 'log' was expected", part[3]));
    const auto lo = number(part[0]), hi = number(part[1]);
    if (!lo) throw bad(fmt::format("lo '{}' is not a finite number", part[0]));
    if (!hi) throw bad(fmt::format("hi '{}' is not a finite number", part[1]));
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(part[2].data(), part[2].data() + part[2].size(), n);
    if (ec != std::errc() || end != part[2].data() + part[2].size() || n < 2 || n > kMaxRangePoints)
        throw bad(fmt::format("n '{}' is not an integer in [2, {}]", part[2], kMaxRangePoints));
    if (*lo == *hi) throw bad("lo and hi are equal");
    if (log && (*lo <= 0 || *hi <= 0))
        throw bad(fmt::format("a log range needs lo, hi > 0 (got {}, {})", part[0], part[1]));
    std::vector<std::string> values;
    for (std::size_t i = 0; i < n; ++i) {
        const double f = static_cast<double>(i) / static_cast<double>(n - 1);
        double v = log ? std::exp(std::log(*lo) + f * (std::log(*hi) - std::log(*lo)))
                       : *lo + f * (*hi - *lo);
        if (i == 0) v = *lo;  // the ends exactly as written
        if (i == n - 1) v = *hi;
        values.push_back(range_value(v));
    }
    return values;
}

char directory_character(char c) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '+' || c == '=' || c == '-';
    return keep ? c : '_';
}

}  // namespace

SweepAxis parse_vary(std::string_view spec, std::string origin) {
    SweepAxis axis;
    axis.origin = std::move(origin);
    const auto equals = spec.find('=');
    if (equals == std::string_view::npos)
        throw InputError(fmt::format(
            "{}: no '=' (expected KEY=V1,V2,... or KEY=lo:hi:n[:log], e.g. grains.count=300,600)",
            axis.origin));
    axis.key = std::string(trim(spec.substr(0, equals)));
    const std::string_view values = trim(spec.substr(equals + 1));
    if (axis.key.empty()) throw InputError(fmt::format("{}: no key before '='", axis.origin));
    if (values.empty())
        throw InputError(fmt::format("{}: no values after '{}='", axis.origin, axis.key));
    if (values.find(':') != std::string_view::npos && values.find(',') == std::string_view::npos) {
        axis.values = range_values(values, axis.origin);
    } else {
        for (const std::string_view v : split(values, ',')) {
            if (v.empty()) throw InputError(fmt::format("{}: an empty value", axis.origin));
            axis.values.emplace_back(v);
        }
    }
    std::set<std::string> seen;
    for (const std::string& v : axis.values)
        if (!seen.insert(v).second)
            throw InputError(fmt::format("{}: the value {} is given twice", axis.origin, v));
    return axis;
}

SweepGrid::SweepGrid(std::vector<SweepAxis> axes) : axes_(std::move(axes)) {
    std::set<std::string> keys;
    for (const SweepAxis& a : axes_) {
        if (a.key == "scenario.seed")
            throw InputError(fmt::format(
                "{}: 'scenario.seed' cannot be varied: each member's seed comes from the "
                "sweep's seeds (--seeds, --first-seed)",
                a.origin));
        if (!keys.insert(a.key).second)
            throw InputError(fmt::format("{}: '{}' is varied twice", a.origin, a.key));
        if (a.values.empty()) throw InputError(fmt::format("{}: no values", a.origin));
        if (points_ > kMaxSweepMembers / a.values.size())
            throw InputError(
                fmt::format("{}: the grid has more than {} points", a.origin, kMaxSweepMembers));
        points_ *= a.values.size();
    }
}

std::vector<std::string> SweepGrid::values_at(std::size_t p) const {
    std::vector<std::string> v(axes_.size());
    for (std::size_t k = axes_.size(); k-- > 0;) {
        const std::size_t n = axes_[k].values.size();
        v[k] = axes_[k].values[p % n];
        p /= n;
    }
    return v;
}

std::string SweepGrid::label(std::size_t p) const {
    const std::vector<std::string> v = values_at(p);
    std::string text;
    for (std::size_t k = 0; k < axes_.size(); ++k) {
        std::string part = axes_[k].key + '=' + v[k];
        std::transform(part.begin(), part.end(), part.begin(), directory_character);
        text += (k > 0 ? "," : "") + part;
    }
    return text;
}

std::optional<SweepFileTable> read_sweep_table(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    const std::string name = path.string();
    toml::table root;
    try {
        root = toml::parse_file(name);
    } catch (const toml::parse_error& e) {
        const auto& begin = e.source().begin;
        throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", name, begin.line,
                                     begin.column, e.description()));
    }
    const toml::node* node = root.get("sweep");
    if (node == nullptr) return std::nullopt;
    const toml::table* table = node->as_table();
    const std::string where = detail::location(name, node->source());
    if (table == nullptr)
        throw InputError(fmt::format("{}: 'sweep' must be a table [sweep]", where));
    SweepFileTable out;
    for (const auto& [key, value] : *table) {
        const std::string at = detail::location(name, value.source());
        if (key.str() == "vary") {
            const toml::array* list = value.as_array();
            if (list == nullptr)
                throw InputError(
                    fmt::format("{}: 'sweep.vary' must be a list of strings such as "
                                "[\"grains.count=300,600\"] (got {})",
                                at, detail::describe_node(value)));
            for (const toml::node& item : *list) {
                const std::string item_at = detail::location(name, item.source());
                const auto* text = item.as_string();
                if (text == nullptr)
                    throw InputError(
                        fmt::format("{}: each 'sweep.vary' entry must be a string "
                                    "KEY=V1,V2,... or KEY=lo:hi:n[:log] (got {})",
                                    item_at, detail::describe_node(item)));
                out.axes.push_back(parse_vary(text->get(), item_at));
            }
        } else if (key.str() == "seeds") {
            const auto* n = value.as_integer();
            if (n == nullptr || n->get() < 1 ||
                n->get() > static_cast<std::int64_t>(kMaxSweepMembers))
                throw InputError(
                    fmt::format("{}: 'sweep.seeds' must be an integer in [1, {}] (got {})", at,
                                kMaxSweepMembers, detail::describe_node(value)));
            out.seeds = static_cast<std::size_t>(n->get());
        } else if (key.str() == "bootstrap") {
            const auto* n = value.as_integer();
            if (n == nullptr || n->get() < 1 || n->get() > 1000000)
                throw InputError(
                    fmt::format("{}: 'sweep.bootstrap' must be an integer in [1, 1000000] (got {})",
                                at, detail::describe_node(value)));
            out.bootstrap = static_cast<std::size_t>(n->get());
        } else if (key.str() == "first_seed") {
            const auto* n = value.as_integer();
            if (n == nullptr || n->get() < 0)
                throw InputError(fmt::format(
                    "{}: 'sweep.first_seed' must be an integer in [0, 2^63 - 1] (got {})", at,
                    detail::describe_node(value)));
            out.first_seed = static_cast<std::uint64_t>(n->get());
        } else {
            throw InputError(fmt::format(
                "{}: unknown key 'sweep.{}' (the [sweep] table has vary, seeds, first_seed, "
                "bootstrap)",
                detail::location(name, key.source()), key.str()));
        }
    }
    return out;
}

std::string sweep_definition_toml(const Config& base, const SweepGrid& grid,
                                  const SweepSettings& settings) {
    std::string text =
        "# granpipe sweep: the definition of the sweep in this directory (docs/sweeps.md).\n"
        "# The same command again, or `granpipe sweep <this file> --out <this directory>`,\n"
        "# finishes it; another sweep is refused here.\n[sweep]\nvary = [";
    for (std::size_t k = 0; k < grid.axes().size(); ++k) {
        const SweepAxis& a = grid.axes()[k];
        std::string spec = a.key + '=';
        for (std::size_t i = 0; i < a.values.size(); ++i) spec += (i ? "," : "") + a.values[i];
        text += (k ? ", " : "") + toml_string(spec);
    }
    text += fmt::format("]\nseeds = {}\nfirst_seed = {}\nbootstrap = {}\n\n", settings.seeds,
                        settings.first_seed, settings.bootstrap);
    return text + to_toml(base);
}

Config sweep_member_config(const Config& base, const SweepGrid& grid, std::size_t point,
                           std::uint64_t seed) {
    Config c = base;
    const std::vector<std::string> values = grid.values_at(point);
    for (std::size_t k = 0; k < values.size(); ++k) {
        const SweepAxis& axis = grid.axes()[k];
        const std::string assignment = axis.key + '=' + values[k];
        const std::string origin = fmt::format("{} ({})", axis.origin, assignment);
        try {
            apply_override(c, assignment);
        } catch (const InputError& e) {
            // "--set KEY=VALUE: why" -> "<axis origin> (KEY=VALUE): why"
            std::string why = e.what();
            const std::string prefix = fmt::format("--set {}: ", assignment);
            if (why.starts_with(prefix)) why.erase(0, prefix.size());
            throw InputError(fmt::format("{}: {}", origin, why));
        }
        c.sources.keys[axis.key] = origin;
    }
    c.scenario.seed = seed;
    c.sources.keys["scenario.seed"] = fmt::format("the sweep's seed {}", seed);
    try {
        validate(c);
    } catch (const InputError& e) {
        // A check of several keys may name a key of the base (the grain count that no
        // longer fits a varied width): the message then also names the grid point.
        const std::string what = e.what();
        for (const SweepAxis& a : grid.axes())
            if (what.starts_with(a.origin)) throw;
        std::string where;
        for (std::size_t k = 0; k < values.size(); ++k)
            where += fmt::format("{}{}={}", k ? ", " : "", grid.axes()[k].key, values[k]);
        throw InputError(fmt::format("the sweep's point {}: {}", where, what));
    }
    return c;
}

}  // namespace granpipe
