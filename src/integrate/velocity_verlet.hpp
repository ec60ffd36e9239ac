// Velocity Verlet (kick-drift-kick), the integrator of most peer codes. Forces are
// evaluated at the new positions with the half-step velocities (as LAMMPS does), so
// velocity-dependent damping is first order in dt; documented in docs/conventions.md.
#pragma once

#include "integrate/integrator.hpp"

namespace granpipe {

class VelocityVerletIntegrator final : public Integrator {
  public:
    explicit VelocityVerletIntegrator(double dt_s) : dt_(dt_s) {}
    void predict_range(Particles& p, std::size_t b, std::size_t e) const override;
    void correct_range(Particles& p, std::size_t b, std::size_t e) const override;
    void correct_and_predict_range(Particles& p, std::size_t b, std::size_t e) const override;
    void forecast_range(const Particles& p, std::size_t b, std::size_t e, double* next_x,
                        double* next_y) const override;
    void initialise(Particles& p) const override;
    const char* name() const override { return "verlet"; }

  private:
    double dt_;
};

}  // namespace granpipe
