// `--set` assignments, one a line, applied in order to the default scenario -> validate
// and warnings; a scenario that validates must reload from its own to_toml() unchanged.
#include "fuzz_support.hpp"
#include "scenario/config_loader.hpp"
#include "scenario/config_validate.hpp"
#include "scenario/config_writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace granpipe;
    return fuzz::expect_only_input_errors([&] {
        Config config;
        std::string_view rest = fuzz::as_text(data, size);
        while (!rest.empty()) {
            const std::size_t end = rest.find('\n');
            apply_override(config, rest.substr(0, end));
            rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + 1);
        }
        validate(config, FileChecks::Check, fuzz::fuzz_memory());
        collect_warnings(config);
        const Config reloaded = load_config_string(to_toml(config), "--set (rewritten)");
        fuzz::require(reloaded == config, "load_config_string(to_toml(c)) == c");
    });
}
