#include "bench/bench_suite.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "bench/host_yardstick.hpp"
#include "setup/system_builder.hpp"

namespace granpipe {

namespace {

constexpr std::int64_t kPaperGrains = 600;
constexpr std::int64_t kReferenceGrains = 6000;  // the /6e3 column's system

double median(std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double process_cpu_s() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// What one timed window of steps gave.
struct Window {
    double wall = 0, cpu = 0;  // steps per second of wall-clock time, of process CPU time
    std::int64_t blocked = 0, rolled_back = 0;  // steps in blocks, blocks rerun
    double rebuild_s = 0, plain_s = 0;          // seconds in rebuilds, in plain steps
};

/// Times `steps` steps of `sim` on `threads` OpenMP threads. CPU time is that of the
/// process (all threads): on a loaded machine, the one-thread figure that does not count
/// the time the thread was descheduled.
Window time_window(Simulation& sim, int threads, std::int64_t steps) {
    omp_set_num_threads(threads);
    const SweepStats before = sim.sweep_stats();
    StepProbe probe;  // the time split of this window
    sim.attach_probe(&probe);
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = process_cpu_s();
    sim.advance(steps);
    const double c1 = process_cpu_s();
    const auto t1 = std::chrono::steady_clock::now();
    sim.attach_probe(nullptr);
    const SweepStats& after = sim.sweep_stats();
    Window w;
    w.wall = static_cast<double>(steps) / std::chrono::duration<double>(t1 - t0).count();
    w.cpu = static_cast<double>(steps) / std::max(c1 - c0, 1e-9);
    w.blocked = after.blocked_steps - before.blocked_steps;
    w.rolled_back = after.rolled_back - before.rolled_back;
    w.rebuild_s = probe.rebuild_s;
    w.plain_s = probe.single_s;
    return w;
}

/// A simulation timed in rounds: each round, one window per thread count.
struct TimedSystem {
    const char* name;
    Simulation* sim;
    std::int64_t steps;                             // per window
    std::vector<std::vector<Window>> windows = {};  // [thread count][round]
    // The host yardstick (bench/host_yardstick.hpp) after each round's windows, per
    // thread count and round: arithmetic operations and bytes streamed per second.
    std::vector<std::vector<double>> arithmetic = {}, streaming = {};
};

/// The one-thread reference of the /6e3 column: its windows, one per round, each taken
/// next to the one-thread window of the system it is compared with.
struct Reference {
    Simulation* sim = nullptr;  // null: none
    std::int64_t steps = 0;
    std::vector<Window> windows;  // [round]
};

double ns_per_grain_step(const Simulation& sim, const Window& w) {
    return 1e9 / (w.wall * static_cast<double>(sim.particles().n_grains));
}

/// Pages faulted in, and two list rebuilds, so that the lists, the reorder scratch and the
/// saved motion have grown to their working size before any window (at most 4 windows'
/// worth of steps).
void warm_up(TimedSystem& system) {
    system.sim->advance(std::max<std::int64_t>(1, system.steps / 5));
    const std::int64_t rebuilt = system.sim->neighbors().rebuilds();
    for (std::int64_t k = 0; k < 40 && system.sim->neighbors().rebuilds() < rebuilt + 2; ++k) {
        system.sim->advance(std::max<std::int64_t>(1, system.steps / 10));
    }
}

/// Runs the rounds. Round r times every thread count once, in the order given on even
/// rounds and in reverse on odd ones (so that a drift of the host shifts no count
/// against another), and the reference just before the one-thread window on even rounds,
/// just after it on odd ones; the companion (the same system with another law, when
/// given) likewise next to every window.
void time_rounds(TimedSystem& system, const std::vector<int>& threads, int rounds, Reference& ref,
                 TimedSystem* companion = nullptr) {
    warm_up(system);
    if (companion) {
        warm_up(*companion);
        companion->windows.assign(threads.size(), {});
    }
    system.windows.assign(threads.size(), {});
    system.arithmetic.assign(threads.size(), {});
    system.streaming.assign(threads.size(), {});
    ref.windows.clear();
    for (int r = 0; r < rounds; ++r) {
        const bool forward = r % 2 == 0;
        auto nth = [&](std::size_t j) { return forward ? j : threads.size() - 1 - j; };
        for (std::size_t j = 0; j < threads.size(); ++j) {
            const std::size_t k = nth(j);
            const bool paired = ref.sim != nullptr && threads[k] == 1;
            auto next_to = [&](TimedSystem* other) {
                if (other)
                    other->windows[k].push_back(time_window(*other->sim, threads[k], other->steps));
            };
            if (paired && forward) ref.windows.push_back(time_window(*ref.sim, 1, ref.steps));
            if (!forward) next_to(companion);
            system.windows[k].push_back(time_window(*system.sim, threads[k], system.steps));
            if (forward) next_to(companion);
            if (paired && !forward) ref.windows.push_back(time_window(*ref.sim, 1, ref.steps));
        }
        // What the host gave each thread count in this round, in the same order.
        for (std::size_t j = 0; j < threads.size(); ++j) {
            const std::size_t k = nth(j);
            system.arithmetic[k].push_back(host_arithmetic_rate(threads[k]));
            system.streaming[k].push_back(host_streaming_rate(system.sim->particles(), threads[k]));
        }
    }
    if (companion) {
        companion->arithmetic = system.arithmetic;
        companion->streaming = system.streaming;
    }
}

/// Row k of a system timed in rounds. A one-thread row is compared with the reference
/// windows of its rounds; `is_reference`: the system is the reference itself (1.00).
/// `particles_held`: grains and wall grains of every system alive in the process (this
/// one, its companion, the reference and the paper's), which share the peak RSS.
BenchRow make_row(const TimedSystem& system, const std::vector<int>& threads, std::size_t k,
                  const Reference& ref, bool is_reference, double particles_held) {
    const Simulation& sim = *system.sim;
    const std::vector<Window>& ws = system.windows[k];
    std::vector<double> wall, cpu;
    std::int64_t blocked = 0;
    double seconds = 0, rebuild_s = 0, plain_s = 0;
    BenchRow row;
    for (const Window& w : ws) {
        wall.push_back(w.wall);
        cpu.push_back(w.cpu);
        blocked += w.blocked;
        row.rolled_back += w.rolled_back;
        seconds += static_cast<double>(system.steps) / w.wall;
        rebuild_s += w.rebuild_s;
        plain_s += w.plain_s;
    }
    row.system = system.name;
    row.grains = static_cast<std::int64_t>(sim.particles().n_grains);
    row.walls = static_cast<std::int64_t>(sim.particles().n_walls);
    row.threads = threads[k];
    row.steps = system.steps;
    row.rounds = static_cast<int>(ws.size());
    row.steps_per_s = median(wall);
    row.cpu_steps_per_s = median(cpu);
    row.grain_steps_per_s = row.steps_per_s * static_cast<double>(row.grains);
    row.ns_per_grain_step = 1e9 / row.grain_steps_per_s;
    row.peak_rss_bytes = peak_rss_bytes();
    row.bytes_per_particle = row.peak_rss_bytes / particles_held;
    const auto timed = static_cast<std::int64_t>(ws.size()) * system.steps;
    row.blocked_share =
        static_cast<double>(blocked) / static_cast<double>(std::max<std::int64_t>(timed, 1));
    row.rebuild_time_share = rebuild_s / std::max(seconds, 1e-12);
    row.plain_time_share = plain_s / std::max(seconds, 1e-12);
    const auto one = std::find(threads.begin(), threads.end(), 1);
    if (threads[k] != 1 && one != threads.end()) {
        std::vector<double> one_wall;
        for (const Window& w : system.windows[static_cast<std::size_t>(one - threads.begin())]) {
            one_wall.push_back(w.wall);
        }
        row.speedup = paired_ratio(wall, one_wall);
        const auto one_k = static_cast<std::size_t>(one - threads.begin());
        row.host_arithmetic = paired_ratio(system.arithmetic[k], system.arithmetic[one_k]);
        row.host_streaming = paired_ratio(system.streaming[k], system.streaming[one_k]);
    }
    if (threads[k] == 1 && is_reference) row.cost_vs_6000 = {1.0, 1.0, 1.0};
    if (threads[k] == 1 && ref.sim != nullptr) {
        std::vector<double> cost, ref_cost;
        for (const Window& w : ws) cost.push_back(ns_per_grain_step(sim, w));
        for (const Window& w : ref.windows) ref_cost.push_back(ns_per_grain_step(*ref.sim, w));
        row.cost_vs_6000 = paired_ratio(cost, ref_cost);
    }
    return row;
}

/// The paired cost of a companion's windows over the paper's law's (make_row's
/// cost_vs_paper_law).
PairedRatio cost_vs(const TimedSystem& companion, const TimedSystem& paper_law, std::size_t k) {
    std::vector<double> cost, base;
    for (const Window& w : companion.windows[k])
        cost.push_back(ns_per_grain_step(*companion.sim, w));
    for (const Window& w : paper_law.windows[k])
        base.push_back(ns_per_grain_step(*paper_law.sim, w));
    return paired_ratio(cost, base);
}

void print_header(std::ostream& out) {
    out << fmt::format(
        "{:<7} {:>9} {:>9} {:>3} {:>7} {:>11} {:>12} {:>8} {:>10} {:>9} {:>11} {:>6} {:>11} "
        "{:>6} {:>11} {:>8} {:>6} {:>7} {:>6} {:>6} {:>6} {:>6} {:>11}\n",
        "system", "grains", "walls", "thr", "steps", "steps/s", "grain-st/s", "ns/g-st", "peak MiB",
        "B/part", "cpu-st/s", "/6e3", "range", "x1thr", "range", "blocked", "rerun", "rebuild",
        "plain", "h-arit", "h-strm", "/law", "range");
}

std::string median_text(const PairedRatio& r) {
    return std::isnan(r.median) ? "-" : fmt::format("{:.2f}", r.median);
}

std::string range_text(const PairedRatio& r) {
    return std::isnan(r.median) ? "-" : fmt::format("{:.2f}-{:.2f}", r.low, r.high);
}

void print_row(std::ostream& out, const BenchRow& r) {
    out << fmt::format(
        "{:<7} {:>9} {:>9} {:>3} {:>7} {:>11.0f} {:>12.3e} {:>8.2f} {:>10.1f} {:>9.0f} {:>11.0f} "
        "{:>6} {:>11} {:>6} {:>11} {:>7.0f}% {:>6} {:>6.1f}% {:>5.1f}% {:>6} {:>6} {:>6} {:>11}\n",
        r.system, r.grains, r.walls, r.threads, r.steps, r.steps_per_s, r.grain_steps_per_s,
        r.ns_per_grain_step, r.peak_rss_bytes / 1048576.0, r.bytes_per_particle, r.cpu_steps_per_s,
        median_text(r.cost_vs_6000), range_text(r.cost_vs_6000), median_text(r.speedup),
        range_text(r.speedup), 100.0 * r.blocked_share, r.rolled_back, 100.0 * r.rebuild_time_share,
        100.0 * r.plain_time_share, median_text(r.host_arithmetic), median_text(r.host_streaming),
        median_text(r.cost_vs_paper_law), range_text(r.cost_vs_paper_law));
    out.flush();
}

}  // namespace

PairedRatio paired_ratio(const std::vector<double>& numerator,
                         const std::vector<double>& denominator) {
    PairedRatio r;
    const std::size_t n = std::min(numerator.size(), denominator.size());
    if (n == 0) return r;
    std::vector<double> q(n);
    for (std::size_t i = 0; i < n; ++i) q[i] = numerator[i] / denominator[i];
    r.median = median(q);
    r.low = *std::min_element(q.begin(), q.end());
    r.high = *std::max_element(q.begin(), q.end());
    return r;
}

std::vector<int> distinct_thread_counts(const std::vector<int>& threads) {
    std::vector<int> out;
    for (int t : threads) {
        if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
    }
    return out;
}

double peak_rss_bytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) * 1024.0;  // Linux: kilobytes
}

ContactLaw history_law(const ContactLaw& paper) {
    ContactLaw law = paper;
    law.tangential_model = TangentialModel::SpringCoulomb;
    law.k_t_ratio = 0.8;
    return law;
}

Simulation make_plug_flow_paper_system(std::int64_t warmup_steps) {
    Simulation sim = make_simulation(Config{});
    sim.advance(warmup_steps);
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
    if (block_steps > 0) params.wavefront.block_steps = block_steps;
    return Simulation(std::move(p), params);
}

std::vector<BenchRow> run_bench_suite(const BenchOptions& options, std::ostream& out) {
    const int saved_threads = omp_get_max_threads();
    const std::vector<int> threads = distinct_thread_counts(options.threads);
    const int rounds = std::max(1, options.rounds);
    const bool one_thread = std::find(threads.begin(), threads.end(), 1) != threads.end();
    std::vector<BenchRow> rows;
    out << fmt::format(
        "granpipe bench: Gear integrator, dt = 1e-5 s, plug-flow state after {} steps "
        "of the paper's run; OpenMP max threads {}; wavefront blocks of up to {} steps\n"
        "{} interleaved rounds per system, each one window per thread count; figures are "
        "medians over the rounds, ratios medians (and ranges) of the ratios within a round\n"
        "rebuild, plain: shares of the time in list rebuilds and in steps outside blocks; "
        "h-arit, h-strm: the host's own speedup in the same rounds (register-only "
        "arithmetic; reading this system's store)\n",
        options.warmup_steps, saved_threads,
        options.block_steps > 0 ? options.block_steps : WavefrontParams{}.block_steps, rounds);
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
    std::optional<Simulation> reference;  // the /6e3 reference, made when first needed
    auto particles = [](const Simulation* sim) {
        return sim ? static_cast<double>(sim->particles().n_grains + sim->particles().n_walls)
                   : 0.0;
    };
    auto emit = [&](const TimedSystem& system, const Reference& ref, bool is_reference,
                    const TimedSystem* companion) {
        // The paper's system lives through the whole run, the reference from the first
        // row that needs it on.
        const double held = particles(system.sim) + (companion ? particles(companion->sim) : 0) +
                            (reference ? particles(&*reference) : 0) +
                            (system.sim == &paper ? 0 : particles(&paper));
        for (std::size_t k = 0; k < threads.size(); ++k) {
            rows.push_back(make_row(system, threads, k, ref, is_reference, held));
            print_row(out, rows.back());
        }
        if (!companion) return;
        const Reference none;
        for (std::size_t k = 0; k < threads.size(); ++k) {
            rows.push_back(make_row(*companion, threads, k, none, false, held));
            rows.back().cost_vs_paper_law = cost_vs(*companion, system, k);
            print_row(out, rows.back());
        }
    };
    // The same system with the history law: the paper's law's state, its history fresh.
    auto companion_of = [&](const Particles& p, std::int64_t tiles) {
        std::optional<Simulation> sim;
        if (!options.history_law) return sim;
        SimulationParams params = paper.params();
        params.forces.law = history_law(params.forces.law);
        sim.emplace(tile_along_axis(p, params, tiles, tiles > 1 ? options.block_steps : 0));
        return sim;
    };
    if (options.paper_row) {
        TimedSystem system{.name = "paper", .sim = &paper, .steps = steps_for(kPaperGrains)};
        // (the run continues)
        std::optional<Simulation> h = companion_of(paper.particles(), 1);
        TimedSystem companion{.name = "paper-h", .sim = h ? &*h : nullptr, .steps = system.steps};
        Reference none;
        time_rounds(system, threads, rounds, none, h ? &companion : nullptr);
        emit(system, none, false, h ? &companion : nullptr);
    }
    // The /6e3 reference: the 6,000-grain pipe on one thread, timed next to each
    // one-thread window of a longer pipe.
    constexpr std::int64_t kReferenceTiles = kReferenceGrains / kPaperGrains;
    for (std::int64_t size : options.sizes) {
        if (options.quick && size > 60000) continue;
        const std::int64_t tiles = std::max<std::int64_t>(1, size / kPaperGrains);
        Simulation sim = tile_along_axis(plug_flow, paper.params(), tiles, options.block_steps);
        TimedSystem system{.name = "tiled", .sim = &sim, .steps = steps_for(tiles * kPaperGrains)};
        Reference ref;
        if (one_thread && tiles != kReferenceTiles) {
            if (!reference) {
                reference.emplace(tile_along_axis(plug_flow, paper.params(), kReferenceTiles,
                                                  options.block_steps));
                omp_set_num_threads(1);
                reference->advance(std::max<std::int64_t>(1, steps_for(kReferenceGrains) / 5));
            }
            ref.sim = &*reference;
            ref.steps = steps_for(kReferenceGrains);
        }
        std::optional<Simulation> h = companion_of(plug_flow, tiles);
        TimedSystem companion{.name = "tiled-h", .sim = h ? &*h : nullptr, .steps = system.steps};
        time_rounds(system, threads, rounds, ref, h ? &companion : nullptr);
        emit(system, ref, tiles == kReferenceTiles, h ? &companion : nullptr);
    }
    omp_set_num_threads(saved_threads);
    return rows;
}

}  // namespace granpipe
