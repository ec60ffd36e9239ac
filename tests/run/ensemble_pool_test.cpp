// Pooling the seeds of an ensemble: a seed that lacks an observable (its section is not
// available, or the value is not finite) is left out of the summary and written as null,
// and the comparison of two ensembles is the same from memory as from their files.
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "run/ensemble.hpp"
#include "run/result_file.hpp"

namespace granpipe {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A seed's analysis with its plugs' velocities (m/s) and merges.
AnalysisReport seed(std::uint64_t s, double plug_m_s, double com_m_s, std::size_t merges) {
    AnalysisReport a;
    a.run.seed = s;
    a.run.scenario = "poschel1992";
    PlugsSection p;
    p.velocity.plug_m_s = plug_m_s;
    p.velocity.com_m_s = com_m_s;
    p.events.merges = merges;
    a.plugs = p;
    return a;
}

EnsembleResult from_file(const EnsembleResult& e) {
    return result_from_json<EnsembleResult>(nlohmann::json::parse(nlohmann::json(e).dump()),
                                            "ensemble.json");
}

TEST(PoolAnalyses, ASeedWithoutAFiniteValueIsLeftOutOfTheSummary) {
    const EnsembleResult e =
        pool_analyses({seed(1, kNaN, 1.46, 0), seed(2, 0.99, 1.47, 2)}, AnalysisOptions{});
    const ObservableSummary& plug = e.summary.observables.at("plug_velocity_m_s");
    EXPECT_EQ(plug.n, 1u);  // not n = 2 with a mean of NaN
    EXPECT_EQ(plug.mean, 0.99);
    EXPECT_FALSE(e.per_seed.at("plug_velocity_m_s")[0].value.has_value());
    EXPECT_EQ(e.summary.observables.at("com_velocity_m_s").n, 2u);
    EXPECT_EQ(e.summary.observables.at("peak_step").n, 0u);  // no transition in either
    EXPECT_TRUE(e.per_seed.at("merges")[1].integral);
    EXPECT_EQ(e.seeds, (std::vector<std::uint64_t>{1, 2}));
    EXPECT_FALSE(e.pooled.time_spectrum.available());
}

TEST(CompareEnsembles, GivesTheSameFromMemoryAsFromTheFiles) {
    const EnsembleResult a =
        pool_analyses({seed(1, kNaN, 1.46, 0), seed(2, 0.99, 1.47, 2), seed(3, 1.2, 1.45, 1)}, {});
    const EnsembleResult b =
        pool_analyses({seed(4, 0.5, 1.40, 0), seed(5, 0.6, 1.41, 3), seed(6, 0.7, 1.42, 1)}, {});
    const nlohmann::json in_memory = compare_ensembles(a, b);
    EXPECT_EQ(in_memory.dump(1),
              nlohmann::json(compare_ensembles(from_file(a), from_file(b))).dump(1));
    EXPECT_TRUE(in_memory["tests"].contains("plug_velocity_m_s"));  // on the two finite values
    EXPECT_FALSE(in_memory["tests"]["plug_velocity_m_s"]["p_value"].is_null());
}

}  // namespace
}  // namespace granpipe
