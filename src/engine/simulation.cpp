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
    staged_valid_ = false;
    neighbors_.setup_walls(particles_);  // walls may have been edited too
    neighbors_.rebuild(particles_);
    compute_forces(particles_, neighbors_, params_.forces);
    wall_forces_zero_ = true;
    integrator_->initialise(particles_);
}

void Simulation::restore(std::int64_t step, const std::vector<double>& x_ref,
                         const std::vector<double>& y_ref, std::int64_t rebuilds) {
    staged_valid_ = false;
    step_ = step;
    neighbors_.rebuild_from_reference(particles_, x_ref, y_ref);
    neighbors_.set_rebuilds(rebuilds);
}

void Simulation::stage_prediction() {
    // Walls and wall images never move: the staged arrays carry the same values, so that
    // either set can be the store's. Grain ghosts are refreshed by the neighbour update
    // after every swap.
    Particles& p = particles_;
    const auto n = static_cast<std::ptrdiff_t>(p.n_total());
    const auto grains = static_cast<std::ptrdiff_t>(p.n_grains);
    auto copy = [&](const std::vector<double>& from, std::vector<double>& to) {
        to.resize(from.size());
        std::copy(from.begin() + grains, from.begin() + n, to.begin() + grains);
    };
    copy(p.x, staged_.x);
    copy(p.y, staged_.y);
    copy(p.vx, staged_.vx);
    copy(p.vy, staged_.vy);
    copy(p.omega, staged_.omega);
    integrator_->predict_staged(p, staged_);
    staged_valid_ = true;
    moves_known_ = false;  // the lists check this prediction themselves
}

void Simulation::step() {
    if (!integrator_->stages_prediction()) {
        integrator_->predict(particles_);
        neighbors_.update(particles_);
        compute_forces(particles_, neighbors_, params_.forces, wall_forces_zero_);
        wall_forces_zero_ = true;
        integrator_->correct(particles_);
        ++step_;
        return;
    }
    if (!staged_valid_) stage_prediction();
    // The store takes the prediction; staged_ keeps the corrected velocities of the last
    // step (the angle's predictor needs omega) and receives the next prediction.
    Particles& p = particles_;
    for (std::vector<double>* a : staged_.arrays()) {
        a->resize(p.x.size());  // the last rebuild may have changed the ghost count
    }
    p.x.swap(staged_.x);
    p.y.swap(staged_.y);
    p.vx.swap(staged_.vx);
    p.vy.swap(staged_.vy);
    p.omega.swap(staged_.omega);
    staged_valid_ = false;
    if (neighbors_.update(p, moves_known_ ? &moves_ : nullptr) &&
        !neighbors_.last_order().empty()) {
        // The rebuild sorted the grains into slabs; the corrected velocities and positions
        // kept in staged_ follow them.
        for (std::vector<double>* a : staged_.arrays()) {
            reorder_array(*a, neighbors_.last_order(), reorder_scratch_);
        }
    }
    // Each slab is corrected and predicted as soon as its forces are final (while it is in
    // cache), and the displacement of its prediction bounded for the next step's lists.
    slab_moves_.assign(neighbors_.slabs().count(), DisplacementBounds{});
    compute_forces(p, neighbors_, params_.forces, wall_forces_zero_,
                   [&](std::size_t s, std::size_t b, std::size_t e) {
                       integrator_->correct_and_predict_range(p, staged_, b, e);
                       slab_moves_[s] = neighbors_.displacement_since_rebuild(
                           staged_.x.data(), staged_.y.data(), b, e);
                   });
    wall_forces_zero_ = true;
    moves_ = DisplacementBounds{};
    for (const DisplacementBounds& d : slab_moves_) moves_.merge(d);
    moves_known_ = true;
    staged_valid_ = true;
    ++step_;
}

}  // namespace granpipe
