// Checkpoints: what is written is read back bit for bit, with the run's id and energy
// reference; what no run writes is refused (InputError), a directory in the file's
// place is the environment's doing (EnvironmentError).
#include "run/checkpoint.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "setup/system_builder.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

Checkpoint small_checkpoint() {
    Config c;
    c.grains.count = 50;
    c.pipe.length_m = 1.2;
    Simulation sim = make_simulation(c);
    sim.advance(200);
    return capture_checkpoint(sim, "[scenario]\n", "0123456789abcdef0123456789abcdef",
                              {1.5e-3, 0.25});
}

TEST(Checkpoint, ReadsBackWhatWasWritten) {
    const test::ScratchDir dir;
    const Checkpoint c = small_checkpoint();
    write_checkpoint(dir.path() / "checkpoint.bin", c);
    const Checkpoint r = read_checkpoint(dir.path() / "checkpoint.bin");
    EXPECT_EQ(r.step, 200);
    EXPECT_EQ(r.run_id, c.run_id);
    EXPECT_EQ(r.reference.energy_J, 1.5e-3);
    EXPECT_EQ(r.reference.mass_moment_kg_m, 0.25);
    EXPECT_EQ(r.config_toml, c.config_toml);
    EXPECT_EQ(r.particles.x, c.particles.x);
    EXPECT_EQ(r.particles.x5, c.particles.x5);
    EXPECT_EQ(r.particles.id, c.particles.id);
    EXPECT_EQ(r.x_ref, c.x_ref);
}

TEST(Checkpoint, RefusesValuesNoRunWrites) {
    const test::ScratchDir dir;
    const auto path = dir.path() / "checkpoint.bin";
    auto refused = [&](const std::function<void(Checkpoint&)>& edit) {
        Checkpoint c = small_checkpoint();
        edit(c);
        write_checkpoint(path, c);  // a valid checksum over invalid contents
        return test::input_error([&] { read_checkpoint(path); });
    };
    EXPECT_NE(refused([](Checkpoint& c) {
                  c.particles.omega[3] = std::nan("");
              }).find("omega of particle 3 is nan"),
              std::string::npos);
    EXPECT_NE(
        refused([](Checkpoint& c) { c.particles.mass[2] = -1.0; }).find("mass of particle 2 is -1"),
        std::string::npos);
    EXPECT_NE(refused([](Checkpoint& c) { c.particles.id[0] = c.particles.id[1]; }).find("ids"),
              std::string::npos);
    EXPECT_NE(refused([](Checkpoint& c) { c.x_ref[0] = INFINITY; }).find("reference position"),
              std::string::npos);
    EXPECT_NE(refused([](Checkpoint& c) { c.run_id.clear(); }).find("no run id"),
              std::string::npos);
    EXPECT_NE(refused([](Checkpoint& c) {
                  c.reference.energy_J = std::nan("");
              }).find("energy reference"),
              std::string::npos);
}

TEST(Checkpoint, ADirectoryInItsPlaceIsAnEnvironmentError) {
    const test::ScratchDir dir;
    std::filesystem::create_directory(dir.path() / "checkpoint.bin");
    EXPECT_THROW(read_checkpoint(dir.path() / "checkpoint.bin"), EnvironmentError);
    EXPECT_THROW(write_checkpoint(dir.path() / "checkpoint.bin", small_checkpoint()),
                 EnvironmentError);
}

}  // namespace
}  // namespace granpipe
