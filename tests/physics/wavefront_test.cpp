// The wavefront schedule (engine/wavefront.hpp) against its own definition: every task of
// every level runs exactly once, after the tasks it depends on, and the tiles of a phase,
// which run in parallel, never touch what another tile of the phase writes. The oracle is
// the dependency list of the slab sum written out here from engine/force_field.hpp.
#include "engine/wavefront.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace granpipe {
namespace {

struct Event {
    SlabTask task;
    std::size_t slab, level;
};

/// Index of a task in a table of (kind, slab, level).
std::size_t key(SlabTask task, std::size_t slab, std::size_t level, std::size_t slabs) {
    return (level * slabs + slab) * 2 + (task == SlabTask::Finish ? 1 : 0);
}

/// What a task reads and writes, as named pieces of the store: the state (positions and
/// history) of a slab, its force sums, its cross slots, the ghosts' state and sums.
struct Access {
    std::set<std::string> reads, writes;
};

Access access_of(const Event& e, std::size_t slabs) {
    const std::string s = std::to_string(e.slab);
    Access a;
    if (e.task == SlabTask::Contacts) {
        a.reads.insert("state" + s);
        a.writes.insert("force" + s);
        if (e.slab + 1 < slabs) {
            const std::string next = std::to_string(e.slab + 1);
            a.reads.insert("state" + next);  // its front grains
            a.writes.insert("cross" + next);
        } else {
            a.reads.insert("ghost_state");
            a.writes.insert("ghost_force");
        }
    } else {
        a.reads.insert(e.slab == 0 ? "ghost_force" : "cross" + s);
        a.writes.insert("force" + s);
        a.writes.insert("state" + s);
        if (e.slab == 0) a.writes.insert("ghost_state");  // the ghosts follow slab 0
    }
    return a;
}

std::vector<Event> run_tile(std::size_t slabs, const std::vector<std::size_t>& shares,
                            std::size_t levels, WavefrontPhase phase, std::size_t k) {
    std::vector<Event> out;
    run_wavefront_tile(slabs, shares, levels, phase, k,
                       [&](SlabTask t, std::size_t s, std::size_t l) {
                           out.push_back({t, s, l});
                       });
    return out;
}

/// Checks one schedule; returns the number of tasks.
std::size_t check(std::size_t slabs, const std::vector<std::size_t>& shares, std::size_t levels) {
    const std::string name = std::to_string(slabs) + " slabs, " + std::to_string(shares.size()) +
                             " shares, " + std::to_string(levels) + " levels";
    // 1. The serial order (phase by phase, tile by tile) keeps every dependency.
    std::vector<int> done(2 * slabs * levels, 0);
    std::size_t tasks = 0;
    for (WavefrontPhase phase : {WavefrontPhase::Shrinking, WavefrontPhase::Growing}) {
        std::vector<std::vector<Event>> tiles;
        for (std::size_t k = 0; k < shares.size(); ++k) {
            tiles.push_back(run_tile(slabs, shares, levels, phase, k));
        }
        // 2. Tiles of one phase are independent: nothing one writes is touched by another.
        for (std::size_t a = 0; a < tiles.size(); ++a) {
            std::set<std::string> writes, touches;
            for (const Event& e : tiles[a]) {
                const Access x = access_of(e, slabs);
                writes.insert(x.writes.begin(), x.writes.end());
            }
            for (std::size_t b = 0; b < tiles.size(); ++b) {
                if (b == a) continue;
                for (const Event& e : tiles[b]) {
                    const Access x = access_of(e, slabs);
                    for (const std::string& r : x.reads) {
                        EXPECT_EQ(writes.count(r), 0U)
                            << name << ": tiles " << a << " and " << b << " share " << r;
                    }
                    for (const std::string& w : x.writes) {
                        EXPECT_EQ(writes.count(w), 0U)
                            << name << ": tiles " << a << " and " << b << " both write " << w;
                    }
                }
            }
        }
        // Within a phase the tiles may run in any interleaving, so a task may only depend
        // on tasks of earlier phases or of its own tile, earlier in it.
        std::vector<int> before_phase = done;
        for (const std::vector<Event>& tile : tiles) {
            std::vector<int> seen = before_phase;
            for (const Event& e : tile) {
                const std::size_t s = e.slab, t = e.level;
                auto ready = [&](SlabTask task, std::size_t slab, std::size_t level) {
                    return seen[key(task, slab, level, slabs)] == 1;
                };
                if (e.task == SlabTask::Contacts) {
                    if (t > 0) {
                        EXPECT_TRUE(ready(SlabTask::Finish, s, t - 1)) << name;
                        EXPECT_TRUE(ready(SlabTask::Finish, (s + 1) % slabs, t - 1))
                            << name << ": C(" << s << ") at level " << t;
                    }
                    // Not after this level's finish of the slabs it reads.
                    EXPECT_FALSE(ready(SlabTask::Finish, s, t)) << name;
                    EXPECT_FALSE(ready(SlabTask::Finish, (s + 1) % slabs, t)) << name;
                } else {
                    EXPECT_TRUE(ready(SlabTask::Contacts, s, t)) << name;
                    EXPECT_TRUE(ready(SlabTask::Contacts, (s + slabs - 1) % slabs, t))
                        << name << ": F(" << s << ") at level " << t;
                }
                int& d = seen[key(e.task, s, t, slabs)];
                EXPECT_EQ(d, 0) << name << ": a task ran twice";
                d = 1;
                int& g = done[key(e.task, s, t, slabs)];
                EXPECT_EQ(g, 0) << name << ": a task ran in two tiles";
                g = 1;
                ++tasks;
            }
        }
    }
    // 3. Every task of every level ran.
    for (int d : done) EXPECT_EQ(d, 1) << name << ": a task never ran";
    return tasks;
}

TEST(Wavefront, KeepsEveryDependencyAndTilesOfAPhaseAreIndependent) {
    std::size_t checked = 0;
    // One share, and several of equal and unequal widths, up to the most levels allowed.
    const std::vector<std::pair<std::size_t, std::vector<std::size_t>>> cases = {
        {1, {0}},     {3, {0}},      {7, {0}},          {30, {0}},           {10, {0, 5}},
        {11, {0, 4}}, {30, {0, 15}}, {31, {0, 11, 22}}, {40, {0, 9, 19, 31}}};
    for (const auto& [slabs, shares] : cases) {
        const std::size_t most = max_wavefront_levels(slabs, shares);
        ASSERT_GE(most, 1U);
        for (std::size_t levels = 1; levels <= most; ++levels) {
            EXPECT_EQ(check(slabs, shares, levels), 2 * slabs * levels);
            ++checked;
        }
    }
    std::printf("%zu schedules checked\n", checked);
}

TEST(Wavefront, LevelsAreBoundedByTheNarrowestShare) {
    EXPECT_EQ(max_wavefront_levels(30, std::vector<std::size_t>{0}), 15U);
    EXPECT_EQ(max_wavefront_levels(31, std::vector<std::size_t>{0}), 16U);
    EXPECT_EQ(max_wavefront_levels(30, std::vector<std::size_t>{0, 25}), 3U);  // 5 wide
    EXPECT_EQ(max_wavefront_levels(30, std::vector<std::size_t>{0, 0}), 0U);   // empty share
    EXPECT_THROW(sweep_wavefront(30, std::vector<std::size_t>{0, 25}, 4, false,
                                 [](SlabTask, std::size_t, std::size_t) {}),
                 std::logic_error);
}

TEST(Wavefront, SweepRunsTheTilesPhaseByPhase) {
    // The serial sweep is the tiles in order: the same tasks in the same order.
    const std::vector<std::size_t> shares = {0, 10, 20};
    std::vector<Event> expected, got;
    for (WavefrontPhase phase : {WavefrontPhase::Shrinking, WavefrontPhase::Growing}) {
        for (std::size_t k = 0; k < shares.size(); ++k) {
            const std::vector<Event> tile = run_tile(30, shares, 5, phase, k);
            expected.insert(expected.end(), tile.begin(), tile.end());
        }
    }
    sweep_wavefront(30, shares, 5, false, [&](SlabTask t, std::size_t s, std::size_t l) {
        got.push_back({t, s, l});
    });
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
        EXPECT_EQ(got[k].task, expected[k].task);
        EXPECT_EQ(got[k].slab, expected[k].slab);
        EXPECT_EQ(got[k].level, expected[k].level);
    }
}

}  // namespace
}  // namespace granpipe
