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

/// The rule that picks the stepper. A system of one slab (fewer than 2 kGrainsPerSlab
/// grains, the paper's among them) stays in cache: there the plain step has nothing to
/// save. From two slabs on, the wavefront stepper finishes each slab while it is in cache
/// (its single steps: one pass over the store a step, one parallel region), and from
/// 2 kMinBlockSteps - 1 slabs per thread it runs blocks, streaming the store once per block.
bool use_wavefront(const NeighborList& lists) {
    return lists.slabs().count() > 1;
}
}  // namespace

Simulation::Simulation(Particles particles, const SimulationParams& params)
    : particles_(std::move(particles)),
      params_(params),
      neighbors_(params.length_m, params.skin_m, largest_radius(particles_)),
      integrator_(make_integrator(params.integrator, params.dt_s)),
      wavefront_(params.wavefront) {
    neighbors_.set_grains_per_slab(params.grains_per_slab);
    params_.forces.law.dt_s = params.dt_s;  // a contact's history advances by one step
    reinitialise();
}

StepParts Simulation::parts() {
    return {particles_, neighbors_, *integrator_, params_.forces, runaway_, step_};
}

void Simulation::advance(std::int64_t steps, const FunctionRef<bool()>& stop) {
    if (steps <= 0) return;
    const bool wavefront = params_.stepper == StepperChoice::ByRule
                               ? use_wavefront(neighbors_)
                               : params_.stepper == StepperChoice::Wavefront;
    if (wavefront) {
        wavefront_.advance(parts(), steps, stop);
        return;
    }
    time_part(probe_, &StepProbe::single_s, [&] { plain_.advance(parts(), steps, stop); });
    wavefront_.forget();  // what it knew of the next positions is behind the store now
}

void Simulation::attach_probe(StepProbe* probe) {
    probe_ = probe;
    wavefront_.attach_probe(probe);
    neighbors_.time_rebuilds(probe ? &probe->rebuild_s : nullptr);
}

void Simulation::edit(const FunctionRef<void(Particles&)>& change) {
    change(particles_);
    wavefront_.forget();
    runaway_.seen = false;
}

void Simulation::reinitialise(const FunctionRef<void(Particles&)>& edit) {
    if (edit) edit(particles_);
    wavefront_.forget();
    runaway_.seen = false;
    neighbors_.setup_walls(particles_);  // walls may have been edited too
    neighbors_.rebuild(particles_);
    particles_.prefer_huge_pages();                 // the store now holds its ghosts too
    neighbors_.contact_history().hold_next = true;  // initial forces: read it, do not advance
    compute_forces(particles_, neighbors_, params_.forces);
    integrator_->initialise(particles_);
}

void Simulation::restore(const FunctionRef<void(Particles&)>& put_back, std::int64_t step,
                         const std::vector<double>& x_ref, const std::vector<double>& y_ref,
                         std::int64_t rebuilds) {
    put_back(particles_);
    wavefront_.forget();
    runaway_.seen = false;
    step_ = step;
    neighbors_.setup_walls(particles_);
    neighbors_.rebuild_from_reference(particles_, x_ref, y_ref);
    neighbors_.set_rebuilds(rebuilds);
}

}  // namespace granpipe
