#include "engine/plain_stepper.hpp"

namespace granpipe {

namespace {
/// Rebuilds the lists if they are stale at the predicted positions, else refreshes the
/// ghosts; but never over positions that ran away (RunawayWatch): true then.
bool update_neighbors(const StepParts& parts) {
    Particles& p = parts.particles;
    NeighborList& lists = parts.neighbors;
    const DisplacementBounds moved = lists.displacement_since_rebuild(p);
    const bool ran_away = parts.runaway.sees(moved);
    if (!ran_away && lists.stale(p, moved)) {
        lists.rebuild(p);
    } else {
        lists.refresh_ghosts(p);
    }
    return ran_away;
}
}  // namespace

std::int64_t PlainStepper::advance(const StepParts& parts, std::int64_t steps,
                                   const FunctionRef<bool()>& stop) {
    Particles& p = parts.particles;
    const Integrator& integrator = parts.integrator;
    integrator.predict(p);
    for (std::int64_t k = 1;; ++k) {
        const bool stops = k >= steps || (stop && stop());
        const bool ran_away = update_neighbors(parts);
        compute_forces(p, parts.neighbors, parts.forces);
        if (stops || ran_away) {
            integrator.correct(p);
            ++parts.step;
            return k;
        }
        integrator.correct_and_predict(p);  // this step's corrector, the next one's predictor
        ++parts.step;
    }
}

}  // namespace granpipe
