// Elementary descriptive statistics; see stats.hpp.
#include "analysis/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granpipe::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double mean(std::span<const double> x) {
    if (x.empty()) return kNaN;
    double s = 0.0;
    for (double v : x) s += v;
    return s / static_cast<double>(x.size());
}

double variance(std::span<const double> x) {
    if (x.size() < 2) return kNaN;
    const double m = mean(x);
    double s = 0.0;
    for (double v : x) s += (v - m) * (v - m);
    return s / static_cast<double>(x.size() - 1);
}

double stddev(std::span<const double> x) {
    return std::sqrt(variance(x));
}

double median(std::span<const double> x) {
    if (x.empty()) return kNaN;
    std::vector<double> s(x.begin(), x.end());
    std::sort(s.begin(), s.end());
    const std::size_t n = s.size();
    return (n % 2 == 1) ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

double pearson_correlation(std::span<const double> a, std::span<const double> b) {
    if (a.size() != b.size() || a.size() < 2) return kNaN;
    const double ma = mean(a);
    const double mb = mean(b);
    double sab = 0.0, saa = 0.0, sbb = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    if (saa <= 0.0 || sbb <= 0.0) return kNaN;
    return sab / std::sqrt(saa * sbb);
}

double minimal_image(double dx, double period) {
    return dx - period * std::round(dx / period);
}

double wrap_periodic(double x, double period) {
    double r = std::fmod(x, period);
    if (r < 0.0) r += period;
    if (r >= period) r = 0.0;
    return r;
}

std::vector<double> unwrap_periodic(std::span<const double> x, double period) {
    std::vector<double> out(x.begin(), x.end());
    for (std::size_t i = 1; i < out.size(); ++i)
        out[i] = out[i - 1] + minimal_image(x[i] - x[i - 1], period);
    return out;
}

}  // namespace granpipe::analysis
