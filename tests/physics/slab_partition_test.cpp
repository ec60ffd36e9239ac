// The slab decomposition of the force sum (neighbor/slab_partition.hpp,
// engine/force_field.cpp): the slab count rule, the stable sort, the invariants of the
// ranges along a run, forces equal to the plain serial loop (bit for bit for one slab, to
// round-off for several), the physics unchanged by the slab count, and outputs listed by
// identity however the store is ordered.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/random.hpp"
#include "observe/energies.hpp"
#include "setup/system_builder.hpp"

namespace granpipe {
namespace {

TEST(SlabCount, FollowsGrainsAndWidth) {
    const double reach = 0.0022;
    EXPECT_EQ(slab_count(600, 6.66, reach, 2048), 1u);   // the paper's system: one slab
    EXPECT_EQ(slab_count(4095, 6.66, reach, 2048), 1u);  // fewer than two slabs' worth
    EXPECT_EQ(slab_count(4096, 6.66, reach, 2048), 2u);
    EXPECT_EQ(slab_count(60000, 66.6, reach, 2048), 29u);
    EXPECT_EQ(slab_count(1000000, 0.01, reach, 2048), 4u);  // at least reach wide
    EXPECT_EQ(slab_count(1000000, 0.003, reach, 2048), 1u);
}

TEST(SlabSortOrder, IsAStableSortBySlabFrontFirst) {
    Random rng(7);
    const std::size_t n = 5000, slabs = 6;
    const double length = 1.2, width = length / slabs, reach = 0.05;
    std::vector<double> x(n);
    for (double& v : x) v = rng.uniform(0.0, length);
    std::vector<std::uint32_t> order, key_start;
    CountingSort scratch;
    ASSERT_TRUE(slab_sort_order(x, n, slabs, width, reach, order, key_start, scratch));
    ASSERT_EQ(order.size(), n);
    std::vector<std::uint32_t> seen(order);
    std::sort(seen.begin(), seen.end());
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(seen[k], k) << "not a permutation";
    auto key = [&](std::uint32_t i) {
        const std::size_t s = slab_of(x[i], width, slabs);
        return 2 * s + (x[i] - static_cast<double>(s) * width < reach ? 0 : 1);
    };
    for (std::size_t k = 1; k < n; ++k) {
        ASSERT_LE(key(order[k - 1]), key(order[k]));
        if (key(order[k - 1]) == key(order[k])) {
            ASSERT_LT(order[k - 1], order[k]) << "unstable";
        }
    }
    // Sorted input: identity, reported as no reordering.
    std::vector<double> sorted(n);
    for (std::size_t k = 0; k < n; ++k) sorted[k] = x[order[k]];
    EXPECT_FALSE(slab_sort_order(sorted, n, slabs, width, reach, order, key_start, scratch));
    EXPECT_TRUE(order.empty());
}

/// 6,000 grains in a pipe 10 times the paper's length: two slabs of the default size,
/// many collisions from the start.
Config long_pipe() {
    Config c;
    c.grains.count = 6000;
    c.pipe.length_m = 6.66 * 10;
    c.grains.distribution = RadiusDistribution::Gaussian;
    c.grains.transverse_speed_m_s = 0.3;
    return c;
}

/// The generated system, its grains in a random order when `shuffled` (generation lists
/// them along the axis, and uniform motion keeps that order: the slab sort then has
/// nothing to do).
Simulation make(const Config& c, std::size_t grains_per_slab, bool shuffled = false) {
    SimulationParams params = simulation_params(c);
    params.grains_per_slab = grains_per_slab;
    Particles p = generate_particles(c);
    if (shuffled) {
        std::vector<std::uint32_t> order(p.n_grains);
        std::iota(order.begin(), order.end(), 0u);
        Random rng(11);
        for (std::size_t k = order.size() - 1; k > 0; --k) {
            std::swap(order[k], order[rng.next_u64() % (k + 1)]);
        }
        ReorderScratch scratch;
        reorder_grains(p, order, scratch);
    }
    return Simulation(std::move(p), params);
}

double largest_force(const Particles& p) {
    double f = 0.0;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        f = std::max({f, std::abs(p.fx[i]), std::abs(p.fy[i])});
    }
    return f;
}

TEST(SlabPartition, RangesHoldTheirGrainsAlongARun) {
    const Config c = long_pipe();
    Simulation sim = make(c, 200, true);  // 30 slabs
    bool reordered = !sim.neighbors().last_order().empty();
    for (int step = 0; step < 3000; ++step) {
        sim.advance(1);
        reordered = reordered || !sim.neighbors().last_order().empty();
        const SlabPartition& sp = sim.neighbors().slabs();
        ASSERT_EQ(sp.count(), 30u);
        const std::vector<double>& xr = sim.neighbors().x_ref();
        for (std::size_t s = 0; s < sp.count(); ++s) {
            for (std::uint32_t k = sp.grain_begin[s]; k < sp.grain_begin[s + 1]; ++k) {
                ASSERT_EQ(slab_of(xr[k], sp.width_m, sp.count()), s) << "grain " << k;
                const bool front =
                    xr[k] - static_cast<double>(s) * sp.width_m < sim.neighbors().reach();
                ASSERT_EQ(front, k < sp.front_end[s]) << "grain " << k;
            }
        }
    }
    EXPECT_TRUE(reordered) << "the shuffled store should have been sorted";
    // Identities are still a permutation.
    std::vector<std::uint32_t> ids(sim.particles().id);
    std::sort(ids.begin(), ids.end());
    for (std::size_t k = 0; k < ids.size(); ++k) ASSERT_EQ(ids[k], k);
}

/// Touching grain pairs whose partner j is a front grain of the next slab (summed through
/// the cross slots).
int touching_cross_pairs(const Simulation& sim) {
    const Particles& p = sim.particles();
    const SlabPartition& sp = sim.neighbors().slabs();
    const PairList& pairs = sim.neighbors().grain_pairs();
    int n = 0;
    for (std::size_t s = 0; s + 1 < sp.count(); ++s) {
        for (std::uint32_t k = sp.pair_begin[s]; k < sp.pair_begin[s + 1]; ++k) {
            const std::uint32_t i = pairs.i[k], j = pairs.j[k];
            if (j < sp.grain_begin[s + 1] || j >= p.n_grains) continue;
            const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
            const double rsum = p.radius[i] + p.radius[j];
            n += dx * dx + dy * dy < rsum * rsum ? 1 : 0;
        }
    }
    return n;
}

TEST(SlabPartition, ForcesEqualThePlainLoop) {
    Config c = long_pipe();
    c.grains.transverse_speed_m_s = 1.0;  // a dense, colliding state sooner
    for (const std::size_t per_slab : {std::size_t{20}, std::size_t{1} << 30}) {
        Simulation sim = make(c, per_slab, true);
        sim.advance(1500);
        const bool several = sim.neighbors().slabs().count() > 1;
        if (several) {
            ASSERT_GE(touching_cross_pairs(sim), 5) << "the test needs contacts across slabs";
        }
        Particles a = sim.particles(), b = sim.particles();
        compute_forces(a, sim.neighbors(), sim.params().forces);
        compute_forces_reference(b, sim.neighbors(), sim.params().forces);
        const double scale = largest_force(b);
        ASSERT_GT(scale, 0.0);
        double worst = 0.0;
        for (std::size_t i = 0; i < a.n_grains; ++i) {
            worst = std::max({worst, std::abs(a.fx[i] - b.fx[i]), std::abs(a.fy[i] - b.fy[i]),
                              std::abs(a.torque[i] - b.torque[i]) / a.radius[i]});
        }
        std::printf(
            "%zu slab(s), %d touching cross pairs: largest force difference %.3g of the "
            "largest force\n",
            sim.neighbors().slabs().count(), touching_cross_pairs(sim), worst / scale);
        if (!several) {
            EXPECT_EQ(worst, 0.0) << "one slab is the plain loop, bit for bit";
        } else {
            EXPECT_LE(worst, 1e-14 * scale) << "several slabs: the same sums in another order";
        }
    }
}

TEST(SlabPartition, SlabCountDoesNotChangeThePhysics) {
    // One slab (never sorted) against 30 (sorted at the start and again whenever grains
    // overtake each other across a slab front): the same grains, by identity, in the same
    // state to round-off after 1,000 steps of collisions. The grains stream along the axis
    // at 1 to 3 m/s: those that cross the seam x = L move from the last slab to the first,
    // so the store is reordered during the run, motion history included.
    const Config c = long_pipe();
    Particles p = generate_particles(c);
    Random rng(3);
    for (std::size_t i = 0; i < p.n_grains; ++i) p.vx[i] = 2.0 + rng.uniform(-1.0, 1.0);
    SimulationParams params = simulation_params(c);
    params.grains_per_slab = std::size_t{1} << 30;
    Simulation one(p, params);
    params.grains_per_slab = 200;
    Simulation many(p, params);
    int reorders = 0;
    for (int step = 0; step < 1000; ++step) {
        one.advance(1);
        const std::int64_t rebuilds = many.neighbors().rebuilds();
        many.advance(1);
        reorders +=
            rebuilds != many.neighbors().rebuilds() && !many.neighbors().last_order().empty();
    }
    ASSERT_EQ(one.neighbors().slabs().count(), 1u);
    ASSERT_EQ(many.neighbors().slabs().count(), 30u);
    EXPECT_GE(reorders, 2) << "the run should reorder the store during the run";
    const ParticleTable ta = particles_to_table(one.particles(), c.pipe.length_m);
    const ParticleTable tb = particles_to_table(many.particles(), c.pipe.length_m);
    double dx = 0.0, dv = 0.0, dangle = 0.0;
    for (std::size_t k = 0; k < ta.size(); ++k) {
        ASSERT_EQ(ta[k].radius, tb[k].radius) << "row " << k << " is not the same grain";
        double d = std::abs(ta[k].x - tb[k].x);
        d = std::min(d, c.pipe.length_m - d);
        dx = std::max({dx, d, std::abs(ta[k].y - tb[k].y)});
        dv = std::max({dv, std::abs(ta[k].vx - tb[k].vx), std::abs(ta[k].vy - tb[k].vy),
                       std::abs(ta[k].omega - tb[k].omega) * ta[k].radius});
        dangle = std::max(dangle, std::abs(ta[k].angle - tb[k].angle));
    }
    std::printf(
        "1 vs 30 slabs after 1000 steps (%d reorders): |dx| <= %.3g m, |dv| <= %.3g m/s, "
        "|d angle| <= %.3g rad\n",
        reorders, dx, dv, dangle);
    EXPECT_LT(dx, 1e-10);
    EXPECT_LT(dv, 1e-7);
    EXPECT_LT(dangle, 1e-7);
    const Energies ea = compute_energies(one.particles()), eb = compute_energies(many.particles());
    EXPECT_NEAR(ea.kinetic, eb.kinetic, 1e-9 * ea.kinetic);
    EXPECT_NEAR(ea.rotational, eb.rotational, 1e-9 * ea.rotational);
}

TEST(SlabPartition, TableListsGrainsByIdentity) {
    const Config c = long_pipe();
    Simulation sim = make(c, 200, true);
    sim.advance(100);
    const ParticleTable initial = particles_to_table(sim.particles(), c.pipe.length_m);
    // The table still lists grain k as the k-th generated grain (Gaussian radii tell them
    // apart).
    const Particles p0 = generate_particles(c);
    for (std::size_t k = 0; k < p0.n_grains; ++k) ASSERT_EQ(initial[k].radius, p0.radius[k]);
    bool moved = false;
    for (std::size_t k = 0; k < sim.particles().n_grains; ++k) {
        moved = moved || sim.particles().id[k] != k;
    }
    EXPECT_TRUE(moved) << "the store should be in slab order, not identity order";
}

}  // namespace
}  // namespace granpipe
