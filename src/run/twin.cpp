#include "run/twin.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "analysis/divergence.hpp"
#include "analysis/stats.hpp"
#include "analysis/transition.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "run/result_file.hpp"
#include "run/run_data.hpp"
#include "run/run_driver.hpp"
#include "run/run_files.hpp"
#include "run/run_in_progress.hpp"
#include "run/schedule.hpp"
#include "run/twin_figures.hpp"
#include "state/grain_order.hpp"

namespace granpipe {

namespace fs = std::filesystem;
namespace ga = granpipe::analysis;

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

/// The phase-space separation of the twins, sampled every `sample_every` steps, in a
/// pipe of length L with grains of radius R under gravity g (m, m, m/s^2).
struct SeparationRecord {
    double L = 0.0, R = 0.0, g = 0.0;
    std::vector<std::int64_t> step;
    std::vector<double> time_s, phase, position;

    void add(const Simulation& a, const Simulation& b) {
        const Separation s = separation(a.particles(), b.particles(), L, R, g);
        step.push_back(a.step_count());
        time_s.push_back(a.time_s());
        phase.push_back(s.phase);
        position.push_back(s.position);
    }

    std::string csv() const {
        std::string out = "step,time,d_phase,d_position\n";
        for (std::size_t i = 0; i < time_s.size(); ++i)
            out += fmt::format("{},{:.17g},{:.17g},{:.17g}\n", step[i], time_s[i], phase[i],
                               position[i]);
        return out;
    }
};

/// Steps the twins side by side to their last step, each as the run driver steps a run,
/// and samples their separation; false when a stop signal ended them first.
bool step_side_by_side(RunInProgress& a, RunInProgress& b, const TwinRequest& rq,
                       SeparationRecord& d) {
    const std::int64_t last = a.last_step();
    const std::int64_t report_every = std::max<std::int64_t>(1, last / 10);
    d.add(a.simulation(), b.simulation());
    a.start(true);
    b.start(true);
    while (a.simulation().step_count() < last) {
        const std::int64_t now = a.simulation().step_count();
        const std::int64_t due =
            std::min({last, next_multiple(now, rq.sample_every), next_multiple(now, report_every)});
        a.advance_to(due);
        b.advance_to(due);
        if (a.simulation().step_count() != due || b.simulation().step_count() != due) return false;
        if (due % rq.sample_every == 0) d.add(a.simulation(), b.simulation());
        if (!rq.quiet && due % report_every == 0) {
            std::fprintf(stderr, "granpipe twin: step %lld / %lld, separation %.3g\n",
                         static_cast<long long>(due), static_cast<long long>(last), d.phase.back());
        }
    }
    return true;
}

/// twin.json but for the comparison of the two runs' files: what was perturbed, the
/// separation and its growth rate.
TwinResult separation_result(const TwinRequest& rq, const Config& c, const SeparationRecord& d) {
    TwinResult tj;
    tj.scenario = c.scenario.name;
    tj.seed = c.scenario.seed;
    tj.steps = c.scenario.steps;
    tj.epsilon = rq.epsilon;
    tj.perturbed_grain_id = rq.grain;
    tj.perturbation =
        fmt::format("grain {} of run b moved by {:g} R along +x at t = 0", rq.grain, rq.epsilon);
    tj.sample_every_steps = rq.sample_every;
    tj.separation_definition =
        "d = sqrt(sum_i |dr_i|^2/R^2 + (|dv_i|^2 + R^2 domega_i^2)/(g R)), minimal image along x";
    tj.initial_separation = d.phase.front();
    tj.final_separation = d.phase.back();
    tj.max_separation = *std::max_element(d.phase.begin(), d.phase.end());
    ga::DivergenceParams dp;
    dp.t_lo_s = rq.fit_t_lo_s;
    dp.t_hi_s = rq.fit_t_hi_s;
    tj.divergence = computed_section([&] {
        auto f = extended<DivergenceFit>(ga::fit_divergence(d.time_s, d.phase, dp));
        const double lam = f.rate_per_s;
        f.e_folding_steps = lam > 0 ? 1.0 / (lam * c.integration.dt_s) : 0.0;
        return f;
    });
    return tj;
}

/// The transition of a run's energy history, or why there is none.
Section<ga::Transition> plateau(const RunData& run, const EnergySeries& e) {
    ga::TransitionParams p;
    p.total_mass_kg = run.total_grain_mass_kg;
    p.gravity_m_s2 = run.config.integration.gravity_m_s2;
    return computed_section(
        [&] { return ga::detect_transition(e.step, e.time_s, e.e_kin, e.e_rot, p); });
}

TwinEnergies compare_energies(const RunData& ra, const EnergySeries& ea, const RunData& rb,
                              const EnergySeries& eb) {
    TwinEnergies energy;
    energy.a = plateau(ra, ea);
    energy.b = plateau(rb, eb);
    if (energy.a.available() && energy.b.available()) {
        const ga::SeriesStatistics &pa = energy.a->plateau_e_kin, &pb = energy.b->plateau_e_kin;
        const double diff = pa.mean - pb.mean;
        const double se = std::hypot(pa.standard_error, pb.standard_error);
        energy.plateau_e_kin_difference = diff;
        energy.plateau_e_kin_z = se > 0 ? diff / se : 0.0;
        energy.same_within_2sigma = se > 0 && std::fabs(diff / se) < 2.0;
    }
    double max_rel = 0.0;
    for (std::size_t i = 0; i < std::min(ea.e_kin.size(), eb.e_kin.size()); ++i) {
        const double s = 0.5 * (ea.e_kin[i] + eb.e_kin[i]);
        if (s > 0) max_rel = std::max(max_rel, std::fabs(ea.e_kin[i] - eb.e_kin[i]) / s);
    }
    energy.max_relative_e_kin_difference = max_rel;
    return energy;
}

DensityCorrelation correlate_density(const RunData& ra, const RunData& rb) {
    const DensitySeries fa = read_density(ra), fb = read_density(rb);
    DensityCorrelation dc;
    dc.correlation = ga::field_correlation(fa, fb);
    dc.time_s = fa.time_s;
    const std::vector<double>& corr = dc.correlation;
    constexpr double kNone = std::numeric_limits<double>::quiet_NaN();  // null in twin.json
    dc.time_below_half_s = kNone;
    for (std::size_t i = 0; i < corr.size(); ++i) {
        if (std::isfinite(corr[i]) && corr[i] < 0.5) {
            dc.time_below_half_s = dc.time_s[i];
            break;
        }
    }
    std::vector<double> tail;
    for (std::size_t i = corr.size() - corr.size() / 5; i < corr.size(); ++i)
        if (std::isfinite(corr[i])) tail.push_back(corr[i]);
    dc.mean_last_fifth = tail.empty() ? kNone : ga::mean(tail);
    return dc;
}

}  // namespace

std::optional<TwinResult> run_twin(const TwinRequest& rq) {
    if (!(rq.epsilon > 0.0)) throw InputError("--epsilon must be positive");
    if (rq.sample_every < 1) throw InputError("--sample-every must be at least 1");
    const fs::path da = rq.directory / "a", db = rq.directory / "b";
    fs::create_directories(da);
    fs::create_directories(db);
    // Both restart their motion history from their own forces, so the twins differ only
    // by the displacement.
    auto restart = [](Simulation& sim) { sim.reinitialise(); };
    RunInProgress a(da, rq.config, restart);
    const Config& c = a.config();  // what runs: a state file's grain count replaces grains.count
    auto perturb = [&](Simulation& sim) {
        sim.reinitialise([&](Particles& p) {
            if (rq.grain >= p.n_grains)
                throw InputError(
                    fmt::format("--grain {}: the scenario has {} grains", rq.grain, p.n_grains));
            p.x[grain_index_by_id(p)[rq.grain]] += rq.epsilon * c.grains.radius_m;
        });
    };
    RunInProgress b(db, rq.config, perturb);
    SeparationRecord d{
        c.pipe.length_m, c.grains.radius_m, c.integration.gravity_m_s2, {}, {}, {}, {}};
    const bool stepped = step_side_by_side(a, b, rq, d);
    RunRequest post;  // each twin's analysis and figures, as those of a run
    post.quiet = true;
    post.figures = rq.figures;
    post.analysis = rq.analysis;
    post.directory = da;
    const RunOutcome oa = finish_run(a, a.finish_stepping(), post);
    post.directory = db;
    const RunOutcome ob = finish_run(b, b.finish_stepping(), post);
    if (!stepped || oa.exit_code != 0 || ob.exit_code != 0) return std::nullopt;
    write_file_atomically(rq.directory / "separation.csv", d.csv());

    TwinResult tj = separation_result(rq, c, d);
    const RunData ra = open_run(da), rb = open_run(db);
    const EnergySeries ea = read_energies(ra), eb = read_energies(rb);
    tj.energy = compare_energies(ra, ea, rb, eb);
    tj.density_correlation = computed_section([&] { return correlate_density(ra, rb); });
    write_result_file(rq.directory / "twin.json", tj, 1);
    if (rq.figures) {
        try {
            draw_twin_figures(rq.directory, tj, d.time_s, d.phase, ea, eb,
                              "." + c.output.figure_format);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "granpipe: warning: twin figures: %s\n", e.what());
        }
    }
    return tj;
}

}  // namespace granpipe
