// LAMMPS data file text (atom_style sphere) -> parse_lammps_data.
#include <sstream>

#include "fuzz_support.hpp"
#include "io/lammps_data.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace granpipe;
    return fuzz::expect_only_input_errors([&] {
        std::istringstream in{std::string(fuzz::as_text(data, size))};
        parse_lammps_data(in, "fuzz.data");
    });
}
