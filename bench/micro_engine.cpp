// Google Benchmark microbenchmarks of the three hot kernels of a step, on the paper's
// plug-flow state (600 grains after 40,000 steps), tiled along the axis for larger sizes
// (Arg = number of tiles). Whole-run figures: `granpipe bench` (docs/performance.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>

#include "bench/bench_suite.hpp"
#include "engine/force_field.hpp"
#include "integrate/gear.hpp"

namespace granpipe {
namespace {

Simulation& plug_flow(std::int64_t tiles) {
    static Simulation paper = make_plug_flow_paper_system(40000);
    static std::map<std::int64_t, std::unique_ptr<Simulation>> tiled;
    auto& slot = tiled[tiles];
    if (!slot) {
        slot = std::make_unique<Simulation>(tile_along_axis(paper, tiles));
        slot->advance(200);  // settle the tiled state's motion history
    }
    return *slot;
}

void set_counters(benchmark::State& state, const Simulation& sim) {
    state.counters["grains/s"] = benchmark::Counter(
        static_cast<double>(sim.particles().n_grains) * static_cast<double>(state.iterations()),
        benchmark::Counter::kIsRate);
    state.counters["pairs"] = static_cast<double>(sim.neighbors().grain_pairs().size());
}

// Contact kernel: gravity, grain-grain and grain-wall contacts, ghost folding.
void BM_ContactForces(benchmark::State& state) {
    Simulation& sim = plug_flow(state.range(0));
    Particles p = sim.particles();
    for (auto _ : state) {
        compute_forces(p, sim.neighbors(), sim.params().forces);
        benchmark::DoNotOptimize(p.fx.data());
    }
    set_counters(state, sim);
}
BENCHMARK(BM_ContactForces)->Arg(1)->Arg(10)->Arg(100);

// The serial reference loop (the oracle), for comparison.
void BM_ContactForcesReference(benchmark::State& state) {
    Simulation& sim = plug_flow(state.range(0));
    Particles p = sim.particles();
    for (auto _ : state) {
        compute_forces_reference(p, sim.neighbors(), sim.params().forces);
        benchmark::DoNotOptimize(p.fx.data());
    }
    set_counters(state, sim);
}
BENCHMARK(BM_ContactForcesReference)->Arg(1)->Arg(10)->Arg(100);

// Neighbour search: a full rebuild (wrap, ghosts, cell grid, lists, gather index).
void BM_NeighborRebuild(benchmark::State& state) {
    Simulation& sim = plug_flow(state.range(0));
    Particles p = sim.particles();
    NeighborList lists = sim.neighbors();
    for (auto _ : state) {
        lists.rebuild(p);
        benchmark::DoNotOptimize(lists.grain_pairs().i.data());
    }
    set_counters(state, sim);
}
BENCHMARK(BM_NeighborRebuild)->Arg(1)->Arg(10)->Arg(100)->Arg(1000);

/// The plug-flow state with forces held at m a and a still history: the state stays a
/// uniform acceleration, bounded for any number of integrator steps (a fixed non-matching
/// force would blow up).
Particles still_history(const Simulation& sim) {
    Particles p = sim.particles();
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        p.fx[i] = p.ax[i] / p.inv_mass[i];
        p.fy[i] = p.ay[i] / p.inv_mass[i];
        p.torque[i] = p.alpha[i] / p.inv_inertia[i];
        p.x3[i] = p.y3[i] = p.x4[i] = p.y4[i] = p.x5[i] = p.y5[i] = p.angle3[i] = 0.0;
    }
    return p;
}

// Integrator: one Gear predict + correct as separate passes (forces held fixed), as at
// the ends of a call of Simulation::advance.
void BM_GearPredictCorrect(benchmark::State& state) {
    Simulation& sim = plug_flow(state.range(0));
    Particles p = still_history(sim);
    const GearIntegrator gear(sim.params().dt_s);
    for (auto _ : state) {
        gear.predict(p);
        gear.correct(p);
        benchmark::DoNotOptimize(p.x.data());
    }
    set_counters(state, sim);
}
BENCHMARK(BM_GearPredictCorrect)->Arg(1)->Arg(10)->Arg(100);

// Integrator: the fused in-place corrector + next predictor that runs inside a call of
// Simulation::advance, slab by slab (here kGrainsPerSlab grains at a time).
void BM_GearCorrectAndPredict(benchmark::State& state) {
    Simulation& sim = plug_flow(state.range(0));
    Particles p = still_history(sim);
    const GearIntegrator gear(sim.params().dt_s);
    for (auto _ : state) {
        for (std::size_t b = 0; b < p.n_grains; b += kGrainsPerSlab) {
            gear.correct_and_predict_range(p, b, std::min(p.n_grains, b + kGrainsPerSlab));
        }
        benchmark::DoNotOptimize(p.x.data());
    }
    set_counters(state, sim);
}
BENCHMARK(BM_GearCorrectAndPredict)->Arg(1)->Arg(10)->Arg(100);

}  // namespace
}  // namespace granpipe
