#include "run/analysis_inputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analysis/jam.hpp"
#include "core/error.hpp"
#include "io/csv_state.hpp"
#include "io/csv_table.hpp"
#include "run/run_files.hpp"
#include "run/samplers.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

std::size_t column(const NumericTable& t, const std::string& name, const fs::path& file) {
    const auto it = std::find(t.header.begin(), t.header.end(), name);
    if (it == t.header.end())
        throw InputError(fmt::format("{}: missing column '{}'", file.string(), name));
    return static_cast<std::size_t>(it - t.header.begin());
}

}  // namespace

ProfileSeries read_profile(const RunData& run) {
    const fs::path file = run.directory / run_files::kProfile;
    const NumericTable t = read_numeric_csv(file);
    const std::size_t cs = column(t, "step", file), ct = column(t, "time", file);
    require_well_formed(t, file, cs);
    std::vector<std::size_t> cv, cn;
    for (int b = 0; b < Samplers::kProfileBins; ++b) {
        cv.push_back(column(t, fmt::format("vx_{}", b), file));
        cn.push_back(column(t, fmt::format("n_{}", b), file));
    }
    ProfileSeries p;
    for (const auto& row : t.rows) {
        p.step.push_back(static_cast<std::int64_t>(std::llround(row[cs])));
        p.time_s.push_back(row[ct]);
        std::vector<double> v, n;
        for (std::size_t b = 0; b < cv.size(); ++b) {
            v.push_back(row[cv[b]]);
            n.push_back(row[cn[b]]);
        }
        p.vx_m_s.push_back(std::move(v));
        p.count.push_back(std::move(n));
    }
    const double width = run.config.pipe.width_m;
    p.y_lo_m = 0.5 * (width - free_width_m(run.config));
    p.y_hi_m = width - p.y_lo_m;
    return p;
}

WindowSeries read_windows(const RunData& run) {
    const fs::path file = run.directory / run_files::kWindows;
    const NumericTable t = read_numeric_csv(file);
    const std::size_t cs = column(t, "step", file), ct = column(t, "time", file);
    require_well_formed(t, file, cs);
    WindowSeries w;
    std::vector<std::size_t> cc;
    for (int k = 0; k < Samplers::kWindows; ++k)
        cc.push_back(column(t, fmt::format("count_{}", k), file));
    w.count.resize(cc.size());
    for (const auto& row : t.rows) {
        w.step.push_back(static_cast<std::int64_t>(std::llround(row[cs])));
        w.time_s.push_back(row[ct]);
        for (std::size_t k = 0; k < cc.size(); ++k) w.count[k].push_back(row[cc[k]]);
    }
    w.window_length_m = Samplers::window_length_m(run.config);
    return w;
}

RestingStates read_resting_fractions(const RunData& run, std::int64_t final_step,
                                     double rest_speed_m_s) {
    RestingStates r;
    auto add = [&](std::int64_t step, const fs::path& file) {
        std::vector<double> vx;
        for (const auto& rec : read_state_csv(file))
            if (!rec.fixed) vx.push_back(rec.vx);
        r.step.push_back(step);
        r.fraction.push_back(analysis::resting_fraction(vx, rest_speed_m_s));
    };
    for (const SnapshotFile& s : list_snapshots(run))
        if (s.step < final_step) add(s.step, s.path);
    const fs::path final_csv = run.directory / run_files::kFinal;
    if (fs::exists(final_csv)) add(final_step, final_csv);
    return r;
}

DensitySeries density_series_between(const DensitySeries& d, std::int64_t first_step,
                                     std::int64_t last_step) {
    DensitySeries f;
    f.bin_width_m = d.bin_width_m;
    for (std::size_t i = 0; i < d.step.size(); ++i) {
        if (d.step[i] < first_step || d.step[i] > last_step) continue;
        f.step.push_back(d.step[i]);
        f.time_s.push_back(d.time_s[i]);
        f.x_com_m.push_back(d.x_com_m[i]);
        f.phi.push_back(d.phi[i]);
    }
    return f;
}

}  // namespace granpipe
