// Where a contact's history lives (docs/model.md, "Contact history"): aligned with the pair
// lists, identified by the grains' ids, carried through list rebuilds, grain reorders and
// seam crossings (ghost images), put back when a wavefront block falls back, the same for
// any thread count; and absent for the paper's law.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "core/random.hpp"
#include "setup/system_builder.hpp"
#include "perf/state_hash.hpp"
#include "support/particle_factory.hpp"

namespace granpipe {
namespace {

/// The Cundall-Strack spring with rolling resistance: every history slot in use.
void use_spring_law(Config& c) {
    c.contact.tangential_model = TangentialModel::SpringCoulomb;
    c.contact.rolling_model = RollingModel::SpringCoulomb;
    c.contact.k_roll = 50.0;
    c.contact.gamma_roll_per_s = 100.0;
    c.contact.mu_roll = 0.05;
}

/// The paper's pipe with faster transverse motion: collisions from the start.
Config busy_pipe() {
    Config c;
    c.grains.transverse_speed_m_s = 0.3;
    c.grains.distribution = RadiusDistribution::Gaussian;
    use_spring_law(c);
    return c;
}

TEST(ContactHistory, ThePapersLawKeepsNone) {
    Config c = busy_pipe();
    c.contact = ContactConfig{};
    Simulation sim = make_simulation(c);
    sim.advance(300);
    const ContactHistory& h = sim.neighbors().contact_history();
    EXPECT_FALSE(h.kept);
    EXPECT_EQ(h.grain_pairs.capacity(), 0U);
    EXPECT_EQ(h.wall_pairs.capacity(), 0U);
    EXPECT_EQ(h.flat_walls.capacity(), 0U);
    const SavedContacts saved = sim.neighbors().saved_contacts(sim.particles());
    EXPECT_TRUE(saved.grain_pairs.empty() && saved.wall_pairs.empty() && saved.flat_walls.empty());
}

// --- the carry through a rebuild, checked against keys computed here -------------------

using PairKey = std::tuple<std::uint32_t, std::uint32_t>;

std::uint32_t owner_id(const Particles& p, std::uint32_t k) {
    return p.id[k < p.n_local() ? k : p.ghost_owner[k]];
}
std::uint32_t wall_of(const Particles& p, std::uint32_t w) {
    return static_cast<std::uint32_t>((w < p.n_local() ? w : p.ghost_owner[w]) - p.n_grains);
}

/// A history made up from the ids: s from the unordered pair, psi signed by orientation.
ContactMemory made_up(std::uint32_t a, std::uint32_t b) {
    const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
    const double psi = 1e-9 * (1.0 + lo) + 1e-12 * hi;
    return {1e-7 * (1.0 + hi) + 1e-10 * lo, a < b ? psi : -psi};
}

/// The lists' histories as made_up() gives them, and the wall pairs' by key.
std::map<PairKey, ContactMemory> fill_made_up(const Particles& p, const NeighborList& lists) {
    ContactHistory& h = lists.contact_history();
    std::map<PairKey, ContactMemory> walls;
    for (std::size_t k = 0; k < lists.grain_pairs().size(); ++k) {
        h.grain_pairs[k] =
            made_up(owner_id(p, lists.grain_pairs().i[k]), owner_id(p, lists.grain_pairs().j[k]));
    }
    for (std::size_t k = 0; k < lists.wall_pairs().size(); ++k) {
        const PairKey key{owner_id(p, lists.wall_pairs().i[k]),
                          wall_of(p, lists.wall_pairs().j[k])};
        h.wall_pairs[k] = made_up(std::get<0>(key) + 7, std::get<1>(key));
        walls[key] = h.wall_pairs[k];
    }
    return walls;
}

/// Moves every grain by dx and rebuilds; then every grain pair (the same pairs: a common
/// shift keeps them) must hold made_up() of its ids, every wall pair what it held under
/// its key before, or zero.
void shift_and_check(Particles& p, NeighborList& lists, double dx, bool expect_walls_carried) {
    const std::map<PairKey, ContactMemory> walls = fill_made_up(p, lists);
    std::map<PairKey, bool> lower_first;  // orientation of each grain pair before
    for (std::size_t k = 0; k < lists.grain_pairs().size(); ++k) {
        const std::uint32_t a = owner_id(p, lists.grain_pairs().i[k]);
        const std::uint32_t b = owner_id(p, lists.grain_pairs().j[k]);
        lower_first[{std::min(a, b), std::max(a, b)}] = a < b;
    }
    const std::size_t grain_pairs_before = lists.grain_pairs().size();
    for (std::size_t i = 0; i < p.n_grains; ++i) p.x[i] += dx;
    lists.rebuild(p);
    ASSERT_FALSE(lists.last_order().empty()) << "the rebuild must reorder the grains";
    ASSERT_EQ(lists.grain_pairs().size(), grain_pairs_before);
    const ContactHistory& h = lists.contact_history();
    int across_seam = 0, reversed = 0;
    for (std::size_t k = 0; k < lists.grain_pairs().size(); ++k) {
        const std::uint32_t i = lists.grain_pairs().i[k], j = lists.grain_pairs().j[k];
        const std::uint32_t a = owner_id(p, i), b = owner_id(p, j);
        across_seam += j >= p.n_local() ? 1 : 0;
        reversed += lower_first.at({std::min(a, b), std::max(a, b)}) != (a < b) ? 1 : 0;
        ASSERT_EQ(h.grain_pairs[k], made_up(a, b)) << "pair " << k;
    }
    int kept = 0, fresh = 0;
    for (std::size_t k = 0; k < lists.wall_pairs().size(); ++k) {
        const PairKey key{owner_id(p, lists.wall_pairs().i[k]),
                          wall_of(p, lists.wall_pairs().j[k])};
        const auto it = walls.find(key);
        ASSERT_EQ(h.wall_pairs[k], it == walls.end() ? ContactMemory{} : it->second);
        (it == walls.end() ? fresh : kept)++;
    }
    std::printf(
        "[carry dx=%.3f] %zu grain pairs (%d across the seam, %d reversed), wall pairs: "
        "%d carried, %d new\n",
        dx, lists.grain_pairs().size(), across_seam, reversed, kept, fresh);
    EXPECT_GT(fresh, 0);
    EXPECT_GT(reversed, 0) << "some pairs must be seen the other way round";
    if (expect_walls_carried) {
        EXPECT_GT(kept, 0);
    }
}

TEST(ContactHistory, FollowsEachContactThroughRebuildReorderAndSeam) {
    Config c = busy_pipe();
    Particles p = generate_particles(c);
    // Ids in random order along the pipe (generated grains are in x order, and a stable
    // slab sort would keep them so): a grain entering the next slab then jumps over
    // others in the store, and pairs are seen the other way round.
    std::vector<std::uint32_t> shuffle(p.n_grains);
    for (std::uint32_t k = 0; k < shuffle.size(); ++k) shuffle[k] = k;
    Random rng(9);
    for (std::size_t k = shuffle.size() - 1; k > 0; --k) {
        std::swap(shuffle[k], shuffle[static_cast<std::size_t>(rng.uniform(0.0, 1.0) * (k + 1))]);
    }
    ReorderScratch scratch;
    reorder_grains(p, shuffle, scratch);
    SimulationParams params = simulation_params(c);
    double r_max = 0.0;
    for (std::size_t k = 0; k < p.n_local(); ++k) r_max = std::max(r_max, p.radius[k]);
    NeighborList lists(params.length_m, params.skin_m, r_max);
    lists.set_grains_per_slab(16);  // 37 slabs: a shift moves grains between slabs
    lists.setup_walls(p);
    lists.rebuild(p);
    lists.contact_history().keep(lists.grain_pairs().size(), lists.wall_pairs().size(), p.n_grains);
    // A small shift: grains change slabs, most wall contacts stay.
    shift_and_check(p, lists, 0.005, true);
    // A large one: the grains past the seam are wrapped, contacts across it change sides.
    shift_and_check(p, lists, 0.3, false);
}

TEST(ContactHistory, APairSeenTheOtherWayRoundKeepsSAndReversesPsi) {
    // The store order of two grains flips (a reorder): the pair (0, 1) is now (id 1, id 0).
    Particles p = test::make_particles({{.x = 0.1, .y = 0.02}, {.x = 0.12, .y = 0.02}});
    PairList pairs, walls;
    pairs.i = {0};
    pairs.j = {1};
    ContactHistory h;
    h.keep(1, 0, 2);
    h.grain_pairs[0] = {3e-7, 5e-8};
    SavedContacts saved;
    save_pair_contacts(p, pairs, walls, h, saved);
    ASSERT_EQ(saved.grain_pairs.size(), 1U);
    std::swap(p.id[0], p.id[1]);
    ContactCarry scratch;
    restore_pair_contacts(p, pairs, walls, saved, h, scratch);
    EXPECT_EQ(h.grain_pairs[0], (ContactMemory{3e-7, -5e-8}));
    // Seen the first way again: as saved.
    std::swap(p.id[0], p.id[1]);
    restore_pair_contacts(p, pairs, walls, saved, h, scratch);
    EXPECT_EQ(h.grain_pairs[0], (ContactMemory{3e-7, 5e-8}));
}

// --- the physics does not see the rebuilds ---------------------------------------------

TEST(ContactHistory, ARebuildEveryStepChangesNothingButRoundOff) {
    // With a skin of 0.002 R the lists are rebuilt nearly every step; with 0.2 R every
    // few dozen. Springs carried through each rebuild give the same run to round-off;
    // springs forgotten at a rebuild would not (measured: 1e-5 m apart).
    Config c = busy_pipe();
    c.grains.count = 300;
    auto run = [&](double skin_rel) {
        Config k = c;
        k.integration.skin_rel = skin_rel;
        Simulation sim = make_simulation(k);
        sim.advance(3000);
        return sim;
    };
    const Simulation often = run(0.002), rarely = run(0.2);
    const Particles &a = often.particles(), &b = rarely.particles();
    double worst = 0.0;
    for (std::size_t i = 0; i < a.n_grains; ++i) {
        const std::size_t j = std::find(b.id.begin(), b.id.end(), a.id[i]) - b.id.begin();
        const double dx = (a.x[i] + static_cast<double>(a.image[i]) * c.pipe.length_m) -
                          (b.x[j] + static_cast<double>(b.image[j]) * c.pipe.length_m);
        worst = std::max({worst, std::fabs(dx), std::fabs(a.y[i] - b.y[j]),
                          std::fabs(a.omega[i] - b.omega[j]) * c.grains.radius_m});
    }
    std::printf("[rebuilds] %lld vs %lld rebuilds in 3000 steps: largest difference %.2e m\n",
                static_cast<long long>(often.neighbors().rebuilds()),
                static_cast<long long>(rarely.neighbors().rebuilds()), worst);
    EXPECT_GT(often.neighbors().rebuilds(), 500);
    EXPECT_LT(rarely.neighbors().rebuilds(), 50);
    EXPECT_LT(worst, 1e-10);
    EXPECT_FALSE(often.neighbors().saved_contacts(often.particles()).grain_pairs.empty());
}

TEST(ContactHistory, ReinitialisingKeepsItWithoutAdvancing) {
    // H1: the forces a reinitialised system starts from read the history, they do not
    // advance it (one more step does).
    Config c = busy_pipe();
    c.grains.count = 300;
    Simulation sim = make_simulation(c);
    sim.advance(3000);
    const SavedContacts before = sim.neighbors().saved_contacts(sim.particles());
    ASSERT_FALSE(before.grain_pairs.empty());
    sim.reinitialise();
    EXPECT_TRUE(sim.neighbors().saved_contacts(sim.particles()) == before);
    sim.advance(1);
    EXPECT_FALSE(sim.neighbors().saved_contacts(sim.particles()) == before);
}

// --- wavefront blocks, their fallbacks, and threads -------------------------------------

/// 4,200 grains streaming along a pipe 7 times the paper's, 30 slabs: wavefront blocks on
/// any thread count, the parallel force sum on two.
Config streaming_pipe() {
    Config c;
    c.grains.count = 4200;
    c.pipe.length_m = 6.66 * 7;
    c.grains.distribution = RadiusDistribution::Gaussian;
    c.grains.transverse_speed_m_s = 0.5;
    use_spring_law(c);
    return c;
}

struct Outcome {
    std::uint64_t hash;
    SavedContacts contacts;
    SweepStats stats;
};

Outcome stream(int threads, std::size_t block_steps,
               StepperChoice stepper = StepperChoice::ByRule) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    const Config c = streaming_pipe();
    Particles p = generate_particles(c);
    Random rng(5);
    for (std::size_t i = 0; i < p.n_grains; ++i) p.vx[i] = 2.0 + rng.uniform(-2.0, 2.0);
    SimulationParams params = simulation_params(c);
    params.grains_per_slab = 140;
    params.stepper = stepper;
    params.wavefront.block_steps = block_steps;
    params.wavefront.forecast_blocks = false;  // blocks regardless of the lists: fallbacks
    params.wavefront.balance_shares = false;
    Simulation sim(std::move(p), params);
    sim.advance(600);
    omp_set_num_threads(saved);
    return {test::state_hash(sim.particles()), sim.neighbors().saved_contacts(sim.particles()),
            sim.sweep_stats()};
}

TEST(ContactHistory, WavefrontFallbacksAndThreadsKeepTheBits) {
    const Outcome plain = stream(1, 1, StepperChoice::Plain);
    const Outcome blocks = stream(1, 16);
    const Outcome parallel = stream(2, 16);
    std::printf(
        "[wavefront] blocks %lld, fallbacks %lld (%lld steps rerun); %zu contacts with "
        "history\n",
        static_cast<long long>(blocks.stats.blocks),
        static_cast<long long>(blocks.stats.rolled_back),
        static_cast<long long>(blocks.stats.rerun_steps), plain.contacts.grain_pairs.size());
    EXPECT_EQ(plain.stats.blocks, 0);
    EXPECT_GT(blocks.stats.blocks, 10);
    EXPECT_GT(blocks.stats.rolled_back, 2);
    EXPECT_GT(plain.contacts.grain_pairs.size(), 100U);
    EXPECT_EQ(blocks.hash, plain.hash);
    EXPECT_TRUE(blocks.contacts == plain.contacts);
    EXPECT_EQ(parallel.hash, plain.hash);
    EXPECT_TRUE(parallel.contacts == plain.contacts);
}

}  // namespace
}  // namespace granpipe
