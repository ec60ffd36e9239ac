// The two halves of a time step around the force evaluation. Both integrators of
// docs/model.md ("Integration") fit this shape: predict, compute forces, correct.
//
// Each half also comes for a range of grains, so that the step can run them slab by slab
// around the force sum (engine/simulation.cpp): a slab is predicted just before its
// forces are summed and corrected just after, while it is in cache, with its history
// updated in place; inside a run of steps the corrector of one step and the predictor of
// the next are one pass. The whole-store forms are the same arithmetic over [0, n_grains).
#pragma once

#include <cstddef>

#include "state/particles.hpp"

namespace granpipe {

class Integrator {
  public:
    virtual ~Integrator() = default;
    /// Moves the owned grains [b, e) to the time t + dt at which forces will be evaluated,
    /// on the calling thread.
    virtual void predict_range(Particles& p, std::size_t b, std::size_t e) const = 0;
    /// Uses the forces in p.fx, p.fy, p.torque to finish the step of the grains [b, e), on
    /// the calling thread, and writes the positions predict_range would give them next
    /// to next_x[i - b], next_y[i - b] (bit for bit: the lists' staleness test reads them
    /// before the next step predicts).
    virtual void correct_range(Particles& p, std::size_t b, std::size_t e, double* next_x,
                               double* next_y) const = 0;
    /// correct_range and then predict_range of the grains [b, e), in one pass: the bits of
    /// the two, the corrected state of this step never stored.
    virtual void correct_and_predict_range(Particles& p, std::size_t b, std::size_t e) const = 0;
    /// Prepares the motion history from the initial forces (called once at the start).
    virtual void initialise(Particles& p) const = 0;
    virtual const char* name() const = 0;

    /// predict_range over every owned grain (in parallel for large systems).
    void predict(Particles& p) const;
    /// correct_range over every owned grain, the next positions dropped.
    void correct(Particles& p) const;
};

}  // namespace granpipe
