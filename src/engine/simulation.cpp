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
    neighbors_.set_grains_per_slab(params.grains_per_slab);
    reinitialise();
}

void Simulation::reinitialise() {
    moves_known_ = false;
    neighbors_.setup_walls(particles_);  // walls may have been edited too
    neighbors_.rebuild(particles_);
    compute_forces(particles_, neighbors_, params_.forces);
    wall_forces_zero_ = true;
    integrator_->initialise(particles_);
}

void Simulation::restore(std::int64_t step, const std::vector<double>& x_ref,
                         const std::vector<double>& y_ref, std::int64_t rebuilds) {
    moves_known_ = false;
    step_ = step;
    neighbors_.rebuild_from_reference(particles_, x_ref, y_ref);
    neighbors_.set_rebuilds(rebuilds);
}

namespace {
/// The next positions the corrector forecasts for one slab, on the thread that corrects
/// it; the capacity is kept from step to step.
struct Forecast {
    std::vector<double> x, y;
};
Forecast& forecast_scratch() {
    thread_local Forecast f;
    return f;
}
}  // namespace

void Simulation::advance(std::int64_t steps, const FunctionRef<bool()>& stop) {
    for (std::int64_t k = 0; k < steps; ++k) {
        const bool last = k + 1 == steps || (stop && stop());
        step_once(last);
        if (last) return;
    }
}

void Simulation::step_once(bool last) {
    Particles& p = particles_;
    const Integrator& integrator = *integrator_;
    // After the force sum each slab is finished in place as soon as its forces are final
    // (while it is in cache): inside a run of steps corrected and predicted in one pass,
    // at the end of the run corrected only, the next positions forecast instead. Either
    // way the displacements of its next positions are bounded for the next step's lists.
    auto correct_and_predict = [&](std::size_t s, std::size_t b, std::size_t e) {
        integrator.correct_and_predict_range(p, b, e);
        slab_moves_[s] =
            neighbors_.displacement_since_rebuild(p.x.data() + b, p.y.data() + b, b, e);
    };
    auto correct = [&](std::size_t s, std::size_t b, std::size_t e) {
        Forecast& next = forecast_scratch();
        next.x.resize(e - b);
        next.y.resize(e - b);
        integrator.correct_range(p, b, e, next.x.data(), next.y.data());
        slab_moves_[s] = neighbors_.displacement_since_rebuild(next.x.data(), next.y.data(), b, e);
    };
    const SlabHook finish = last ? SlabHook(correct) : SlabHook(correct_and_predict);
    // Each slab predicted just ahead of the first contacts that read it; the ghosts follow
    // slab 0, which owns them.
    auto predict = [&](std::size_t s, std::size_t b, std::size_t e) {
        integrator.predict_range(p, b, e);
        if (s == 0) neighbors_.refresh_ghosts(p);
    };
    SlabHook before;
    if (predicted_) {
        // The last step predicted this one; moves_ bounds its positions.
        neighbors_.update(p, &moves_);
    } else if (moves_known_ && !neighbors_.stale(p, moves_)) {
        before = predict;  // the lists hold for the forecast positions
    } else {
        // A rebuild, or an unknown state: every grain is predicted before the lists are
        // rebuilt at the predicted positions.
        integrator.predict(p);
        neighbors_.update(p, moves_known_ ? &moves_ : nullptr);
    }
    slab_moves_.assign(neighbors_.slabs().count(), DisplacementBounds{});
    compute_forces(p, neighbors_, params_.forces, wall_forces_zero_, {before, finish});
    wall_forces_zero_ = true;
    moves_ = DisplacementBounds{};
    for (const DisplacementBounds& d : slab_moves_) moves_.merge(d);
    moves_known_ = true;
    predicted_ = !last;
    ++step_;
}

}  // namespace granpipe
