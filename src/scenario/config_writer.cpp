// TOML serialisation of a Config, driven by the key list of config_fields.hpp.
#include "scenario/config_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "scenario/config_fields.hpp"

namespace granpipe {
namespace {

struct ValueText {
    std::string operator()(double v) const { return toml_float(v); }
    std::string operator()(int v) const { return fmt::format("{}", v); }
    std::string operator()(std::int64_t v) const { return fmt::format("{}", v); }
    // A TOML integer is 64-bit signed; larger seeds go out as a string of digits.
    std::string operator()(std::uint64_t v) const {
        if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
            return fmt::format("\"{}\"", v);
        return fmt::format("{}", v);
    }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return toml_string(v); }
    template <typename E, std::size_t N>
    std::string operator()(EnumField<const E&, N> f) const {
        return toml_string(enum_name(f.value, f.names));
    }
    template <std::size_t N>
    std::string operator()(ChoiceField<const std::string&, N> f) const {
        return toml_string(f.value);
    }
    std::string operator()(PathField<const std::string&> f) const { return toml_string(f.value); }
};

}  // namespace

std::string toml_float(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    std::string text = fmt::format("{}", value);  // shortest representation that round-trips
    if (text.find_first_of(".eE") == std::string::npos) text += ".0";
    return text;
}

std::string toml_string(std::string_view text) {
    std::string out = "\"";
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        switch (ch) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            case '\r':
                out += "\\r";
                break;
            default:
                if (c < 0x20 || c == 0x7f)
                    out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
                else
                    out += ch;
        }
    }
    return out + "\"";
}

std::string to_toml(const Config& config) {
    std::string out = fmt::format(
        "# granpipe scenario '{}': the complete resolved parameters, SI units.\n"
        "# Every key, its unit, default and allowed range: docs/config.md.\n",
        config.scenario.name);
    std::string_view current_table;
    visit_fields(config, [&](const FieldInfo& info, auto&& field) {
        if (info.table != current_table) {
            out += fmt::format("\n[{}]\n", info.table);
            current_table = info.table;
        }
        const std::string assignment = fmt::format("{} = {}", info.key, ValueText{}(field));
        out += fmt::format("{:<36}  # {}\n", assignment, info.doc);
    });
    return out;
}

}  // namespace granpipe
