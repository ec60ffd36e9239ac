// The neighbour search (cells, Verlet skin, periodic ghosts) against the O(N^2)
// minimum-image oracle of support/brute_force_contacts.hpp: the touching pairs the
// lists see, mapped to owners, are exactly the oracle's, each once, at construction and
// along a run. Forces are invariant under a translation of everything along the axis.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/random.hpp"
#include "engine/simulation.hpp"
#include "geometry/rough_wall.hpp"
#include "neighbor/cell_grid.hpp"
#include "neighbor/pair_list.hpp"
#include "support/brute_force_contacts.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {
namespace {

constexpr double kR = 0.01, kLength = 1.0, kWidth = 0.05;

enum class Radii { Mono, Poly };

/// Dense random packing in a rough periodic pipe: grains accepted when every overlap
/// (minimum image, with grains and wall grains) stays below max_overlap.
Particles dense_pipe(std::uint64_t rng_seed, Radii radii, double max_overlap, int target = 120) {
    Random rng(rng_seed);
    const std::vector<double> wall_x = rough_wall_positions(kLength, 0.75 * kR, 1.3 * kR, rng);
    std::vector<WallSpec> walls;
    for (double x : wall_x) walls.push_back({.x = x, .y = 0.0});
    for (double x : wall_x) walls.push_back({.x = x, .y = kWidth});
    // Seeds straddling the seam x = 0 = L, overlapping by max_overlap / 2: two grain pairs
    // and a grain near x = L touching the upper wall grain at x = 0. They pass the same
    // acceptance test as the random grains.
    const double ov = 0.5 * max_overlap, sep = 2.0 * kR - ov;
    const double dy_wall = std::sqrt(std::pow(kR + kR / 3.0 - ov, 2) - std::pow(0.3 * kR, 2));
    const std::vector<GrainSpec> seeds{
        {.x = 0.3 * kR, .y = 0.015, .vx = 0.1, .radius = kR},
        {.x = kLength + 0.3 * kR - sep, .y = 0.015, .vx = 0.1, .radius = kR},
        {.x = kLength - 0.5 * kR, .y = 0.034, .vx = -0.1, .radius = kR},
        {.x = sep * std::cos(0.05) - 0.5 * kR,
         .y = 0.034 + sep * std::sin(0.05),
         .vy = -0.1,
         .radius = kR},
        {.x = kLength - 0.3 * kR, .y = kWidth - dy_wall, .radius = kR},
    };
    std::vector<GrainSpec> grains;
    for (int attempt = 0; attempt < 200000 && static_cast<int>(grains.size()) < target; ++attempt) {
        const bool seed = attempt < static_cast<int>(seeds.size());
        double r = radii == Radii::Mono ? kR : rng.uniform(0.7, 1.3) * kR;
        // Every few grains straddle the seam on purpose.
        const double x = attempt % 7 == 0
                             ? rng.uniform(-1.5, 1.5) * kR + (rng.uniform() < 0.5 ? 0.0 : kLength)
                             : rng.uniform(0.0, kLength);
        double xw = x - kLength * std::floor(x / kLength);
        double y = rng.uniform(kR / 3.0, kWidth - kR / 3.0);
        if (seed) {
            r = seeds[attempt].radius;
            xw = seeds[attempt].x;
            y = seeds[attempt].y;
        }
        bool ok = true;
        for (const GrainSpec& g : grains) {
            const double dx = minimum_image(xw - g.x, kLength), dy = y - g.y;
            ok = ok && std::hypot(dx, dy) > r + g.radius - max_overlap;
        }
        for (const WallSpec& w : walls) {
            const double dx = minimum_image(xw - w.x, kLength), dy = y - w.y;
            ok = ok && std::hypot(dx, dy) > r + w.radius - max_overlap;
        }
        if (!ok) continue;
        if (seed) {
            grains.push_back(seeds[attempt]);
            continue;
        }
        grains.push_back({.x = xw,
                          .y = y,
                          .vx = rng.uniform(-0.2, 0.2),
                          .vy = rng.uniform(-0.2, 0.2),
                          .omega = rng.uniform(-20, 20),
                          .radius = r});
    }
    return make_particles(grains, walls);
}

SimulationParams pipe_params(double gravity) {
    SimulationParams s = bare_params(1e-5, kLength, 0.2 * kR);
    s.forces.gravity_x = gravity;
    return s;
}

struct Comparison {
    int pairs = 0, seam_pairs = 0, wall_pairs = 0;
};

/// Compares the lists with the oracle; returns counts for the caller's sanity checks.
Comparison compare(const Simulation& sim, const char* where, bool* ok = nullptr) {
    const Particles& p = sim.particles();
    const std::vector<ContactKey> oracle = brute_force_contacts(p, kLength);
    const std::map<ContactKey, int> listed = listed_contacts(p, sim.neighbors());
    Comparison c;
    for (const ContactKey& k : oracle) {
        const auto it = listed.find(k);
        if (ok && (it == listed.end() || it->second != 1)) *ok = false;
        EXPECT_TRUE(it != listed.end())
            << where << ": missed pair wall=" << k.wall << " " << k.a << "-" << k.b;
        if (it == listed.end() && std::getenv("GRANPIPE_DEBUG_NEIGHBOURS")) {
            const std::size_t a = index_of(p, k.a);
            const std::size_t b = k.wall ? p.n_grains + k.b : index_of(p, k.b);
            const auto& xr = sim.neighbors().x_ref();
            const auto& yr = sim.neighbors().y_ref();
            std::printf("va %.3f %.3f vb %.3f %.3f rebuilds %lld\n", p.vx[a], p.vy[a], p.vx[b],
                        p.vy[b], static_cast<long long>(sim.neighbors().rebuilds()));
            std::printf(
                "a: x %.6f y %.6f r %.6f ref %.6f %.6f | b: x %.6f y %.6f r %.6f ref %.6f %.6f | "
                "reach %.6f skin %.6f\n",
                p.x[a], p.y[a], p.radius[a], xr[a], yr[a], p.x[b], p.y[b], p.radius[b],
                b < p.n_grains ? xr[b] : 0.0, b < p.n_grains ? yr[b] : 0.0, sim.neighbors().reach(),
                sim.neighbors().skin());
            for (std::size_t g = p.grain_ghost_begin(); g < p.n_total(); ++g) {
                if (p.ghost_owner[g] == a || p.ghost_owner[g] == b)
                    std::printf("ghost of %u at %.6f\n", p.ghost_owner[g], p.x[g]);
            }
        }
        if (it != listed.end()) {
            EXPECT_EQ(it->second, 1) << where << ": pair listed more than once";
        }
        ++c.pairs;
        c.wall_pairs += k.wall ? 1 : 0;
        const std::size_t a = index_of(p, k.a);
        const std::size_t b = k.wall ? p.n_grains + k.b : index_of(p, k.b);
        c.seam_pairs += std::fabs(p.x[a] - p.x[b]) > 0.5 * kLength ? 1 : 0;
    }
    if (ok && listed.size() != oracle.size()) *ok = false;
    EXPECT_EQ(listed.size(), oracle.size())
        << where << ": lists hold touching pairs the oracle has not";
    return c;
}

TEST(NeighborOracle, ListsMatchBruteForceAtConstruction) {
    for (Radii radii : {Radii::Mono, Radii::Poly}) {
        for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
            Simulation sim(dense_pipe(seed, radii, 0.2 * kR), pipe_params(0.0));
            const Comparison c = compare(sim, "construction");
            std::printf(
                "[neighbours %s seed %lu] grains %zu touching pairs %d (wall %d, across seam %d)\n",
                radii == Radii::Mono ? "mono" : "poly", static_cast<unsigned long>(seed),
                sim.particles().n_grains, c.pairs, c.wall_pairs, c.seam_pairs);
            EXPECT_GT(c.pairs, 50);
            EXPECT_GT(c.wall_pairs, 5);
            EXPECT_GT(c.seam_pairs, 0);
        }
    }
}

TEST(NeighborOracle, ListsMatchBruteForceAlongARun) {
    for (Radii radii : {Radii::Mono, Radii::Poly}) {
        Simulation sim(dense_pipe(9, radii, 0.01 * kR, 100), pipe_params(9.81 * 20));
        Comparison total;
        for (int n = 0; n < 3000; ++n) {
            sim.advance(1);
            if (n % 2 != 0) continue;
            bool ok = true;
            const Comparison c = compare(sim, "run", &ok);
            total.pairs += c.pairs;
            total.seam_pairs += c.seam_pairs;
            total.wall_pairs += c.wall_pairs;
            double v_max = 0.0;
            for (std::size_t i = 0; i < sim.particles().n_grains; ++i) {
                v_max = std::max(v_max, std::hypot(sim.particles().vx[i], sim.particles().vy[i]));
            }
            EXPECT_LT(v_max, 10.0) << "the test run itself must stay sane";
            if (!ok || v_max > 10.0) break;
        }
        std::printf(
            "[neighbours run %s] rebuilds %lld, pair observations %d (wall %d, across seam %d)\n",
            radii == Radii::Mono ? "mono" : "poly",
            static_cast<long long>(sim.neighbors().rebuilds()), total.pairs, total.wall_pairs,
            total.seam_pairs);
        EXPECT_GT(sim.neighbors().rebuilds(), 10);
        EXPECT_GT(total.seam_pairs, 10);
        EXPECT_GT(total.wall_pairs, 100);
    }
}

TEST(NeighborOracle, ListsMatchBruteForceWithGrainsPastTheSeam) {
    // Several slabs (20 grains each): a grain that crosses x = L stays in the last slab,
    // unwrapped, while it overhangs by less than the allowance; once one is past it, all of
    // them are wrapped at once (neighbor/neighbor_list.hpp). The lists must stay the
    // oracle's, the overhang within the allowance at every rebuild.
    SimulationParams params = pipe_params(9.81 * 40);
    params.grains_per_slab = 20;
    Simulation sim(dense_pipe(9, Radii::Poly, 0.01 * kR, 100), params);
    const NeighborList& lists = sim.neighbors();
    ASSERT_GE(lists.slabs().count(), 4u);
    ASSERT_GT(lists.seam_overhang(), lists.reach());
    const Particles& p = sim.particles();
    std::vector<std::int64_t> image_of(p.n_grains, 0);  // by id
    double deepest = 0.0;
    int batch_wraps = 0;
    std::int64_t rebuilds = lists.rebuilds();
    for (int n = 0; n < 4000; ++n) {
        sim.advance(1);
        if (lists.rebuilds() != rebuilds) {
            rebuilds = lists.rebuilds();
            double beyond = 0.0;
            int wrapped = 0;
            for (std::size_t i = 0; i < p.n_grains; ++i) {
                beyond = std::max(beyond, lists.x_ref()[i] - kLength);
                wrapped += p.image[i] > image_of[p.id[i]] ? 1 : 0;
                image_of[p.id[i]] = p.image[i];
            }
            EXPECT_LT(beyond, lists.seam_overhang()) << "step " << n;
            deepest = std::max(deepest, beyond);
            batch_wraps += wrapped >= 2 ? 1 : 0;
        }
        if (n % 2 != 0) continue;
        bool ok = true;
        compare(sim, "run past the seam", &ok);
        if (!ok) break;
    }
    std::printf(
        "[neighbours past the seam] rebuilds %lld, deepest overhang %.4f m of %.4f m, "
        "%d rebuilds wrapping several grains at once\n",
        static_cast<long long>(lists.rebuilds()), deepest, lists.seam_overhang(), batch_wraps);
    EXPECT_GT(deepest, lists.reach()) << "grains should have stayed well past the seam";
    EXPECT_GE(batch_wraps, 1) << "the overhanging grains should have been wrapped together";
}

TEST(NeighborOracle, ForcesAreInvariantUnderAxialShift) {
    for (Radii radii : {Radii::Mono, Radii::Poly}) {
        const Particles base = dense_pipe(5, radii, 0.2 * kR);
        const Simulation ref(base, pipe_params(9.81));
        const Particles& q = ref.particles();
        double f_max = 0.0, t_max = 0.0;
        for (std::size_t i = 0; i < q.n_grains; ++i) {
            f_max = std::max(f_max, std::hypot(q.fx[i], q.fy[i]));
            t_max = std::max(t_max, std::fabs(q.torque[i]));
        }
        for (double shift : {0.37 * kLength, 0.999 * kLength, 3.3 * kR, -2.0 * kR}) {
            Particles moved = base;
            for (std::size_t k = 0; k < moved.n_local(); ++k) {
                const double x = moved.x[k] + shift;
                moved.x[k] = x - kLength * std::floor(x / kLength);
            }
            const Simulation sim(std::move(moved), pipe_params(9.81));
            const Particles& p = sim.particles();
            double worst = 0.0;
            for (std::size_t i = 0; i < q.n_grains; ++i) {
                const std::size_t j = index_of(p, q.id[i]);
                worst = std::max({worst, std::fabs(p.fx[j] - q.fx[i]) / f_max,
                                  std::fabs(p.fy[j] - q.fy[i]) / f_max,
                                  std::fabs(p.torque[j] - q.torque[i]) / t_max});
            }
            std::printf("[shift %s %.4f m] worst relative force difference %.2e\n",
                        radii == Radii::Mono ? "mono" : "poly", shift, worst);
            EXPECT_LT(worst, 1e-9) << "shift " << shift;
        }
    }
}

TEST(CellGrid, CellOfAPointIsItsFlooredColumnClampedToTheGrid) {
    // Oracle: floor, then clamp. Points are drawn inside, around and far outside the
    // grid, and on the cell edges themselves.
    CellGrid grid;
    const std::vector<double> none;
    grid.build(none, none, 0, -0.25, 3.75, 0.0, 0.05, 0.5);  // 8 x 1 cells, 0.5 wide
    ASSERT_EQ(grid.nx(), 8);
    ASSERT_EQ(grid.ny(), 1);
    auto oracle = [&](double x) {
        const double c = std::floor((x + 0.25) / 0.5);
        return static_cast<int>(std::clamp(c, 0.0, 7.0));
    };
    Random rng(17);
    int mismatches = 0;
    for (int k = 0; k < 100000; ++k) {
        const double x = rng.uniform(-5.0, 9.0);
        mismatches += grid.cell_x(x) != oracle(x) ? 1 : 0;
    }
    for (int edge = -3; edge <= 11; ++edge) {
        const double x = -0.25 + 0.5 * edge;
        for (const double v : {std::nextafter(x, -1e9), x, std::nextafter(x, 1e9)}) {
            mismatches += grid.cell_x(v) != oracle(v) ? 1 : 0;
        }
    }
    EXPECT_EQ(mismatches, 0);
    EXPECT_EQ(grid.cell_x(-1e300), 0);
    EXPECT_EQ(grid.cell_x(1e300), 7);
    EXPECT_EQ(grid.cell_x(std::nan("")), 0);
    EXPECT_EQ(grid.cell_y(0.049), 0);
}

TEST(CellGrid, NeighbourhoodRunsHoldExactlyTheMembersOfTheNineCells) {
    // Oracle: every point's cell from cell_x and cell_y; the runs of a cell's
    // neighbourhood must hold exactly the points within one column and one row of it,
    // each once. Grids one, two, three and seven
    // rows high: the single-run case (rows span the height) and the three-run case.
    for (const double height : {0.05, 0.09, 0.12, 0.30}) {
        Random rng(29);
        const std::size_t n = 600;
        std::vector<double> x(n), y(n);
        for (std::size_t k = 0; k < n; ++k) {
            x[k] = rng.uniform(-0.1, 1.1);  // some outside, clamped to the border cells
            y[k] = rng.uniform(0.0, height);
        }
        CellGrid grid;
        grid.build(x, y, n, 0.0, 1.0, 0.0, height, 0.04);
        int wrong = 0;
        for (int cx = 0; cx < grid.nx(); ++cx) {
            for (int cy = 0; cy < grid.ny(); ++cy) {
                std::vector<std::uint32_t> expected, got;
                for (std::size_t k = 0; k < n; ++k) {
                    if (std::abs(grid.cell_x(x[k]) - cx) <= 1 &&
                        std::abs(grid.cell_y(y[k]) - cy) <= 1) {
                        expected.push_back(static_cast<std::uint32_t>(k));
                    }
                }
                CellGrid::Slots runs[3];
                const int n_runs = grid.neighbourhood(cx, cy, runs);
                for (int q = 0; q < n_runs; ++q) {
                    for (std::uint32_t s = runs[q].begin; s < runs[q].end; ++s) {
                        got.push_back(grid.members()[s]);
                    }
                }
                std::sort(got.begin(), got.end());
                wrong += got != expected;
            }
        }
        EXPECT_EQ(wrong, 0) << "height " << height << ", " << grid.ny() << " rows";
    }
}

}  // namespace
}  // namespace granpipe::test

namespace granpipe {
namespace {

TEST(PairList, GrowsWithHeadroomAndKeepsItsEntries) {
    PairList list;
    list.resize_with_headroom(800);
    for (std::uint32_t k = 0; k < 800; ++k) list.i[k] = list.j[k] = k;
    EXPECT_EQ(list.size(), 800u);
    EXPECT_GE(list.i.capacity(), 900u) << "an eighth more than asked";
    EXPECT_GE(list.j.capacity(), 900u);
    // The next rebuilds wander around that count: no reallocation while within it.
    const std::uint32_t* at = list.i.data();
    list.resize_with_headroom(780);
    list.resize_with_headroom(890);
    EXPECT_EQ(list.i.data(), at);
    EXPECT_EQ(list.size(), 890u);
    for (std::uint32_t k = 0; k < 780; ++k) ASSERT_EQ(list.i[k], k);
    list.resize_with_headroom(2000);  // outgrown: a new high, with headroom again
    EXPECT_GE(list.i.capacity(), 2250u);
    EXPECT_EQ(list.j.size(), 2000u);
}

}  // namespace
}  // namespace granpipe
