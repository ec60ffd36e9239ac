#include "run/config_record.hpp"

#include <cmath>

#include "scenario/config_fields.hpp"

namespace granpipe {

namespace {

using nlohmann::json;

struct ValueJson {
    json operator()(double v) const {
        if (std::isnan(v)) return "nan";
        if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
        return v;
    }
    json operator()(int v) const { return v; }
    json operator()(std::int64_t v) const { return v; }
    json operator()(std::uint64_t v) const { return v; }
    json operator()(bool v) const { return v; }
    json operator()(const std::string& v) const { return v; }
    template <typename E, std::size_t N>
    json operator()(EnumField<const E&, N> f) const {
        return std::string(enum_name(f.value, f.names));
    }
    template <std::size_t N>
    json operator()(ChoiceField<const std::string&, N> f) const {
        return f.value;
    }
    json operator()(PathField<const std::string&> f) const { return f.value; }
};

}  // namespace

json config_record(const Config& config) {
    json record = json::object();
    visit_fields(config, [&](const FieldInfo& info, auto&& field) {
        record[dotted_key(info)] = ValueJson{}(field);
    });
    return record;
}

json config_differences(const json& a, const json& b) {
    json differences = json::object();
    const auto value = [](const json& record, const std::string& key) {
        return record.contains(key) ? record[key] : json(nullptr);
    };
    const auto note = [&](const std::string& key) {
        const json va = value(a, key), vb = value(b, key);
        if (va != vb) differences[key] = json{{"a", va}, {"b", vb}};
    };
    for (const auto& [key, ignored] : a.items()) note(key);
    for (const auto& [key, ignored] : b.items())
        if (!a.contains(key)) note(key);
    return differences;
}

}  // namespace granpipe
