// LAMMPS text dump (dump custom) -> parse_lammps_dump (every frame) and
// parse_lammps_dump_state (the last frame) -> a run's checks and Simulation
// (state_support.hpp).
#include <sstream>

#include "fuzz_support.hpp"
#include "io/lammps_dump.hpp"
#include "state_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace granpipe;
    const std::string text(fuzz::as_text(data, size));
    fuzz::expect_only_input_errors([&] {
        std::istringstream in(text);
        parse_lammps_dump(in, "fuzz.dump");
    });
    return fuzz::expect_only_input_errors([&] {
        std::istringstream in(text);
        fuzz::run_from_state(parse_lammps_dump_state(in, "fuzz.dump"));
    });
}
