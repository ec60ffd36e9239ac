// The plain step, the method of the paper:
//   integrator.predict(p)                 the Taylor series of the motion history
//   update_neighbors(parts)               rebuild the lists if they are stale, else
//                                         refresh the ghosts
//   compute_forces(p, neighbors, forces)  gravity and contacts at the predicted state
//   integrator.correct(p)                 the corrector from the new accelerations
// Within a call, step k's corrector and step k + 1's predictor are one pass over the
// store (Integrator::correct_and_predict: the bits of the two), so that a call of n steps
// gives the bits of n calls of one step, in which the four lines run as written
// (tests/physics/step_sweep_test). Between calls the store holds the corrected state.
//
// The production path of small systems (engine/simulation.cpp has the rule) and the
// oracle of the wavefront stepper, which gives its bits.
#pragma once

#include <cstdint>

#include "core/function_ref.hpp"
#include "engine/step_parts.hpp"

namespace granpipe {

class PlainStepper {
  public:
    /// Runs up to `steps` (>= 1) steps and returns how many ran: stop, when given, is asked
    /// before each step but a call's only one, and once it answers true that step is the
    /// call's last. A step whose positions ran away (RunawayWatch) is the call's last too.
    std::int64_t advance(const StepParts& parts, std::int64_t steps,
                         const FunctionRef<bool()>& stop);
};

}  // namespace granpipe
