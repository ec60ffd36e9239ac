#include "render/colour_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace granpipe::render {

namespace {
// matplotlib's viridis at 0, 1/8, ..., 1 (#440154 ... #fde725).
constexpr std::array<Rgb, 9> kViridis{{
    {0.267, 0.004, 0.329},
    {0.278, 0.176, 0.482},
    {0.231, 0.322, 0.545},
    {0.173, 0.447, 0.557},
    {0.129, 0.569, 0.549},
    {0.157, 0.682, 0.502},
    {0.369, 0.788, 0.384},
    {0.678, 0.863, 0.188},
    {0.992, 0.906, 0.145},
}};
constexpr std::array<Rgb, 2> kGrey{{{1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}}};
}  // namespace

Rgb ColourMap::at(double t) const {
    if (anchors.empty()) return {};
    if (!(t > 0.0)) return anchors.front();  // also NaN
    if (t >= 1.0) return anchors.back();
    const double pos = t * static_cast<double>(anchors.size() - 1);
    const auto i = static_cast<std::size_t>(std::floor(pos));
    const double f = pos - static_cast<double>(i);
    const Rgb a = anchors[i];
    const Rgb b = anchors[std::min(i + 1, anchors.size() - 1)];
    return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

ColourMap speed_colour_map() {
    return ColourMap{kViridis};
}
ColourMap density_grey_map() {
    return ColourMap{kGrey};
}

double luminance(Rgb c) {
    return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

}  // namespace granpipe::render
