// The wavefront stepper (engine/wavefront_stepper.hpp): prediction slab by slab ahead of
// the contacts, correction slab by slab after them, the corrector and the next predictor
// fused, several steps at a time, the staleness test on the corrector's forecast. Its
// oracle is the production plain stepper (engine/plain_stepper.hpp) in calls of one step,
// where its four lines run as written (predict every grain, update the lists, sum the
// forces, correct every grain): the wavefront must give its bits, for both integrators,
// one slab or many, one thread or two, however the steps are grouped into calls. So must
// the plain stepper in calls of many steps, which fuses one step's corrector with the
// next one's predictor.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/random.hpp"
#include "setup/system_builder.hpp"

namespace granpipe {
namespace {

constexpr std::int64_t kSteps = 600;

/// 4,200 grains (enough for the parallel force sum) streaming along a pipe 7 times the
/// paper's length at 0-4 m/s with transverse kicks, and running into each other across the
/// seam x = L: collisions from the start, rebuilds every few steps, contacts through the
/// ghosts, grains crossing the seam (so the slab sort reorders the store).
struct SweepSystem {
    Config config;
    Particles initial;
    SimulationParams params;
};

/// The threads' shares are equal unless `balanced`: the balancer follows measured
/// speeds, so with it the schedule (how many blocks, how many fall back) depends on the
/// machine's load. The bits never do.
SweepSystem make_setup(IntegratorKind integrator, std::size_t grains_per_slab,
                       bool forecast_blocks = true, bool balanced = false) {
    SweepSystem s;
    s.config.grains.count = 4200;
    s.config.pipe.length_m = 6.66 * 7;
    s.config.grains.distribution = RadiusDistribution::Gaussian;
    s.config.grains.transverse_speed_m_s = 0.5;
    s.initial = generate_particles(s.config);
    Random rng(5);
    const double L = s.config.pipe.length_m;
    for (std::size_t i = 0; i < s.initial.n_grains; ++i) {
        double& vx = s.initial.vx[i];
        vx = 2.0 + rng.uniform(-2.0, 2.0);
        // Grains on either side of the seam x = L run into each other across it.
        if (s.initial.x[i] < 0.3) vx = -1.5;
        if (s.initial.x[i] > L - 0.3) vx = 1.5;
    }
    s.params = simulation_params(s.config);
    s.params.integrator = integrator;
    s.params.grains_per_slab = grains_per_slab;
    s.params.wavefront.forecast_blocks = forecast_blocks;
    s.params.wavefront.balance_shares = balanced;
    s.params.stepper = StepperChoice::Wavefront;
    return s;
}

/// Touching pairs of a grain with a grain ghost (contacts across the seam x = L).
int touching_ghost_pairs(const Particles& p, const PairList& pairs) {
    int n = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const std::uint32_t i = pairs.i[k], j = pairs.j[k];
        if (j < p.grain_ghost_begin()) continue;
        const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
        const double rsum = p.radius[i] + p.radius[j];
        n += dx * dx + dy * dy < rsum * rsum ? 1 : 0;
    }
    return n;
}

/// Every array of the store, as bytes.
std::vector<std::pair<const void*, std::size_t>> arrays_of(Particles& p) {
    std::vector<std::pair<const void*, std::size_t>> out;
    auto add = [&](const auto& v) { out.emplace_back(v.data(), v.size() * sizeof(v[0])); };
    p.for_each_particle_array(add);
    p.for_each_grain_array(add);
    return out;
}

/// The first array (by position in the lists of Particles) that differs, or -1.
int first_difference(Particles a, Particles b) {
    const auto da = arrays_of(a), db = arrays_of(b);
    for (std::size_t k = 0; k < da.size(); ++k) {
        if (da[k].second != db[k].second) return static_cast<int>(k);
        if (std::memcmp(da[k].first, db[k].first, da[k].second) != 0) return static_cast<int>(k);
    }
    return -1;
}

/// The system stepped by `stepper`.
SimulationParams stepped_by(SimulationParams params, StepperChoice stepper) {
    params.stepper = stepper;
    return params;
}
SimulationParams plain(const SimulationParams& params) {
    return stepped_by(params, StepperChoice::Plain);
}
constexpr StepperChoice kBothSteppers[] = {StepperChoice::Wavefront, StepperChoice::Plain};

/// Runs kSteps in calls of the lengths `stretches` (cycled).
Simulation run_in_stretches(const SweepSystem& s, const std::vector<std::int64_t>& stretches,
                            const SimulationParams& params) {
    Simulation sim(s.initial, params);
    std::size_t k = 0;
    while (sim.step_count() < kSteps) {
        const std::int64_t n =
            std::min(stretches[k++ % stretches.size()], kSteps - sim.step_count());
        sim.advance(n);
    }
    return sim;
}

struct Case {
    IntegratorKind integrator;
    std::size_t grains_per_slab;
    int threads;
    bool forecast_blocks = true;  // false: wavefront blocks regardless, rolled back often
    bool balanced = false;        // shares by measured speed: only the bits are asserted
};

class StepSweep : public ::testing::TestWithParam<Case> {};

TEST_P(StepSweep, GivesTheBitsOfThePlainStep) {
    const Case c = GetParam();
    const int saved = omp_get_max_threads();
    omp_set_num_threads(c.threads);
    const SweepSystem s =
        make_setup(c.integrator, c.grains_per_slab, c.forecast_blocks, c.balanced);

    // The oracle: the plain stepper one step per call, the four lines as written.
    Simulation oracle(s.initial, plain(s.params));
    const NeighborList& lists = oracle.neighbors();
    std::int64_t reorders = 0, seam_contacts = 0;
    for (std::int64_t k = 0; k < kSteps; ++k) {
        const std::int64_t before = lists.rebuilds();
        oracle.advance(1);
        reorders += lists.rebuilds() != before && !lists.last_order().empty();
        seam_contacts += touching_ghost_pairs(oracle.particles(), lists.grain_pairs());
    }
    std::printf(
        "%zu slab(s), %d thread(s): %lld rebuilds, %lld of them reordering the store; %lld "
        "contact-steps across the seam\n",
        lists.slabs().count(), c.threads, static_cast<long long>(lists.rebuilds()),
        static_cast<long long>(reorders), static_cast<long long>(seam_contacts));
    EXPECT_GE(lists.rebuilds(), 10) << "the run should cross many rebuilds";
    EXPECT_GE(seam_contacts, 20) << "the run should have contacts across the seam";
    if (lists.slabs().count() > 1) {
        EXPECT_GE(reorders, 1) << "the slab sort should reorder the store during the run";
    }

    const std::vector<std::vector<std::int64_t>> groupings = {{1}, {kSteps}, {1, 2, 7, 50, 13, 3}};
    for (const std::vector<std::int64_t>& g : groupings) {
        const std::string name = "calls of " + std::to_string(g.front()) +
                                 (g.size() > 1 ? " and others" : "") + " steps";
        if (g.size() > 1) {
            const Simulation fused = run_in_stretches(s, g, plain(s.params));
            EXPECT_EQ(first_difference(fused.particles(), oracle.particles()), -1)
                << "plain stepper, " << name << ": the store differs (array index shown)";
        }
        const Simulation sim = run_in_stretches(s, g, s.params);
        EXPECT_EQ(sim.neighbors().rebuilds(), lists.rebuilds()) << name;
        EXPECT_EQ(first_difference(sim.particles(), oracle.particles()), -1)
            << name << ": the store differs from the plain stepper's (array index shown)";
        const SweepStats& w = sim.sweep_stats();
        std::printf("  %s: %lld wavefront blocks (%lld steps), %lld fallbacks (%lld steps rerun)\n",
                    name.c_str(), static_cast<long long>(w.blocks),
                    static_cast<long long>(w.blocked_steps), static_cast<long long>(w.rolled_back),
                    static_cast<long long>(w.rerun_steps));
        if (lists.slabs().count() > 1 && g.front() == kSteps && !c.balanced) {
            // One long call: the wavefront must have run, and (blocks forced) fallen back.
            EXPECT_GE(w.blocks, 5) << name;
            EXPECT_GT(w.single_steps, 0) << name << ": the first step runs on its own";
            if (!c.forecast_blocks) {
                EXPECT_GE(w.rolled_back, 5) << name;
                // On one thread every block is block_steps long: more steps rerun than
                // that per fallback means some went back over earlier blocks, to the
                // motion they kept.
                if (c.threads == 1) {
                    EXPECT_GT(w.rerun_steps, w.rolled_back * static_cast<std::int64_t>(
                                                                 s.params.wavefront.block_steps))
                        << name;
                }
            }
        }
        if (lists.slabs().count() == 1) {
            EXPECT_EQ(w.blocks + w.rolled_back, 0) << name;
        }
    }
    omp_set_num_threads(saved);
}

TEST(StepSweepStop, EndsTheCallAfterTheStepAsked) {
    // The predicate is asked before each step or wavefront block; the step at which it
    // first answers true is the call's last, and the state is the corrected one, bit for
    // bit that of as many single steps. Blocks forced, so that asks are blocks apart.
    const SweepSystem s = make_setup(IntegratorKind::Gear, 140, false);
    Simulation stopped(s.initial, s.params), single(s.initial, plain(s.params));
    int asked = 0;
    std::int64_t step_at_fifth = -1;
    auto stop_at_fifth = [&] {
        if (++asked < 5) return false;
        step_at_fifth = stopped.step_count();
        return true;
    };
    stopped.advance(1000, stop_at_fifth);
    EXPECT_EQ(asked, 5);
    EXPECT_EQ(stopped.step_count(), step_at_fifth + 1);
    EXPECT_GT(stopped.step_count(), 5) << "the asks should have been blocks apart";
    EXPECT_LE(stopped.step_count(),
              static_cast<std::int64_t>(4 * s.params.wavefront.block_steps + 1));
    for (std::int64_t k = 0; k < stopped.step_count(); ++k) single.advance(1);
    EXPECT_EQ(first_difference(stopped.particles(), single.particles()), -1);
    // A later call goes on from there as if never interrupted.
    const std::int64_t at = stopped.step_count();
    stopped.advance(50);
    single.advance(50);
    EXPECT_EQ(stopped.step_count(), at + 50);
    EXPECT_EQ(first_difference(stopped.particles(), single.particles()), -1);
}

TEST(StepSweepCalls, OpenAndCloseInsideBlocks) {
    // Grains at rest (gravity alone moves them a micrometre in 100 steps): the lists hold
    // for every step, so after the first call (whose first step knows no bounds yet) every
    // step of a call runs in a wavefront block, its first step (predicting slab by slab)
    // and its last (correcting only) included, with the bits of single steps. Equal
    // shares (make_setup), so that the count does not depend on the threads' speeds.
    SweepSystem s = make_setup(IntegratorKind::Gear, 70, true);
    for (std::size_t i = 0; i < s.initial.n_grains; ++i) s.initial.vx[i] = s.initial.vy[i] = 0.0;
    const int saved = omp_get_max_threads();
    for (const int threads : {1, 2}) {
        omp_set_num_threads(threads);
        Simulation calls(s.initial, s.params), single(s.initial, plain(s.params));
        calls.advance(20);
        for (int call = 0; call < 3; ++call) {
            const SweepStats before = calls.sweep_stats();
            calls.advance(40);
            const SweepStats& after = calls.sweep_stats();
            EXPECT_EQ(after.blocked_steps - before.blocked_steps, 40)
                << threads << " thread(s), call " << call;
            EXPECT_EQ(after.single_steps, before.single_steps)
                << "no step of the call ran on its own";
        }
        EXPECT_EQ(calls.neighbors().rebuilds(), 1) << "the lists should have held throughout";
        for (int k = 0; k < 140; ++k) single.advance(1);
        EXPECT_EQ(first_difference(calls.particles(), single.particles()), -1)
            << threads << " thread(s)";
    }
    omp_set_num_threads(saved);
}

/// The grains `keep` of p (in that order) and all its wall grains, without ghosts.
Particles some_grains(Particles p, const std::vector<std::size_t>& keep) {
    Particles q;
    q.resize(keep.size(), p.n_walls);
    auto copy = [&](auto& from, auto& to, bool walls) {
        for (std::size_t k = 0; k < keep.size(); ++k) to[k] = from[keep[k]];
        if (!walls) return;
        for (std::size_t w = 0; w < p.n_walls; ++w) to[keep.size() + w] = from[p.n_grains + w];
    };
    std::vector<std::vector<double>*> to;
    q.for_each_particle_array([&](std::vector<double>& a) { to.push_back(&a); });
    std::size_t k = 0;
    p.for_each_particle_array([&](std::vector<double>& a) { copy(a, *to[k++], true); });
    std::vector<void*> grain_to;
    q.for_each_grain_array([&](auto& a) { grain_to.push_back(&a); });
    k = 0;
    p.for_each_grain_array([&](auto& a) {
        copy(a, *static_cast<std::remove_reference_t<decltype(a)>*>(grain_to[k++]), false);
    });
    return q;
}

/// The grains of p but every `every`-th, keeping the largest (so that the lists' reach,
/// which it sets, stays the same).
std::vector<std::size_t> thinned(const Particles& p, std::size_t every) {
    const std::size_t largest = static_cast<std::size_t>(
        std::max_element(p.radius.begin(),
                         p.radius.begin() + static_cast<std::ptrdiff_t>(p.n_grains)) -
        p.radius.begin());
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        if (i % every != 0 || i == largest) keep.push_back(i);
    }
    return keep;
}

TEST(StepSweepEdits, AGrainCountChangedBetweenCallsStartsAfresh) {
    // The open pipe's case: grains removed between calls of a running wavefront (its
    // bounds, saved motion, shares and buffers all sized for 4,200 grains and 30 slabs;
    // 4,100 stay, enough for two threads). It must go on exactly as a simulation made
    // from the edited store.
    const SweepSystem s = make_setup(IntegratorKind::Gear, 140, false);
    const int saved = omp_get_max_threads();
    for (const int threads : {1, 2}) {
        omp_set_num_threads(threads);
        Simulation running(s.initial, s.params);
        running.advance(150);
        ASSERT_GT(running.sweep_stats().blocks, 0);
        const Particles fewer = some_grains(running.particles(), thinned(running.particles(), 42));
        running.reinitialise([&](Particles& p) { p = fewer; });
        Simulation fresh(fewer, s.params);
        ASSERT_LT(running.neighbors().slabs().count(), 30U);
        for (const std::int64_t n : {1, 40, 7, 150}) {
            running.advance(n);
            fresh.advance(n);
        }
        EXPECT_EQ(first_difference(running.particles(), fresh.particles()), -1)
            << threads << " thread(s)";
    }
    omp_set_num_threads(saved);
}

TEST(StepSweepRunaway, EndsTheCallWithoutARebuild) {
    // A grain kicked to 1 m per step (the pipe is 5 cm wide): the first step whose
    // positions ran away is the call's last, and rebuilds no lists over them (their stale
    // lists would be rebuilt otherwise), whichever stepper runs.
    const SweepSystem s = make_setup(IntegratorKind::Gear, 140);
    for (const StepperChoice stepper : kBothSteppers) {
        Simulation sim(s.initial, stepped_by(s.params, stepper));
        sim.watch_runaway(0.1);
        sim.advance(50);
        ASSERT_FALSE(sim.ran_away());
        const std::int64_t rebuilds = sim.neighbors().rebuilds();
        sim.edit([](Particles& p) { p.vy[0] = 1e5; });
        sim.advance(1000);
        EXPECT_TRUE(sim.ran_away());
        EXPECT_EQ(sim.step_count(), 51);
        EXPECT_EQ(sim.neighbors().rebuilds(), rebuilds);
    }
}

TEST(StepSweepProbe, SplitsTheTimeOnlyWhileAttached) {
    const SweepSystem s = make_setup(IntegratorKind::Gear, 140);
    for (const StepperChoice stepper : kBothSteppers) {
        Simulation sim(s.initial, stepped_by(s.params, stepper));
        StepProbe probe;
        sim.attach_probe(&probe);
        sim.advance(kSteps);
        // Each part ran (the first step on its own, blocks, rebuilds) and took some time.
        if (stepper == StepperChoice::Wavefront) {
            ASSERT_GT(sim.sweep_stats().blocks, 0);
            EXPECT_GT(probe.block_s, 0.0);
        } else {
            EXPECT_EQ(probe.block_s, 0.0) << "the plain stepper runs no blocks";
        }
        EXPECT_GT(probe.single_s, 0.0);
        EXPECT_GT(probe.rebuild_s, 0.0);
        sim.attach_probe(nullptr);
        const StepProbe seen = probe;
        sim.advance(100);
        EXPECT_EQ(probe.block_s, seen.block_s);
        EXPECT_EQ(probe.single_s, seen.single_s);
        EXPECT_EQ(probe.rebuild_s, seen.rebuild_s);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Systems, StepSweep,
    ::testing::Values(Case{IntegratorKind::Gear, std::size_t{1} << 30, 1},  // one slab
                      Case{IntegratorKind::Gear, 140, 1},                   // 30 slabs
                      Case{IntegratorKind::Gear, 140, 2}, Case{IntegratorKind::Gear, 140, 1, false},
                      Case{IntegratorKind::Gear, 140, 3, false},
                      Case{IntegratorKind::Gear, 140, 2, false, true},
                      Case{IntegratorKind::VelocityVerlet, std::size_t{1} << 30, 1},
                      Case{IntegratorKind::VelocityVerlet, 140, 2}),
    [](const ::testing::TestParamInfo<Case>& param_info) {
        return std::string(param_info.param.integrator == IntegratorKind::Gear ? "Gear"
                                                                               : "Verlet") +
               (param_info.param.grains_per_slab > 100000 ? "OneSlab" : "ThirtySlabs") +
               std::to_string(param_info.param.threads) + "Threads" +
               (param_info.param.forecast_blocks ? "" : "BlocksForced") +
               (param_info.param.balanced ? "Balanced" : "");
    });

}  // namespace
}  // namespace granpipe
