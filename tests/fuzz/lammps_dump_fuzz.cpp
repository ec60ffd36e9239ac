// LAMMPS text dump (dump custom) -> parse_lammps_dump, every frame.
#include <sstream>

#include "fuzz_support.hpp"
#include "io/lammps_dump.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace granpipe;
    return fuzz::expect_only_input_errors([&] {
        std::istringstream in{std::string(fuzz::as_text(data, size))};
        parse_lammps_dump(in, "fuzz.dump");
    });
}
