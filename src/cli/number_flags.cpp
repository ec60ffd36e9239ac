#include "cli/number_flags.hpp"

#include <fmt/format.h>

#include <string>

#include "io/number_text.hpp"
#include "scenario/config_validate.hpp"

namespace granpipe::cli {

namespace {

std::string interval(double lo, double hi, Ends ends) {
    const bool open_lo = ends == Ends::OpenLow || ends == Ends::Open;
    const bool open_hi = ends == Ends::OpenHigh || ends == Ends::Open;
    if (hi == std::numeric_limits<double>::max())
        return fmt::format("{} {}", open_lo ? ">" : ">=", lo);
    return fmt::format("in {}{}, {}{}", open_lo ? "(" : "[", lo, hi, open_hi ? ")" : "]");
}

}  // namespace

CLI::Validator integer_in(std::int64_t lo, std::int64_t hi) {
    const std::string range = hi == std::numeric_limits<std::int64_t>::max()
                                  ? fmt::format(">= {}", lo)
                                  : fmt::format("in [{}, {}]", lo, hi);
    return CLI::Validator(
        [lo, hi, range](std::string& text) -> std::string {
            const auto v = parse_int64(text);
            if (v && *v >= lo && *v <= hi) return {};
            return fmt::format("must be an integer {} (got '{}')", range, text);
        },
        "INT " + range);
}

CLI::Validator unsigned_in(std::uint64_t lo, std::uint64_t hi) {
    const std::string rule = fmt::format("an integer in [{}, {}]", lo, hi);
    return CLI::Validator(
        [lo, hi, rule](std::string& text) -> std::string {
            const auto v = parse_uint64(text);
            if (v && *v >= lo && *v <= hi) return {};
            return fmt::format("must be {} (got '{}')", rule, text);
        },
        fmt::format("UINT in [{}, {}]", lo, hi));
}

CLI::Validator real_in(double lo, double hi, Ends ends) {
    const std::string rule = interval(lo, hi, ends);
    const bool open_lo = ends == Ends::OpenLow || ends == Ends::Open;
    const bool open_hi = ends == Ends::OpenHigh || ends == Ends::Open;
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const auto v = parse_finite_double(text);
            const bool ok = v && (open_lo ? *v > lo : *v >= lo) && (open_hi ? *v < hi : *v <= hi);
            if (ok) return {};
            return fmt::format("must be a finite number {} (got '{}')", rule, text);
        },
        fmt::format("NUMBER {}", rule));
}

CLI::Validator non_negative_real() {
    return real_in(0.0, std::numeric_limits<double>::max());
}

CLI::Validator seed_number() {
    return unsigned_in(0);
}

CLI::Validator step_count() {
    return integer_in(0, kMaxSteps);
}

}  // namespace granpipe::cli
