// Where a Config puts the generated state before anything is drawn: the channel its
// grains are packed into and the most wall grains its rough wall can have. Validation
// (scenario/config_validate.hpp) checks a count against them; the builder
// (setup/system_builder.hpp) places the grains in them.
#pragma once

#include <cstdint>

#include "geometry/grain_placement.hpp"
#include "scenario/config.hpp"

namespace granpipe {

/// The channel the generated grains are packed into (geometry/grain_placement.hpp):
/// between the wall grains' inner surfaces (rough), or the wall lines.
Channel initial_channel(const Config& config);

/// Most wall grains the scenario's rough wall can have (both rows; 0 for other walls).
std::uint64_t expected_wall_grains(const Config& config);

}  // namespace granpipe
