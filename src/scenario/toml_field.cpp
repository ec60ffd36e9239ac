// Type-checked assignment of TOML values to Config fields, and the wording of the
// messages for wrong types, unknown keys and unknown tables.
#include "scenario/toml_field.hpp"

#include <fmt/format.h>

#include <charconv>
#include <concepts>
#include <cstdint>
#include <limits>
#include <optional>

#include "core/error.hpp"
#include "scenario/config_fields.hpp"
#include "scenario/did_you_mean.hpp"

namespace granpipe::detail {
namespace {

[[noreturn]] void fail(const std::string& origin, const FieldInfo& info, std::string_view rule,
                       const toml::node& node) {
    throw InputError(fmt::format("{}: '{}' must be {} (got {})", origin, dotted_key(info), rule,
                                 describe_node(node)));
}

template <std::size_t N>
std::string quoted_list(const std::array<std::string_view, N>& words) {
    std::string list;
    for (const auto& w : words) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", w);
    return list;
}

template <typename E, std::size_t N>
std::string quoted_list(const std::array<EnumName<E>, N>& names) {
    std::array<std::string_view, N> words;
    for (std::size_t i = 0; i < N; ++i) words[i] = names[i].name;
    return quoted_list(words);
}

std::optional<std::uint64_t> parse_uint64(std::string_view text) {
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size() || text.empty()) return {};
    return value;
}

// One overload per field type; each checks the TOML type and assigns.
struct Assigner {
    const toml::node& node;
    const std::string& origin;
    const std::filesystem::path& base_dir;
    const FieldInfo* info = nullptr;

    void operator()(double& field) const {
        if (const auto* f = node.as_floating_point()) {
            field = f->get();
        } else if (const auto* i = node.as_integer()) {
            field = static_cast<double>(i->get());
        } else {
            fail(origin, *info, "a number", node);
        }
    }
    void operator()(int& field) const {
        const auto* i = node.as_integer();
        if (i == nullptr) fail(origin, *info, "an integer", node);
        if (i->get() < std::numeric_limits<int>::min() ||
            i->get() > std::numeric_limits<int>::max())
            fail(origin, *info,
                 fmt::format("an integer in [{}, {}]", std::numeric_limits<int>::min(),
                             std::numeric_limits<int>::max()),
                 node);
        field = static_cast<int>(i->get());
    }
    void operator()(std::int64_t& field) const {
        const auto* i = node.as_integer();
        if (i == nullptr) fail(origin, *info, "an integer", node);
        field = i->get();
    }
    // Seeds above 2^63 - 1 do not fit a TOML integer; they are written as a string of
    // digits, which is accepted here too.
    void operator()(std::uint64_t& field) const {
        if (const auto* i = node.as_integer(); i != nullptr && i->get() >= 0) {
            field = static_cast<std::uint64_t>(i->get());
        } else if (const auto* s = node.as_string(); s != nullptr && parse_uint64(s->get())) {
            field = *parse_uint64(s->get());
        } else {
            fail(origin, *info, "an integer >= 0", node);
        }
    }
    void operator()(bool& field) const {
        const auto* b = node.as_boolean();
        if (b == nullptr) fail(origin, *info, "true or false", node);
        field = b->get();
    }
    void operator()(std::string& field) const {
        const auto* s = node.as_string();
        if (s == nullptr) fail(origin, *info, "a string", node);
        field = s->get();
    }
    template <typename E, std::size_t N>
    void operator()(EnumField<E&, N> field) const {
        const auto* s = node.as_string();
        if (s != nullptr) {
            for (const auto& n : field.names) {
                if (n.name == s->get()) {
                    field.value = n.value;
                    return;
                }
            }
        }
        fail(origin, *info, "one of " + quoted_list(field.names), node);
    }
    template <std::size_t N>
    void operator()(ChoiceField<std::string&, N> field) const {
        const auto* s = node.as_string();
        if (s != nullptr) {
            for (const auto& c : field.choices) {
                if (c == s->get()) {
                    field.value = s->get();
                    return;
                }
            }
        }
        fail(origin, *info, "one of " + quoted_list(field.choices), node);
    }
    void operator()(PathField<std::string&> field) const {
        (*this)(field.value);
        const std::filesystem::path path(field.value);
        if (!field.value.empty() && path.is_relative() && !base_dir.empty())
            field.value = std::filesystem::absolute(base_dir / path).lexically_normal().string();
    }
};

std::vector<std::string> all_keys() {
    std::vector<std::string> keys;
    Config c;
    visit_fields(c, [&](const FieldInfo& info, auto&&) { keys.push_back(dotted_key(info)); });
    return keys;
}

std::string leaf(std::string_view dotted) {
    return std::string(dotted.substr(dotted.find('.') + 1));
}

}  // namespace

bool assign_field(Config& config, std::string_view table, std::string_view key,
                  const toml::node& node, const std::string& origin,
                  const std::filesystem::path& base_dir) {
    bool found = false;
    visit_fields(config, [&](const FieldInfo& info, auto&& field) {
        if (found || info.table != table || info.key != key) return;
        found = true;
        Assigner{node, origin, base_dir, &info}(field);
    });
    return found;
}

bool is_string_field(std::string_view table, std::string_view key) {
    Config c;
    bool is_string = false;
    visit_fields(c, [&]<typename F>(const FieldInfo& info, F&&) {
        if (info.table != table || info.key != key) return;
        is_string = !std::is_arithmetic_v<std::remove_cvref_t<F>>;
    });
    return is_string;
}

std::string unknown_key_message(std::string_view table, std::string_view key) {
    const std::string dotted = table.empty() ? std::string(key) : fmt::format("{}.{}", table, key);
    const std::vector<std::string> keys = all_keys();
    // Prefer a key of the same table; then the same leaf name anywhere (a key put into
    // the wrong table); then any close dotted key.
    std::vector<std::string> same_table;
    for (const auto& k : keys)
        if (k.starts_with(std::string(table) + ".")) same_table.push_back(k);
    std::optional<std::string> hint = closest_match(dotted, same_table);
    if (!hint) {
        std::vector<std::string> leaves;
        for (const auto& k : keys) leaves.push_back(leaf(k));
        if (const auto l = closest_match(key, leaves)) {
            for (const auto& k : keys)
                if (leaf(k) == *l) hint = k;
        }
    }
    if (!hint) hint = closest_match(dotted, keys);
    if (hint) return fmt::format("unknown key '{}' (did you mean '{}'?)", dotted, *hint);
    return fmt::format("unknown key '{}'", dotted);
}

std::string unknown_table_message(std::string_view table) {
    std::vector<std::string> tables(kConfigTables.begin(), kConfigTables.end());
    if (const auto hint = closest_match(table, tables))
        return fmt::format("unknown table '[{}]' (did you mean '[{}]'?)", table, *hint);
    return fmt::format(
        "unknown table '[{}]' (tables: [scenario], [grains], [pipe], [contact], "
        "[integration], [output])",
        table);
}

bool is_config_table(std::string_view table) {
    for (const auto& t : kConfigTables)
        if (t == table) return true;
    return false;
}

std::string describe_node(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::string:
            return fmt::format("string \"{}\"", node.as_string()->get());
        case toml::node_type::integer:
            return fmt::format("integer {}", node.as_integer()->get());
        case toml::node_type::floating_point:
            return fmt::format("float {}", node.as_floating_point()->get());
        case toml::node_type::boolean:
            return fmt::format("boolean {}", node.as_boolean()->get() ? "true" : "false");
        case toml::node_type::array:
            return "an array";
        case toml::node_type::table:
            return "a table";
        case toml::node_type::date:
            return "a date";
        case toml::node_type::time:
            return "a time";
        case toml::node_type::date_time:
            return "a date-time";
        default:
            return "nothing";
    }
}

std::string location(std::string_view source_name, const toml::source_region& region) {
    if (region.begin.line == 0) return std::string(source_name);
    return fmt::format("{}:{}", source_name, region.begin.line);
}

}  // namespace granpipe::detail
