// The particle store: passive structure of arrays, nothing but data, sizes and the lists of
// its arrays (so that resizing and reordering cannot forget one).
//
// Index layout (one contiguous range per role, so loops need no kind test):
//   [0, n_grains)                    owned mobile grains (integrated)
//   [n_grains, n_local)              wall grains, fixed (never move, never rotate)
//   [n_local, n_local + n_wall_ghosts)          periodic images of wall grains (static)
//   [.., n_total)                    periodic images of grains ("ghosts", refreshed each step)
// Ghosts are copies at x + L of particles near x = 0; they make the pipe periodic without
// minimum-image arithmetic in the force loop, and they are exactly the halo an MPI domain
// decomposition along the axis will exchange. ghost_owner maps a ghost to its original.
//
// All quantities SI: m, m/s, m/s^2, rad, rad/s, kg, N, N m.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace granpipe {

struct Particles {
    std::size_t n_grains = 0;        ///< owned mobile grains
    std::size_t n_walls = 0;         ///< fixed wall grains
    std::size_t n_wall_ghosts = 0;   ///< periodic images of wall grains
    std::size_t n_grain_ghosts = 0;  ///< periodic images of grains

    std::size_t n_local() const { return n_grains + n_walls; }
    std::size_t ghost_begin() const { return n_local(); }
    std::size_t grain_ghost_begin() const { return n_local() + n_wall_ghosts; }
    std::size_t n_total() const { return n_local() + n_wall_ghosts + n_grain_ghosts; }

    // --- every particle (grains, walls, ghosts) ---
    std::vector<double> x, y;                ///< position (m); x along the axis, y across
    std::vector<double> vx, vy;              ///< velocity (m/s)
    std::vector<double> omega;               ///< angular velocity (rad/s), counter-clockwise
    std::vector<double> fx, fy;              ///< accumulated force (N)
    std::vector<double> torque;              ///< accumulated torque (N m)
    std::vector<double> radius;              ///< m
    std::vector<double> mass;                ///< kg
    std::vector<std::uint32_t> ghost_owner;  ///< for index >= n_local: the original's index

    // --- owned grains only: motion history for the integrators ---
    std::vector<double> ax, ay;       ///< acceleration (m/s^2)
    std::vector<double> x3, y3;       ///< third time derivative of position (m/s^3)
    std::vector<double> x4, y4;       ///< fourth (m/s^4)
    std::vector<double> x5, y5;       ///< fifth (m/s^5)
    std::vector<double> angle;        ///< rotation angle since the start (rad)
    std::vector<double> alpha;        ///< angular acceleration (rad/s^2)
    std::vector<double> angle3;       ///< third time derivative of the angle (rad/s^3)
    std::vector<double> inv_mass;     ///< 1/kg
    std::vector<double> inv_inertia;  ///< 1/(kg m^2)
    std::vector<std::uint32_t> id;    ///< stable identity (input order), survives reordering
    std::vector<std::int64_t> image;  ///< times the grain was wrapped across x = L

    /// Calls f(array) on every state array with one entry per particle (grains, walls,
    /// ghosts); not the ghost map ghost_owner.
    template <typename F>
    void for_each_particle_array(F&& f) {
        for (std::vector<double>* a : {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &mass})
            f(*a);
    }
    /// Calls f(array) on every array with one entry per owned grain (double, id, image).
    template <typename F>
    void for_each_grain_array(F&& f) {
        for (std::vector<double>* a : {&ax, &ay, &x3, &y3, &x4, &y4, &x5, &y5, &angle, &alpha,
                                       &angle3, &inv_mass, &inv_inertia})
            f(*a);
        f(id);
        f(image);
    }

    /// Calls f(array) on every array whose owned-grain entries [0, n_grains) a step of an
    /// integrator changes: positions, velocities and the motion history (not the forces,
    /// which every step recomputes before it reads them).
    template <typename F>
    void for_each_motion_array(F&& f) {
        motion_arrays(*this, f);
    }
    template <typename F>
    void for_each_motion_array(F&& f) const {
        motion_arrays(*this, f);
    }

    /// Sizes the per-grain and per-local arrays; ghosts are added by the neighbour search.
    void resize(std::size_t grains, std::size_t walls);
    /// Sets the number of ghost slots after the local particles (capacity is reused).
    void resize_ghosts(std::size_t wall_ghosts, std::size_t grain_ghosts);
    /// Asks for huge pages under every array (state/huge_pages.hpp): the store of a
    /// simulation, once it holds its particles.
    void prefer_huge_pages();

  private:
    /// The one list of the motion arrays, for a store or a const store.
    template <typename Self, typename F>
    static void motion_arrays(Self& self, F& f) {
        for (auto* a : {&self.x, &self.y, &self.vx, &self.vy, &self.omega, &self.ax, &self.ay,
                        &self.x3, &self.y3, &self.x4, &self.y4, &self.x5, &self.y5, &self.angle,
                        &self.alpha, &self.angle3})
            f(*a);
    }
};

}  // namespace granpipe
