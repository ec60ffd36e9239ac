// The two halves of a time step around the force evaluation. Both integrators of
// docs/model.md ("Integration") fit this shape: predict, compute forces, correct.
//
// An integrator may also offer the fused form (Gear does): the corrector of step n and
// the predictor of step n + 1 in one pass over the motion history, the prediction going
// to a separate StagedMotion so that the store still holds the corrected state of step n
// for observers. engine/simulation.cpp swaps the staged arrays in at the next step.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "state/particles.hpp"

namespace granpipe {

/// Predicted positions and velocities of every particle (x, y, vx, vy, omega), sized and
/// indexed like the same arrays of Particles. Only the owned-grain range is written by the
/// integrator; walls and ghosts are kept by the caller.
struct StagedMotion {
    std::vector<double> x, y, vx, vy, omega;
    std::array<std::vector<double>*, 5> arrays() { return {&x, &y, &vx, &vy, &omega}; }
};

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

    /// True when the fused form below is implemented.
    virtual bool stages_prediction() const { return false; }
    /// The positions and velocities predict(p) would give, written to `out` (owned grains
    /// only); p is left as it is.
    virtual void predict_staged(const Particles& /*p*/, StagedMotion& /*out*/) const {}
    /// For the owned grains [b, e), on the calling thread: p holds the predicted positions
    /// and velocities (as predict would leave them, the history as correct left it) and
    /// the forces; `history` holds the velocities of the last corrected state. Finishes
    /// the step in p (exactly the bits of predict then correct) and writes the next
    /// step's prediction to `history`. The step calls it slab by slab, as each slab's
    /// forces become final (engine/simulation.cpp).
    virtual void correct_and_predict_range(Particles& /*p*/, StagedMotion& /*history*/,
                                           std::size_t /*b*/, std::size_t /*e*/) const {}
};

}  // namespace granpipe
