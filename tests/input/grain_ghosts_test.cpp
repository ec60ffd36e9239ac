// The grain ghosts of a state with a NaN position: the ghosts are counted and
// made by the same rule, so a NaN grain has no ghost and nothing is written past the
// ghost slots (the count by `x < reach` and the fill by `x >= reach` used to disagree
// on a NaN, which corrupted the heap).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "neighbor/neighbor_list.hpp"
#include "setup/system_builder.hpp"

namespace granpipe {
namespace {

TEST(GrainGhosts, ANaNPositionGetsNoGhostAndTheOthersKeepTheirs) {
    for (const std::size_t spoiled : {std::size_t{0}, std::size_t{3}, std::size_t{401}}) {
        const double bad = std::numeric_limits<double>::quiet_NaN();
        Config c;
        Particles p = generate_particles(c);
        // Spare capacity, so that a write one past the ghosts lands in owned memory and the
        // assertions below, not the allocator, report it.
        p.for_each_particle_array([](std::vector<double>& a) { a.reserve(a.size() + 4096); });
        p.ghost_owner.reserve(p.ghost_owner.size() + 4096);
        p.x[spoiled] = bad;
        p.x[spoiled == 0 ? 1 : 0] = 0.5 * c.grains.radius_m;  // one grain surely has a ghost
        NeighborList lists(c.pipe.length_m, c.integration.skin_rel * c.grains.radius_m,
                           c.grains.radius_m);
        lists.setup_walls(p);
        lists.rebuild(p);

        std::size_t expected = 0;
        for (std::size_t i = 0; i < p.n_grains; ++i) {
            expected += p.x[i] < 2.0 * c.grains.radius_m + lists.skin() ? 1 : 0;
        }
        ASSERT_GT(expected, 0u);
        EXPECT_EQ(p.n_grain_ghosts, expected) << "NaN at grain " << spoiled;
        for (std::size_t g = p.grain_ghost_begin(); g < p.n_total(); ++g) {
            const std::size_t o = p.ghost_owner[g];
            ASSERT_LT(o, p.n_grains);
            EXPECT_TRUE(std::isfinite(p.x[o])) << "ghost " << g << " of grain " << o;
            EXPECT_EQ(p.x[g], p.x[o] + c.pipe.length_m);
        }
        EXPECT_EQ(p.x.size(), p.n_total());
    }
}

}  // namespace
}  // namespace granpipe
