// Scenario TOML text -> load_config_string -> validate and warnings; a scenario that
// validates must reload from its own to_toml() unchanged (config.toml records what ran).
#include "fuzz_support.hpp"
#include "scenario/config_loader.hpp"
#include "scenario/config_validate.hpp"
#include "scenario/config_writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace granpipe;
    return fuzz::expect_only_input_errors([&] {
        const Config config = load_config_string(fuzz::as_text(data, size), "fuzz.toml");
        validate(config, FileChecks::Check, fuzz::fuzz_memory());
        collect_warnings(config);
        const Config reloaded = load_config_string(to_toml(config), "fuzz.toml (rewritten)");
        fuzz::require(reloaded == config, "load_config_string(to_toml(c)) == c");
    });
}
