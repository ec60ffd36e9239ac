#include "render/internal_decade_scale.hpp"

#include <fmt/format.h>

#include <cmath>

namespace granpipe::render::internal {

double DecadeScale::apply(double v) const {
    return exponent == 0 ? v : v / std::pow(10.0, exponent);
}

std::string DecadeScale::factor_text() const {
    return exponent == 0 ? std::string() : fmt::format("10#u{}#d ", exponent);
}

std::string DecadeScale::label(const std::string& text) const {
    if (exponent == 0) return text;
    const auto open = text.rfind('(');
    if (!text.empty() && text.back() == ')' && open != std::string::npos)
        return text.substr(0, open + 1) + factor_text() + text.substr(open + 1);
    return fmt::format("{} (×10#u{}#d)", text, exponent);
}

DecadeScale decade_scale_for(double max_abs) {
    if (!std::isfinite(max_abs) || max_abs <= 0.0 || (max_abs >= 0.1 && max_abs < 1e5)) return {};
    const int decade = static_cast<int>(std::floor(std::log10(max_abs)));
    return {3 * static_cast<int>(std::floor(decade / 3.0))};
}

}  // namespace granpipe::render::internal
