// The estimators of analysis/ that `granpipe stats` and a run's analysis use, as functions
// of numbers (the submodule _stats; granpipe/stats.py documents and wraps them). Each
// returns the estimator's JSON form as a dict: the numbers the CLI prints.
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "analysis/autocorrelation.hpp"
#include "analysis/log_histogram.hpp"
#include "analysis/power_law_analysis.hpp"
#include "analysis/spectrum.hpp"
#include "python/bindings.hpp"
#include "python/json_python.hpp"

namespace py = pybind11;

namespace granpipe::python {

namespace {

using nlohmann::json;
using Values = std::vector<double>;

template <typename T>
py::object as_python(const T& result) {
    json j;
    to_json(j, result);
    return to_python(j);
}

template <typename T>
T from_dict(py::handle d) {
    T result;
    from_json(from_python(d), result);
    return result;
}

py::object powerlaw(const Values& values, double xmax, double xmin, std::size_t bootstrap,
                    std::size_t min_tail, std::uint64_t seed) {
    analysis::PowerLawAnalysisParams p;
    p.fit.min_tail = min_tail;
    p.fit.fixed_xmin = xmin;
    p.gof.n_bootstrap = bootstrap;
    p.gof.seed = seed;
    p.xmax = xmax;
    json j;
    {
        py::gil_scoped_release release;  // the bootstrap takes seconds
        j = analysis::analyze_power_law(values, p);
    }
    std::size_t positive = 0;
    for (double x : values) positive += x > 0.0 ? 1 : 0;
    j["n_values"] = values.size();
    j["n_positive"] = positive;
    j["log_histogram"] = analysis::log_histogram(values);
    return to_python(j);
}

}  // namespace

void bind_stats(py::module_& m) {
    py::module_ s = m.def_submodule("_stats", "analysis/ estimators (granpipe.stats wraps them)");
    s.def("powerlaw", &powerlaw, py::arg("values"), py::arg("xmax"), py::arg("xmin"),
          py::arg("bootstrap"), py::arg("min_tail"), py::arg("seed"),
          "analysis::analyze_power_law with the fields `granpipe stats powerlaw` adds.");
    s.def(
        "powerlaw_fit",
        [](const Values& values, double xmin, std::size_t min_tail) {
            analysis::PowerLawFitParams p;
            p.fixed_xmin = xmin;
            p.min_tail = min_tail;
            return as_python(analysis::fit_power_law(values, p));
        },
        py::arg("values"), py::arg("xmin"), py::arg("min_tail"), "analysis::fit_power_law.");
    s.def(
        "log_histogram",
        [](const Values& values, double bins_per_decade) {
            return as_python(analysis::log_histogram(values, bins_per_decade));
        },
        py::arg("values"), py::arg("bins_per_decade"), "analysis::log_histogram.");
    s.def(
        "welch_psd",
        [](const Values& x, double dt_s, std::size_t segment_length) {
            return as_python(analysis::welch_psd(x, dt_s, {segment_length}));
        },
        py::arg("x"), py::arg("dt_s"), py::arg("segment_length"), "analysis::welch_psd.");
    s.def(
        "spectral_slope",
        [](py::handle psd, std::optional<double> f_lo, std::optional<double> f_hi,
           double bins_per_decade) {
            const auto p = from_dict<analysis::Psd>(psd);
            if (f_lo && f_hi)
                return as_python(analysis::fit_spectral_slope(p, *f_lo, *f_hi, bins_per_decade));
            analysis::SlopeRangeParams range;
            range.bins_per_decade = bins_per_decade;
            return as_python(analysis::fit_spectral_slope_auto(p, range));
        },
        py::arg("psd"), py::arg("f_lo_hz"), py::arg("f_hi_hz"), py::arg("bins_per_decade"),
        "analysis::fit_spectral_slope over [f_lo, f_hi], or _auto when either is None.");
    s.def(
        "four_thirds",
        [](py::handle slope) {
            return as_python(
                analysis::compare_with_four_thirds(from_dict<analysis::SpectralSlope>(slope)));
        },
        py::arg("slope"), "analysis::compare_with_four_thirds.");
    s.def(
        "series", [](const Values& x) { return as_python(analysis::series_statistics(x)); },
        py::arg("x"), "analysis::series_statistics.");
}

}  // namespace granpipe::python
