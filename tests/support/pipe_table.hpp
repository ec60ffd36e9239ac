// A particle table shaped like the paper's pipe in small, for the file writers' tests:
// wall grains of radius R/3 centred on y = 0 and y = D (the walls' centre lines), grains
// of radius R between them.
#pragma once

#include "state/particle_table.hpp"

namespace granpipe::test {

inline constexpr double kPipeGrainRadius_m = 0.01;
inline constexpr double kPipeWidth_m = 0.05;

inline ParticleTable pipe_table() {
    const double R = kPipeGrainRadius_m, D = kPipeWidth_m;
    ParticleTable t;
    for (int k = 0; k < 5; ++k) {
        t.push_back({0.02 * k + 0.01, 0.015 + 0.005 * k, R, 1.0, 0.1, 2.0, 0.0, false, 0.0});
        t.push_back({0.02 * k, 0.0, R / 3, 0.0, 0.0, 0.0, 0.0, true, 0.0});
        t.push_back({0.02 * k, D, R / 3, 0.0, 0.0, 0.0, 0.0, true, 0.0});
    }
    return t;
}

}  // namespace granpipe::test
