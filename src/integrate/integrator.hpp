// The two halves of a time step around the force evaluation. Both integrators of
// docs/model.md ("Integration") fit this shape: predict, compute forces, correct.
//
// Each half works on a range of owned grains [b, e) on the calling thread (the whole-store
// forms below split the grains among the threads). Two more forms let a stepper save
// passes over memory without changing a bit: correct_and_predict_range is this step's
// corrector and the next step's predictor in one pass, and forecast_range gives the
// positions the predictor would give, storing nothing. Which stepper uses which, and why
// the bits stay those of predict-forces-correct: engine/plain_stepper.hpp and
// engine/wavefront_stepper.hpp.
#pragma once

#include <cstddef>

#include "state/particles.hpp"

namespace granpipe {

class Integrator {
  public:
    virtual ~Integrator() = default;
    /// Moves the grains [b, e) to the time t + dt at which forces will be evaluated.
    virtual void predict_range(Particles& p, std::size_t b, std::size_t e) const = 0;
    /// Uses the forces in p.fx, p.fy, p.torque to finish the step of the grains [b, e).
    virtual void correct_range(Particles& p, std::size_t b, std::size_t e) const = 0;
    /// correct_range and then predict_range of the grains [b, e), in one pass: the bits of
    /// the two, the corrected state never stored.
    virtual void correct_and_predict_range(Particles& p, std::size_t b, std::size_t e) const = 0;
    /// The positions predict_range would give the grains [b, e), bit for bit, into
    /// next_x[i - b], next_y[i - b]; the store is not changed.
    virtual void forecast_range(const Particles& p, std::size_t b, std::size_t e, double* next_x,
                                double* next_y) const = 0;
    /// Prepares the motion history from the initial forces (called once at the start).
    virtual void initialise(Particles& p) const = 0;
    virtual const char* name() const = 0;

    /// The range forms over every owned grain (in parallel for large systems).
    void predict(Particles& p) const;
    void correct(Particles& p) const;
    void correct_and_predict(Particles& p) const;
};

}  // namespace granpipe
