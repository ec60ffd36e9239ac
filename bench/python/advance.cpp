// The C++ half of bench/python/overhead.py: the paper's system built as `granpipe run`
// builds it (and as granpipe.Simulation does), then one Simulation::advance(N) timed, with
// no outputs. Prints the wall and CPU seconds of that call, then the final x of every
// particle in the order of final.csv (shortest round-trip text), so the script can check
// that Python stepped the same bits.
//   granpipe_advance_bench STEPS
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "io/number_text.hpp"
#include "scenario/builtin_scenarios.hpp"
#include "scenario/config_validate.hpp"
#include "setup/system_builder.hpp"

int main(int argc, char** argv) {
    using namespace granpipe;
    const long long steps = argc > 1 ? std::atoll(argv[1]) : 200000;
    Config config = resolve_scenario("poschel1992");
    validate(config);
    BuiltSystem built = build_run_system(config);
    config = built.config;
    Simulation sim = make_simulation(std::move(built));
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    sim.advance(steps);
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%.9f %.9f\n", seconds, cpu);
    std::string xs;
    for (const ParticleRecord& r : particles_to_table(sim.particles(), sim.params().length_m)) {
        if (!xs.empty()) xs += ',';
        xs += format_double(r.x);
    }
    std::printf("%s\n", xs.c_str());
    return 0;
}
