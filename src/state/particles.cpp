#include "state/particles.hpp"

namespace granpipe {

namespace {
template <typename... Arrays>
void resize_all(std::size_t n, Arrays&... arrays) {
    (arrays.resize(n), ...);
}
}  // namespace

void Particles::resize(std::size_t grains, std::size_t walls) {
    n_grains = grains;
    n_walls = walls;
    n_wall_ghosts = 0;
    n_grain_ghosts = 0;
    resize_all(n_local(), x, y, vx, vy, omega, fx, fy, torque, radius, mass, ghost_owner);
    resize_all(grains, ax, ay, x3, y3, x4, y4, x5, y5, angle, alpha, angle3, inv_mass, inv_inertia,
               id, image);
}

void Particles::resize_ghosts(std::size_t wall_ghosts, std::size_t grain_ghosts) {
    n_wall_ghosts = wall_ghosts;
    n_grain_ghosts = grain_ghosts;
    resize_all(n_total(), x, y, vx, vy, omega, fx, fy, torque, radius, mass, ghost_owner);
}

}  // namespace granpipe
