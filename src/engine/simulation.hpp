// The step loop. A Simulation owns the particle store, the neighbour lists and the
// integrator, and advances them one step at a time:
//   predict -> update neighbours (and ghosts) -> compute forces -> correct.
// Observation, output and scheduling live outside (engine/run_driver.hpp).
#pragma once

#include <cstdint>
#include <memory>

#include "engine/force_field.hpp"
#include "integrate/integrator.hpp"
#include "neighbor/neighbor_list.hpp"
#include "scenario/config.hpp"
#include "state/particles.hpp"

namespace granpipe {

struct SimulationParams {
    double dt_s = 1e-5;
    double length_m = 6.66;    ///< periodic length L
    double skin_m = 0.002;     ///< Verlet skin
    IntegratorKind integrator = IntegratorKind::Gear;
    ForceFieldParams forces;
};

class Simulation {
public:
    /// Takes the particles (grains and walls, no ghosts), builds lists, evaluates the
    /// initial forces and primes the integrator.
    Simulation(Particles particles, const SimulationParams& params);

    void step();
    void run(std::int64_t steps) {
        for (std::int64_t s = 0; s < steps; ++s) step();
    }

    std::int64_t step_count() const { return step_; }
    double time_s() const { return static_cast<double>(step_) * params_.dt_s; }
    const Particles& particles() const { return particles_; }
    const NeighborList& neighbors() const { return neighbors_; }
    const SimulationParams& params() const { return params_; }

    /// Restart support: put back a saved state (same particle count) at a saved step,
    /// with the neighbour lists rebuilt from the saved reference positions.
    Particles& mutable_particles() { return particles_; }
    void restore(std::int64_t step, const std::vector<double>& x_ref,
                 const std::vector<double>& y_ref, std::int64_t rebuilds);
    /// After editing positions or velocities by hand (tests, twin runs): rebuild lists
    /// and re-evaluate forces; the motion history restarts from the new forces.
    void reinitialise();

private:
    Particles particles_;
    SimulationParams params_;
    NeighborList neighbors_;
    std::unique_ptr<Integrator> integrator_;
    std::int64_t step_ = 0;
};

}  // namespace granpipe
