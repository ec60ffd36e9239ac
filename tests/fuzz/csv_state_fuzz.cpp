// State CSV text -> parse_state_file -> a run's checks and Simulation (state_support.hpp).
// A table that reads must also read back from its own write_state_csv() text to the same
// bits (final.csv and snapshots are read again).
#include <bit>
#include <cmath>
#include <sstream>

#include "fuzz_support.hpp"
#include "io/csv_state.hpp"
#include "state_support.hpp"

namespace {

bool same_number(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ||
           (std::isnan(a) && std::isnan(b));
}

bool same_written_fields(const granpipe::ParticleRecord& a, const granpipe::ParticleRecord& b) {
    return same_number(a.x, b.x) && same_number(a.y, b.y) && same_number(a.radius, b.radius) &&
           same_number(a.vx, b.vx) && same_number(a.vy, b.vy) && same_number(a.omega, b.omega) &&
           same_number(a.angle, b.angle) && a.fixed == b.fixed;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace granpipe;
    return fuzz::expect_only_input_errors([&] {
        std::istringstream in{std::string(fuzz::as_text(data, size))};
        const ParticleFile file = parse_state_file(in, "fuzz.csv");
        std::stringstream text;
        write_state_csv(text, file.particles, /*with_angle=*/true);
        const ParticleTable again = parse_state_csv(text, "fuzz.csv (rewritten)");
        fuzz::require(again.size() == file.particles.size(), "the rewritten CSV has every row");
        for (std::size_t i = 0; i < again.size(); ++i)
            fuzz::require(same_written_fields(again[i], file.particles[i]),
                          "the rewritten CSV reads back to the same bits");
        fuzz::run_from_state(file);
    });
}
