#include "run/twin.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include "analysis/divergence.hpp"
#include "analysis/stats.hpp"
#include "analysis/transition.hpp"
#include "core/error.hpp"
#include "engine/system_builder.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_state.hpp"
#include "io/initial_state.hpp"
#include "observe/energies.hpp"
#include "render/analysis_plots.hpp"
#include "run/analysis_inputs.hpp"
#include "run/post_run.hpp"
#include "run/run_data.hpp"
#include "run/run_files.hpp"
#include "run/samplers.hpp"
#include "run/schedule.hpp"
#include "scenario/config_writer.hpp"
#include "state/grain_order.hpp"

namespace granpipe {

namespace fs = std::filesystem;
namespace ga = granpipe::analysis;
using nlohmann::json;

namespace {

struct Separation {
    double phase = 0.0;     ///< dimensionless phase-space distance
    double position = 0.0;  ///< sqrt(sum |dr|^2) / R
};

Separation separation(const Particles& a, const Particles& b, double L, double R, double g) {
    const auto ia = grain_index_by_id(a), ib = grain_index_by_id(b);
    const double v2 = g * R;
    double pos = 0.0, vel = 0.0;
    for (std::size_t id = 0; id < a.n_grains; ++id) {
        const std::size_t i = ia[id], j = ib[id];
        const double dx = ga::minimal_image(a.x[i] - b.x[j], L), dy = a.y[i] - b.y[j];
        const double dvx = a.vx[i] - b.vx[j], dvy = a.vy[i] - b.vy[j],
                     dw = R * (a.omega[i] - b.omega[j]);
        pos += (dx * dx + dy * dy) / (R * R);
        vel += (dvx * dvx + dvy * dvy + dw * dw) / v2;
    }
    return {std::sqrt(pos + vel), std::sqrt(pos)};
}

void write_minimal_summary(const fs::path& dir, const Config& c, const Simulation& sim) {
    json j{{"granpipe_version", GRANPIPE_VERSION},
           {"scenario", c.scenario.name},
           {"seed", c.scenario.seed},
           {"steps", sim.step_count()},
           {"time_s", sim.time_s()},
           {"grains", sim.particles().n_grains},
           {"total_grain_mass_kg", total_grain_mass(sim.particles())},
           {"twin", true}};
    write_file_atomically(dir / run_files::kSummary, j.dump(2) + "\n");
}

json plateau(const RunData& run) {
    const EnergySeries e = read_energies(run);
    ga::TransitionParams p;
    p.total_mass_kg = run.total_grain_mass_kg;
    p.gravity_m_s2 = run.config.integration.gravity_m_s2;
    try {
        return json(ga::detect_transition(e.step, e.time_s, e.e_kin, e.e_rot, p));
    } catch (const std::exception& ex) {
        return json{{"available", false}, {"reason", ex.what()}};
    }
}

void twin_figures(const fs::path& dir, const json& tj, const std::vector<double>& t,
                  const std::vector<double>& d, const EnergySeries& ea, const EnergySeries& eb,
                  const std::vector<double>& tc, const std::vector<double>& corr,
                  const std::string& ext) {
    using render::Chart;
    using render::SeriesColour;
    using render::SeriesStyle;
    fs::create_directories(dir / run_files::kFigures);
    {
        Chart c;
        c.title = "Twin runs: phase-space separation";
        c.x_label = "t (s)";
        c.y_label = "separation d (dimensionless)";
        c.log_y = true;
        c.series.push_back({"d(t)", t, d, {}, SeriesStyle::Line, SeriesColour::Blue});
        const json& f = tj["divergence"];
        if (f.value("range_ok", false) || f.value("t_hi_s", 0.0) > f.value("t_lo_s", 0.0)) {
            const double a = f["fit"].value("intercept", 0.0), b = f["fit"].value("slope", 0.0);
            std::vector<double> x, y;
            for (int i = 0; i <= 20; ++i) {
                const double q = f.value("t_lo_s", 0.0) +
                                 (f.value("t_hi_s", 0.0) - f.value("t_lo_s", 0.0)) * i / 20.0;
                x.push_back(q);
                y.push_back(std::exp(a + b * q));
            }
            c.series.push_back(
                {fmt::format("fit λ = {:.3g} ± {:.2g} /s", f.value("rate_per_s", 0.0),
                             f.value("rate_error_per_s", 0.0)),
                 x,
                 y,
                 {},
                 SeriesStyle::Dashed,
                 SeriesColour::Red});
        }
        c.notes.push_back(fmt::format("ε = {:g} R", tj.value("epsilon", 0.0)));
        render::render_chart(c, dir / run_files::kFigures / ("twin_separation" + ext));
    }
    {
        Chart c;
        c.title = "Twin runs: energy histories";
        c.x_label = "time step";
        c.y_label = "energy (J)";
        c.log_y = true;
        auto steps = [](const EnergySeries& e) {
            return std::vector<double>(e.step.begin(), e.step.end());
        };
        c.series.push_back(
            {"E#dk#u run a", steps(ea), ea.e_kin, {}, SeriesStyle::Line, SeriesColour::Blue});
        c.series.push_back({"E#dk#u run b (perturbed)",
                            steps(eb),
                            eb.e_kin,
                            {},
                            SeriesStyle::Dashed,
                            SeriesColour::Red});
        c.series.push_back(
            {"E#dr#u run a", steps(ea), ea.e_rot, {}, SeriesStyle::Line, SeriesColour::Grey});
        c.series.push_back(
            {"E#dr#u run b", steps(eb), eb.e_rot, {}, SeriesStyle::Dashed, SeriesColour::Green});
        render::render_chart(c, dir / run_files::kFigures / ("twin_energies" + ext));
    }
    if (!tc.empty()) {
        Chart c;
        c.title = "Twin runs: correlation of the two density fields";
        c.x_label = "t (s)";
        c.y_label = "Pearson r of phi#da#u(x), phi#db#u(x)";
        c.series.push_back({"r(t)", tc, corr, {}, SeriesStyle::Line, SeriesColour::Blue});
        render::render_chart(c, dir / run_files::kFigures / ("twin_density_correlation" + ext));
    }
}

}  // namespace

json run_twin(const TwinRequest& rq) {
    // What runs: a state file's grain count replaces grains.count (io/initial_state.hpp).
    BuiltSystem built = build_run_system(rq.config);
    const Config c = built.config;
    if (!(rq.epsilon > 0.0)) throw InputError("--epsilon must be positive");
    if (rq.sample_every < 1) throw InputError("--sample-every must be at least 1");
    if (rq.grain >= static_cast<std::size_t>(c.grains.count)) {
        throw InputError(
            fmt::format("--grain {}: the scenario has {} grains", rq.grain, c.grains.count));
    }
    const fs::path da = rq.directory / "a", db = rq.directory / "b";
    fs::create_directories(da);
    fs::create_directories(db);
    Simulation a = make_simulation(std::move(built)), b = make_simulation(build_run_system(c));
    const double R = c.grains.radius_m, L = c.pipe.length_m, g = c.integration.gravity_m_s2;
    // Both restart their motion history from their own forces, so the twins differ only
    // by the displacement.
    a.reinitialise();
    b.reinitialise([&](Particles& p) {
        const auto at = grain_index_by_id(p);
        p.x[at[rq.grain]] += rq.epsilon * R;
    });
    const std::string toml = to_toml(c);
    write_file_atomically(da / run_files::kConfig, toml);
    write_file_atomically(db / run_files::kConfig, toml);
    Samplers sa(da, c, std::nullopt), sb(db, c, std::nullopt);
    sa.sample(a);
    sb.sample(b);
    std::vector<double> ts, dphase, dpos;
    std::vector<std::int64_t> steps;
    auto record = [&] {
        const Separation s = separation(a.particles(), b.particles(), L, R, g);
        steps.push_back(a.step_count());
        ts.push_back(a.time_s());
        dphase.push_back(s.phase);
        dpos.push_back(s.position);
    };
    record();
    const std::int64_t last = c.scenario.steps;
    const std::int64_t report_every = std::max<std::int64_t>(1, last / 10);
    while (a.step_count() < last) {
        const std::int64_t now = a.step_count();
        const std::int64_t due =
            std::min({last, sa.next_due(now), next_multiple(now, rq.sample_every),
                      next_multiple(now, report_every)});
        a.advance(due - now);
        b.advance(due - now);
        sa.sample(a);
        sb.sample(b);
        if (a.step_count() % rq.sample_every == 0) record();
        if (!rq.quiet && a.step_count() % report_every == 0) {
            std::fprintf(stderr, "granpipe twin: step %lld / %lld, separation %.3g\n",
                         static_cast<long long>(a.step_count()), static_cast<long long>(last),
                         dphase.back());
        }
    }
    sa.finish();
    sb.finish();
    write_state_csv(da / run_files::kFinal, particles_to_table(a.particles(), L));
    write_state_csv(db / run_files::kFinal, particles_to_table(b.particles(), L));
    write_minimal_summary(da, c, a);
    write_minimal_summary(db, c, b);
    {
        std::string csv = "step,time,d_phase,d_position\n";
        for (std::size_t i = 0; i < ts.size(); ++i) {
            csv += fmt::format("{},{:.17g},{:.17g},{:.17g}\n", steps[i], ts[i], dphase[i], dpos[i]);
        }
        write_file_atomically(rq.directory / "separation.csv", csv);
    }
    for (const fs::path& d : {da, db})
        post_run(d, rq.figures && c.output.figures, rq.analysis, true, c.output.figure_format);

    ga::DivergenceParams dp;
    dp.t_lo_s = rq.fit_t_lo_s;
    dp.t_hi_s = rq.fit_t_hi_s;
    json tj;
    tj["scenario"] = c.scenario.name;
    tj["seed"] = c.scenario.seed;
    tj["steps"] = last;
    tj["epsilon"] = rq.epsilon;
    tj["perturbed_grain_id"] = rq.grain;
    tj["perturbation"] =
        fmt::format("grain {} of run b moved by {:g} R along +x at t = 0", rq.grain, rq.epsilon);
    tj["sample_every_steps"] = rq.sample_every;
    tj["separation_definition"] =
        "d = sqrt(sum_i |dr_i|^2/R^2 + (|dv_i|^2 + R^2 domega_i^2)/(g R)), minimal image along x";
    tj["initial_separation"] = dphase.front();
    tj["final_separation"] = dphase.back();
    tj["max_separation"] = *std::max_element(dphase.begin(), dphase.end());
    try {
        tj["divergence"] = ga::fit_divergence(ts, dphase, dp);
        tj["divergence"]["available"] = true;
        const double lam = tj["divergence"].value("rate_per_s", 0.0);
        tj["divergence"]["e_folding_steps"] = lam > 0 ? 1.0 / (lam * c.integration.dt_s) : 0.0;
    } catch (const std::exception& e) {
        tj["divergence"] = json{{"available", false}, {"reason", e.what()}};
    }
    const RunData ra = open_run(da), rb = open_run(db);
    const EnergySeries ea = read_energies(ra), eb = read_energies(rb);
    json energy;
    energy["a"] = plateau(ra);
    energy["b"] = plateau(rb);
    if (energy["a"].contains("plateau_e_kin") && energy["b"].contains("plateau_e_kin")) {
        const json &pa = energy["a"]["plateau_e_kin"], &pb = energy["b"]["plateau_e_kin"];
        const double diff = pa.value("mean", 0.0) - pb.value("mean", 0.0);
        const double se =
            std::hypot(pa.value("standard_error", 0.0), pb.value("standard_error", 0.0));
        energy["plateau_e_kin_difference"] = diff;
        energy["plateau_e_kin_z"] = se > 0 ? diff / se : 0.0;
        energy["same_within_2sigma"] = se > 0 && std::fabs(diff / se) < 2.0;
    }
    double max_rel = 0.0;
    for (std::size_t i = 0; i < std::min(ea.e_kin.size(), eb.e_kin.size()); ++i) {
        const double s = 0.5 * (ea.e_kin[i] + eb.e_kin[i]);
        if (s > 0) max_rel = std::max(max_rel, std::fabs(ea.e_kin[i] - eb.e_kin[i]) / s);
    }
    energy["max_relative_e_kin_difference"] = max_rel;
    tj["energy"] = energy;
    std::vector<double> tc, corr;
    try {
        const DensitySeries fa = read_density(ra), fb = read_density(rb);
        corr = ga::field_correlation(fa, fb);
        tc = fa.time_s;
        json dc;
        dc["time_s"] = tc;
        dc["correlation"] = corr;
        double t_half = -1.0;
        for (std::size_t i = 0; i < corr.size(); ++i) {
            if (std::isfinite(corr[i]) && corr[i] < 0.5) {
                t_half = tc[i];
                break;
            }
        }
        dc["time_below_half_s"] = t_half >= 0 ? json(t_half) : json(nullptr);
        std::vector<double> tail;
        for (std::size_t i = corr.size() - corr.size() / 5; i < corr.size(); ++i)
            if (std::isfinite(corr[i])) tail.push_back(corr[i]);
        dc["mean_last_fifth"] = tail.empty() ? json(nullptr) : json(ga::mean(tail));
        tj["density_correlation"] = dc;
    } catch (const std::exception& e) {
        tj["density_correlation"] = json{{"available", false}, {"reason", e.what()}};
    }
    write_file_atomically(rq.directory / "twin.json", tj.dump(1) + "\n");
    if (rq.figures) {
        try {
            twin_figures(rq.directory, tj, ts, dphase, ea, eb, tc, corr,
                         "." + c.output.figure_format);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "granpipe: warning: twin figures: %s\n", e.what());
        }
    }
    return tj;
}

}  // namespace granpipe
