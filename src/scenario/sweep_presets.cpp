#include "scenario/sweep_presets.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace granpipe {

const std::vector<SweepPreset>& sweep_presets() {
    static const std::vector<SweepPreset> presets{
        // The issue asks for 100 to 900 grains; the generated initial packing fits at most
        // 661 into the paper's pipe (scenario/initial_layout.hpp), so the grid ends at the
        // paper's 600.
        {"filling",
         "grain count 100 to 600 in the paper's pipe, 4 seeds each: the fundamental diagram "
         "(mass flux against mean area fraction)",
         {"grains.count=100:600:6"},
         4},
        {"friction",
         "Coulomb friction mu from 0 to 1 in steps of 0.1, 4 seeds each",
         {"contact.mu=0:1:11"},
         4},
    };
    return presets;
}

const SweepPreset& sweep_preset(std::string_view name) {
    std::string names;
    for (const SweepPreset& p : sweep_presets()) {
        if (p.name == name) return p;
        names += (names.empty() ? "" : ", ") + p.name;
    }
    throw InputError(fmt::format("--preset {}: no such preset (the presets: {})", name, names));
}

}  // namespace granpipe
