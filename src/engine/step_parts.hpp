// The pieces a step is made of, shared by both steppers (engine/plain_stepper.hpp,
// engine/wavefront_stepper.hpp): the particle store, its neighbour lists, the integrator,
// the force field, the step count and the runaway watch. Simulation owns them all.
#pragma once

#include <cstdint>

#include "engine/force_field.hpp"
#include "integrate/integrator.hpp"
#include "neighbor/displacement_bounds.hpp"
#include "neighbor/neighbor_list.hpp"
#include "state/particles.hpp"

namespace granpipe {

/// Watches for a grain running away (a blow-up): a step's positions more than a limit from
/// where they were at the last list rebuild. Such a step rebuilds no lists (grains
/// kilometres away would all fall into the border cells) and is its call's last.
struct RunawayWatch {
    double limit_d2 = 0.0;  ///< the limit squared (m^2); 0: off
    bool seen = false;      ///< the positions last looked at ran away

    /// Looks at the displacements `moved` of a step's positions; true when they ran away.
    bool sees(const DisplacementBounds& moved) {
        seen = limit_d2 > 0.0 && moved.any && moved.max_d2 > limit_d2;
        return seen;
    }
};

struct StepParts {
    Particles& particles;
    NeighborList& neighbors;
    const Integrator& integrator;
    const ForceFieldParams& forces;
    RunawayWatch& runaway;
    /// Steps done, counted by the steppers as each step ends (a stop predicate asked
    /// inside a call sees it).
    std::int64_t& step;
};

}  // namespace granpipe
