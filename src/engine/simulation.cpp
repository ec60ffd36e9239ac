#include "engine/simulation.hpp"

#include <algorithm>

#include "integrate/gear.hpp"
#include "integrate/velocity_verlet.hpp"

namespace granpipe {

namespace {
double largest_radius(const Particles& p) {
    double r = 0.0;
    for (std::size_t k = 0; k < p.n_local(); ++k) r = std::max(r, p.radius[k]);
    return r;
}

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, double dt) {
    if (kind == IntegratorKind::VelocityVerlet) {
        return std::make_unique<VelocityVerletIntegrator>(dt);
    }
    return std::make_unique<GearIntegrator>(dt);
}
}  // namespace

Simulation::Simulation(Particles particles, const SimulationParams& params)
    : particles_(std::move(particles)),
      params_(params),
      neighbors_(params.length_m, params.skin_m, largest_radius(particles_)),
      integrator_(make_integrator(params.integrator, params.dt_s)) {
    neighbors_.setup_walls(particles_);
    reinitialise();
}

void Simulation::reinitialise() {
    neighbors_.rebuild(particles_);
    compute_forces(particles_, neighbors_, params_.forces);
    integrator_->initialise(particles_);
}

void Simulation::restore(std::int64_t step, const std::vector<double>& x_ref,
                         const std::vector<double>& y_ref, std::int64_t rebuilds) {
    step_ = step;
    neighbors_.rebuild_from_reference(particles_, x_ref, y_ref);
    neighbors_.set_rebuilds(rebuilds);
}

void Simulation::step() {
    integrator_->predict(particles_);
    neighbors_.update(particles_);
    compute_forces(particles_, neighbors_, params_.forces);
    integrator_->correct(particles_);
    ++step_;
}

}  // namespace granpipe
