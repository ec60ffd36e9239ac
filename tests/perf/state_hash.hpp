// A hash of the complete dynamic state of the owned grains (positions, velocities, spins
// and the integrator's motion history), bit for bit: two runs hash equal only when every
// double is identical.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "state/particles.hpp"

namespace granpipe::test {

inline std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) {
        h ^= b[k];
        h *= 1099511628211ull;
    }
    return h;
}

inline std::uint64_t state_hash(const Particles& p) {
    std::uint64_t h = 14695981039346656037ull;
    const std::size_t n = p.n_grains;
    for (const std::vector<double>* a :
         {&p.x, &p.y, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque, &p.ax, &p.ay, &p.x3, &p.y3,
          &p.x4, &p.y4, &p.x5, &p.y5, &p.angle, &p.alpha, &p.angle3}) {
        h = fnv1a(h, a->data(), n * sizeof(double));
    }
    h = fnv1a(h, p.image.data(), n * sizeof(std::int64_t));
    return h;
}

}  // namespace granpipe::test
