// Times one collision of a two-body simulation: the contact's start and end from the
// interpolated zero crossings of the overlap, the restitution from the relative normal
// speed once the contact is over (collision_test, linear_law_test).
#pragma once

#include "engine/simulation.hpp"

namespace granpipe::test {

struct Measured {
    double duration;     // s, from interpolated start and end of the overlap
    double restitution;  // exit / impact relative normal speed
};

/// Steps `sim` one step at a time (at most `max_steps`, time step `dt_s`) through the
/// contact; `state(overlap_m, rel_speed_m_s)` reads the pair; `v` is the impact speed.
template <typename State>
Measured time_contact(Simulation& sim, State&& state, double v, double dt_s, int max_steps) {
    double xi_prev, u;
    state(xi_prev, u);
    double t_start = -1.0, t_end = -1.0;
    for (int n = 1; n < max_steps && t_end < 0.0; ++n) {
        sim.advance(1);
        double xi;
        state(xi, u);
        const double t = sim.time_s();
        if (t_start < 0.0 && xi > 0.0) t_start = t - dt_s * xi / (xi - xi_prev);
        if (t_start >= 0.0 && xi <= 0.0 && xi_prev > 0.0) t_end = t - dt_s * xi / (xi - xi_prev);
        xi_prev = xi;
    }
    sim.advance(50);  // let the Gear history settle after the contact
    double xi;
    state(xi, u);
    return {t_end - t_start, -u / v};
}

}  // namespace granpipe::test
