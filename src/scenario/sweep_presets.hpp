// The built-in sweeps of `granpipe sweep --preset NAME` (docs/sweeps.md, "Presets"): a
// grid over the paper's scenario (or the one given), as --vary arguments, with a number
// of seeds.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace granpipe {

struct SweepPreset {
    std::string name;
    std::string description;
    std::vector<std::string> vary;  ///< as --vary takes them
    std::size_t seeds = 1;
};

/// filling (grains.count 100 to 600: the fundamental diagram) and friction (contact.mu 0
/// to 1).
const std::vector<SweepPreset>& sweep_presets();

/// The preset of that name; InputError naming the presets otherwise.
const SweepPreset& sweep_preset(std::string_view name);

}  // namespace granpipe
