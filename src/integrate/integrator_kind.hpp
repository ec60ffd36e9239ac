// Which integrator advances the grains (docs/model.md, "Integration"): named here, below
// the engine, so that the engine and the Config (scenario/config.hpp) share one enum.
#pragma once

namespace granpipe {

enum class IntegratorKind { Gear, VelocityVerlet };

}  // namespace granpipe
