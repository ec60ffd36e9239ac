#include "engine/plain_stepper.hpp"

namespace granpipe {

std::int64_t PlainStepper::advance(const StepParts& parts, std::int64_t steps,
                                   const FunctionRef<bool()>& stop) {
    Particles& p = parts.particles;
    const Integrator& integrator = parts.integrator;
    integrator.predict(p);
    for (std::int64_t k = 1;; ++k) {
        const bool last = k >= steps || (stop && stop());
        parts.neighbors.update(p);
        compute_forces(p, parts.neighbors, parts.forces);
        if (last) {
            integrator.correct(p);
            ++parts.step;
            return k;
        }
        integrator.correct_and_predict(p);  // this step's corrector, the next one's predictor
        ++parts.step;
    }
}

}  // namespace granpipe
