// The two halves of a time step around the force evaluation. Both integrators of
// docs/model.md ("Integration") fit this shape: predict, compute forces, correct.
#pragma once

#include "state/particles.hpp"

namespace granpipe {

class Integrator {
public:
    virtual ~Integrator() = default;
    /// Moves owned grains to the time t + dt at which forces will be evaluated.
    virtual void predict(Particles& p) const = 0;
    /// Uses the forces in p.fx, p.fy, p.torque to finish the step.
    virtual void correct(Particles& p) const = 0;
    /// Prepares the motion history from the initial forces (called once at the start).
    virtual void initialise(Particles& p) const = 0;
    virtual const char* name() const = 0;
};

}  // namespace granpipe
