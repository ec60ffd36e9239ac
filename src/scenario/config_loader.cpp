// Scenario TOML -> Config, and --set overrides, recording each key's origin.
#include "scenario/config_loader.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "scenario/toml_field.hpp"

namespace granpipe {
namespace {

toml::table parse_toml(std::string_view text, std::string_view source_name) {
    try {
        return toml::parse(text, source_name);
    } catch (const toml::parse_error& e) {
        const auto& begin = e.source().begin;
        throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", source_name, begin.line,
                                     begin.column, e.description()));
    }
}

void load_table(Config& config, std::string_view table_name, const toml::table& table,
                std::string_view source_name, const std::filesystem::path& base_dir) {
    for (const auto& [key, node] : table) {
        const std::string origin = detail::location(source_name, node.source());
        if (!detail::assign_field(config, table_name, key.str(), node, origin, base_dir)) {
            throw InputError(fmt::format("{}: {}", detail::location(source_name, key.source()),
                                         detail::unknown_key_message(table_name, key.str())));
        }
        config.sources.keys[fmt::format("{}.{}", table_name, key.str())] = origin;
    }
}

}  // namespace

Config load_config_string(std::string_view toml, std::string_view source_name,
                          const std::filesystem::path& base_dir) {
    const toml::table root = parse_toml(toml, source_name);
    Config config;
    config.sources.base = std::string(source_name);
    for (const auto& [key, node] : root) {
        // A sweep's grid (scenario/sweep_grid.hpp): read by `granpipe sweep`; the rest of
        // the file is the scenario its members start from.
        if (key.str() == "sweep") continue;
        const std::string where = detail::location(source_name, key.source());
        if (!detail::is_config_table(key.str())) {
            throw InputError(fmt::format("{}: {}", where,
                                         node.is_table()
                                             ? detail::unknown_table_message(key.str())
                                             : detail::unknown_key_message("", key.str())));
        }
        const auto* table = node.as_table();
        if (table == nullptr) {
            throw InputError(fmt::format("{}: '{}' must be a table [{}] (got {})", where, key.str(),
                                         key.str(), detail::describe_node(node)));
        }
        load_table(config, key.str(), *table, source_name, base_dir);
    }
    return config;
}

Config load_config_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    if (!in || std::filesystem::is_directory(path, ec)) {
        const char* reason =
            std::filesystem::is_directory(path, ec) ? "is a directory" : std::strerror(errno);
        throw InputError(fmt::format("{}: cannot read scenario file ({})", path.string(), reason));
    }
    std::ostringstream text;
    text << in.rdbuf();
    const std::filesystem::path dir =
        path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    return load_config_string(text.str(), path.string(), dir);
}

void apply_override(Config& config, std::string_view assignment) {
    const std::string origin = fmt::format("--set {}", assignment);
    const auto equals = assignment.find('=');
    const auto trim = [](std::string_view s) {
        while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
        while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
        return s;
    };
    const auto malformed = [&](std::string_view what) {
        return InputError(
            fmt::format("{}: {} (expected table.key=value, e.g. grains.count=300)", origin, what));
    };
    if (equals == std::string_view::npos) throw malformed("no '='");
    const std::string_view dotted = trim(assignment.substr(0, equals));
    const std::string_view value = trim(assignment.substr(equals + 1));
    if (dotted.empty()) throw malformed("no key before '='");
    if (value.empty()) throw malformed(fmt::format("no value after '{}='", dotted));
    const auto dot = dotted.find('.');
    const std::string_view table = dot == std::string_view::npos ? "" : dotted.substr(0, dot);
    const std::string_view key = dot == std::string_view::npos ? dotted : dotted.substr(dot + 1);
    if (dot == std::string_view::npos && detail::is_config_table(dotted))
        throw malformed(fmt::format("'{}' is a table, not a key", dotted));
    if (dot != std::string_view::npos && key.empty())
        throw malformed(fmt::format("no key after '{}.'", table));
    if (dot != std::string_view::npos && !detail::is_config_table(table))
        throw InputError(fmt::format("{}: {}", origin, detail::unknown_table_message(table)));

    // The value as TOML: exactly one key `v` must come out of "v = <value>".
    std::optional<toml::table> parsed;
    try {
        const std::string document = fmt::format("v = {}", value);
        parsed = toml::parse(std::string_view(document), std::string_view("--set"));
        if (parsed->size() != 1 || !parsed->contains("v")) parsed.reset();
    } catch (const toml::parse_error&) {
        parsed.reset();
    }
    const toml::value<std::string> bare{std::string(value)};
    const toml::node* node = parsed ? parsed->get("v") : nullptr;
    // For string keys a bare word is the string, even one that reads as a number.
    if (node == nullptr || (!node->is_string() && detail::is_string_field(table, key)))
        node = &bare;

    const bool found =
        detail::is_config_table(table) &&
        detail::assign_field(config, table, key, *node, origin, std::filesystem::current_path());
    if (!found)
        throw InputError(fmt::format("{}: {}", origin, detail::unknown_key_message(table, key)));
    config.sources.keys[std::string(dotted)] = origin;
}

}  // namespace granpipe
