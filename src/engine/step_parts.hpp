// The pieces a step is made of, shared by both steppers (engine/plain_stepper.hpp,
// engine/wavefront_stepper.hpp): the particle store, its neighbour lists, the integrator,
// the force field and the step count. Simulation owns them all.
#pragma once

#include <cstdint>

#include "engine/force_field.hpp"
#include "integrate/integrator.hpp"
#include "neighbor/neighbor_list.hpp"
#include "state/particles.hpp"

namespace granpipe {

struct StepParts {
    Particles& particles;
    NeighborList& neighbors;
    const Integrator& integrator;
    const ForceFieldParams& forces;
    /// Steps done, counted by the steppers as each step ends (a stop predicate asked
    /// inside a call sees it).
    std::int64_t& step;
};

}  // namespace granpipe
