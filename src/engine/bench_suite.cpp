#include "engine/bench_suite.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>

#include "engine/system_builder.hpp"

namespace granpipe {

namespace {

constexpr std::int64_t kPaperGrains = 600;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

double process_cpu_s() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Rates {
    double wall, cpu;          // steps per second of wall-clock time, of process CPU time
    double blocked_share;      // of the timed steps, in wavefront blocks
    std::int64_t rolled_back;  // blocks rerun step by step
};

/// Median steps/s of `repetitions` timed blocks of `steps` steps, after one untimed block
/// of steps / 5 (touches every page and settles the neighbour lists). Also per second of
/// CPU time of the process (all threads): on a loaded machine, the one-thread figure that
/// does not count the time the thread was descheduled.
Rates time_steps(Simulation& sim, std::int64_t steps, int repetitions) {
    sim.run(std::max<std::int64_t>(1, steps / 5));
    const SweepStats before = sim.sweep_stats();
    const std::int64_t first = sim.step_count();
    std::vector<double> wall, cpu;
    for (int r = 0; r < repetitions; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = process_cpu_s();
        sim.run(steps);
        const double c1 = process_cpu_s();
        const auto t1 = std::chrono::steady_clock::now();
        wall.push_back(static_cast<double>(steps) / std::chrono::duration<double>(t1 - t0).count());
        cpu.push_back(static_cast<double>(steps) / std::max(c1 - c0, 1e-9));
    }
    const SweepStats& after = sim.sweep_stats();
    const auto timed = static_cast<double>(sim.step_count() - first);
    return {median(wall), median(cpu),
            static_cast<double>(after.blocked_steps - before.blocked_steps) / timed,
            after.rolled_back - before.rolled_back};
}

BenchRow make_row(const char* system, const Simulation& sim, int threads, std::int64_t steps,
                  Rates rates) {
    const double steps_per_s = rates.wall;
    BenchRow row;
    row.cpu_steps_per_s = rates.cpu;
    row.blocked_share = rates.blocked_share;
    row.rolled_back = rates.rolled_back;
    row.system = system;
    row.grains = static_cast<std::int64_t>(sim.particles().n_grains);
    row.walls = static_cast<std::int64_t>(sim.particles().n_walls);
    row.threads = threads;
    row.steps = steps;
    row.steps_per_s = steps_per_s;
    row.grain_steps_per_s = steps_per_s * static_cast<double>(row.grains);
    row.ns_per_grain_step = 1e9 / row.grain_steps_per_s;
    row.peak_rss_bytes = peak_rss_bytes();
    row.bytes_per_particle = row.peak_rss_bytes / static_cast<double>(row.grains + row.walls);
    return row;
}

void print_header(std::ostream& out) {
    out << fmt::format(
        "{:<6} {:>9} {:>9} {:>3} {:>7} {:>11} {:>12} {:>8} {:>10} {:>9} {:>11} {:>8} {:>8} {:>8} "
        "{:>6}\n",
        "system", "grains", "walls", "thr", "steps", "steps/s", "grain-st/s", "ns/g-st", "peak MiB",
        "B/part", "cpu-st/s", "/6e3", "x1thr", "blocked", "rerun");
}

std::string ratio_text(double r) {
    return std::isnan(r) ? "-" : fmt::format("{:.2f}", r);
}

void print_row(std::ostream& out, const BenchRow& r) {
    out << fmt::format(
        "{:<6} {:>9} {:>9} {:>3} {:>7} {:>11.0f} {:>12.3e} {:>8.2f} {:>10.1f} {:>9.0f} {:>11.0f} "
        "{:>8} {:>8} {:>7.0f}% {:>6}\n",
        r.system, r.grains, r.walls, r.threads, r.steps, r.steps_per_s, r.grain_steps_per_s,
        r.ns_per_grain_step, r.peak_rss_bytes / 1048576.0, r.bytes_per_particle, r.cpu_steps_per_s,
        ratio_text(r.cost_vs_6000), ratio_text(r.speedup), 100.0 * r.blocked_share, r.rolled_back);
    out.flush();
}

}  // namespace

void fill_ratios(const std::vector<BenchRow>& earlier, BenchRow& row) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    row.cost_vs_6000 = nan;
    row.speedup = nan;
    auto one_thread_6000 = [](const BenchRow& r) {
        return std::string_view(r.system) == "tiled" && r.grains == 6000 && r.threads == 1;
    };
    if (row.threads == 1) {
        if (one_thread_6000(row)) {
            row.cost_vs_6000 = 1.0;
            return;
        }
        for (const BenchRow& e : earlier) {
            if (one_thread_6000(e)) row.cost_vs_6000 = row.ns_per_grain_step / e.ns_per_grain_step;
        }
        return;
    }
    for (auto e = earlier.rbegin(); e != earlier.rend(); ++e) {
        if (std::string_view(e->system) == row.system && e->grains == row.grains &&
            e->threads == 1) {
            row.speedup = row.steps_per_s / e->steps_per_s;
            return;
        }
    }
}

double peak_rss_bytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) * 1024.0;  // Linux: kilobytes
}

Simulation make_plug_flow_paper_system(std::int64_t warmup_steps) {
    Simulation sim = make_simulation(Config{});
    sim.run(warmup_steps);
    return sim;
}

Simulation tile_along_axis(const Particles& b, const SimulationParams& base_params,
                           std::int64_t tiles, std::size_t block_steps) {
    const std::size_t ng = b.n_grains, nw = b.n_walls, k = static_cast<std::size_t>(tiles);
    const double length = base_params.length_m;
    Particles p;
    p.resize(ng * k, nw * k);
    for (std::size_t c = 0; c < k; ++c) {
        const double shift = length * static_cast<double>(c);
        for (std::size_t i = 0; i < ng; ++i) {
            const std::size_t d = c * ng + i;
            p.x[d] = b.x[i] + shift;
            p.y[d] = b.y[i];
            p.vx[d] = b.vx[i];
            p.vy[d] = b.vy[i];
            p.omega[d] = b.omega[i];
            p.radius[d] = b.radius[i];
            p.mass[d] = b.mass[i];
            p.angle[d] = b.angle[i];
            p.inv_mass[d] = b.inv_mass[i];
            p.inv_inertia[d] = b.inv_inertia[i];
            p.id[d] = static_cast<std::uint32_t>(d);
            p.image[d] = 0;
        }
        for (std::size_t w = 0; w < nw; ++w) {
            const std::size_t s = ng + w, d = ng * k + c * nw + w;
            p.x[d] = b.x[s] + shift;
            p.y[d] = b.y[s];
            p.vx[d] = p.vy[d] = p.omega[d] = 0.0;
            p.radius[d] = b.radius[s];
            p.mass[d] = b.mass[s];
        }
    }
    SimulationParams params = base_params;
    params.length_m = length * static_cast<double>(tiles);
    if (block_steps > 0) params.block_steps = block_steps;
    return Simulation(std::move(p), params);
}

std::vector<BenchRow> run_bench_suite(const BenchOptions& options, std::ostream& out) {
    const int saved_threads = omp_get_max_threads();
    std::vector<BenchRow> rows;
    out << fmt::format(
        "granpipe bench: Gear integrator, dt = 1e-5 s, plug-flow state after {} steps "
        "of the paper's run; OpenMP max threads {}; wavefront blocks of up to {} steps\n",
        options.warmup_steps, saved_threads,
        options.block_steps > 0 ? options.block_steps : SimulationParams{}.block_steps);
    print_header(out);
    Simulation paper = make_plug_flow_paper_system(options.warmup_steps);
    // The tiled rows start from the state after warmup_steps, whatever the paper rows run
    // on from there.
    const Particles plug_flow = paper.particles();
    auto steps_for = [&](std::int64_t grains) {
        if (options.steps > 0) return options.steps;
        return options.quick ? std::max<std::int64_t>(100, 20000000 / grains)
                             : std::max<std::int64_t>(200, 120000000 / grains);
    };
    if (options.paper_row) {
        for (int t : options.threads) {
            omp_set_num_threads(t);
            const std::int64_t steps = steps_for(kPaperGrains);  // the run continues
            BenchRow row = make_row("paper", paper, t, steps, time_steps(paper, steps, 5));
            fill_ratios(rows, row);
            rows.push_back(row);
            print_row(out, rows.back());
        }
    }
    for (std::int64_t size : options.sizes) {
        if (options.quick && size > 60000) continue;
        const std::int64_t tiles = std::max<std::int64_t>(1, size / kPaperGrains);
        for (int t : options.threads) {
            omp_set_num_threads(t);
            Simulation sim = tile_along_axis(plug_flow, paper.params(), tiles, options.block_steps);
            const std::int64_t grains = tiles * kPaperGrains;
            const std::int64_t steps = steps_for(grains);
            const int repetitions = grains <= 60000 ? 3 : 1;
            BenchRow row = make_row("tiled", sim, t, steps, time_steps(sim, steps, repetitions));
            fill_ratios(rows, row);
            rows.push_back(row);
            print_row(out, rows.back());
        }
    }
    omp_set_num_threads(saved_threads);
    return rows;
}

}  // namespace granpipe
