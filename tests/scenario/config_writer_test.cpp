// to_toml(): complete, commented, and exact on reloading.
#include "scenario/config_writer.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>

#include "core/random.hpp"
#include "scenario/builtin_scenarios.hpp"
#include "scenario/config_fields.hpp"
#include "scenario/config_loader.hpp"

namespace granpipe {
namespace {

Config reload(const Config& c) {
    return load_config_string(to_toml(c), "written.toml");
}

TEST(ConfigWriter, BuiltinsRoundTripExactly) {
    for (const auto& b : builtin_scenarios()) EXPECT_EQ(reload(b.config), b.config) << b.name;
}

TEST(ConfigWriter, WritesEveryKeyWithAComment) {
    const std::string text = to_toml(Config{});
    std::size_t keys = 0;
    const Config defaults;
    visit_fields(defaults, [&](const FieldInfo& info, auto&&) {
        ++keys;
        const std::string start = "\n" + std::string(info.key) + " = ";
        const auto at = text.find(start, text.find("[" + std::string(info.table) + "]"));
        ASSERT_NE(at, std::string::npos) << dotted_key(info);
        const auto line_end = text.find('\n', at + 1);
        const std::string line = text.substr(at + 1, line_end - at - 1);
        EXPECT_NE(line.find("  # "), std::string::npos) << line;
    });
    EXPECT_EQ(keys, 50u);
    EXPECT_NE(text.find("\ndt_s = 1e-05"), std::string::npos) << text;
    EXPECT_NE(text.find("\ncount = 600 "), std::string::npos) << text;
    EXPECT_NE(text.find("\ndensity_kg_m3 = 1.0 "), std::string::npos) << text;
    EXPECT_NE(text.find("\ndistribution = \"monodisperse\" "), std::string::npos) << text;
}

TEST(ConfigWriter, FloatsRoundTripBitForBit) {
    const double values[] = {0.1,     1.0 / 3.0, 5e-324, std::numeric_limits<double>::max(),
                             -0.0,    600.0,     1e22,   2.2250738585072014e-308,
                             6.66e-7, -123.456};
    for (const double v : values) {
        Config c;
        c.contact.k_n = v;
        const double back = reload(c).contact.k_n;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(v))
            << toml_float(v);
    }
    EXPECT_EQ(toml_float(600.0), "600.0");
    EXPECT_EQ(toml_float(1e-5), "1e-05");
    EXPECT_EQ(toml_float(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(ConfigWriter, StringsAreEscaped) {
    Config c;
    c.scenario.description = "quote \" backslash \\ tab \t newline \n bell \a unicode \xc3\xa9";
    EXPECT_EQ(reload(c).scenario.description, c.scenario.description);
}

// Every field set to a random value of its type: the round trip must hold for
// values far from the defaults too.
Config random_config(Random& rng) {
    Config c;
    visit_fields(c, [&]<typename F>(const FieldInfo&, F&& field) {
        using T = std::remove_cvref_t<F>;
        if constexpr (std::is_same_v<T, double>) {
            field = (rng.uniform() - 0.5) * std::pow(10.0, rng.uniform(-300, 300));
        } else if constexpr (std::is_same_v<T, int>) {
            field = static_cast<int>(rng.next_u64() >> 33) - (1 << 30);
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
            field = static_cast<std::int64_t>(rng.next_u64());
        } else if constexpr (std::is_same_v<T, std::uint64_t>) {
            field = rng.next_u64() | (std::uint64_t{1} << 63);  // beyond int64 too
        } else if constexpr (std::is_same_v<T, bool>) {
            field = !field;
        } else if constexpr (std::is_same_v<T, std::string>) {
            field = "s\"" + std::to_string(rng.next_u64()) + "\\";
        } else if constexpr (requires { field.names; }) {
            field.value = field.names[rng.next_u64() % field.names.size()].value;
        } else if constexpr (requires { field.choices; }) {
            field.value = std::string(field.choices[rng.next_u64() % field.choices.size()]);
        } else {
            field.value = "/tmp/state " + std::to_string(rng.next_u64()) + ".csv";
        }
    });
    return c;
}

TEST(ConfigWriter, RandomConfigsRoundTripExactly) {
    Random rng(20240601);
    for (int i = 0; i < 50; ++i) {
        const Config c = random_config(rng);
        ASSERT_NE(c, Config{});
        const Config back = reload(c);
        EXPECT_EQ(back, c) << to_toml(c);
        EXPECT_EQ(to_toml(back), to_toml(c));
    }
}

// Changes `field` to a different value of its type.
struct Mutate {
    template <typename F>
    void operator()(F&& field) const {
        using T = std::remove_cvref_t<F>;
        if constexpr (std::is_same_v<T, bool>) {
            field = !field;
        } else if constexpr (std::is_arithmetic_v<T>) {
            field = field * 2 + 1;
        } else if constexpr (std::is_same_v<T, std::string>) {
            field += "x";
        } else if constexpr (requires { field.names; }) {
            std::size_t i = 0;
            while (field.names[i].value != field.value) ++i;
            field.value = field.names[(i + 1) % field.names.size()].value;
        } else if constexpr (requires { field.choices; }) {
            std::size_t i = 0;
            while (field.choices[i] != field.value) ++i;
            field.value = std::string(field.choices[(i + 1) % field.choices.size()]);
        } else {
            field.value += "x";
        }
    }
};

TEST(ConfigWriter, EqualityAndOutputSeeEveryField) {
    // A field left out of operator== or of the key list would make one of these
    // single-field changes invisible.
    const Config base;
    std::size_t index = 0;
    visit_fields(base, [&](const FieldInfo& info, auto&&) {
        Config changed = base;
        std::size_t j = 0;
        visit_fields(changed, [&](const FieldInfo&, auto&& field) {
            if (j++ == index) Mutate{}(field);
        });
        EXPECT_NE(changed, base) << dotted_key(info);
        EXPECT_NE(to_toml(changed), to_toml(base)) << dotted_key(info);
        EXPECT_EQ(reload(changed), changed) << dotted_key(info);
        ++index;
    });
}

}  // namespace
}  // namespace granpipe
