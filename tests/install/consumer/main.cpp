// Builds the paper's system (the built-in scenario poschel1992) through granpipe's
// installed libraries, advances it STEPS steps (default 1000) and prints the step and the
// energies, which tests/install/check_install.py compares with the golden run of the
// default scenario (tests/perf/golden/default_energies.csv).
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "engine/simulation.hpp"
#include "observe/energies.hpp"
#include "scenario/builtin_scenarios.hpp"
#include "scenario/config_validate.hpp"
#include "setup/system_builder.hpp"

int main(int argc, char** argv) {
    try {
        const long steps = argc > 1 ? std::atol(argv[1]) : 1000;
        const granpipe::Config config = granpipe::resolve_scenario("poschel1992");
        granpipe::validate(config);
        granpipe::Simulation sim = granpipe::make_simulation(config);
        sim.advance(steps);
        const granpipe::Energies e = granpipe::compute_energies(sim.particles());
        std::printf("grains %zu\nstep %lld\nkinetic_J %.17g\nrotational_J %.17g\n",
                    sim.particles().n_grains, static_cast<long long>(sim.step_count()), e.kinetic,
                    e.rotational);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "consumer: %s\n", e.what());
        return 1;
    }
}
