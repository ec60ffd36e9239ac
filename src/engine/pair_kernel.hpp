// The one pair kernel (docs/model.md, "Contact law, with signs" and "Contact laws beside
// the paper's"): a composed contact law (physics/contact_law.hpp) applied to one listed
// pair of the particle store, a grain and a grain, a grain ghost or a wall grain, or to a
// grain and the flat walls, with the contact's history. Every force sum
// (engine/force_field.cpp: the reference loops and the slab sum) calls it; they differ
// only in where they add what it returns.
//
// For a law without history the memory arguments are never read (pass null): the
// kernel is then exactly the paper's law, with no history cost. Its pieces are always
// inlined: with eight compositions instantiated, the compiler would otherwise call the
// paper's pair push out of line from the slab sum (measured: 14 % more instructions per
// step on 12,000 grains).
#pragma once

#include <cstdint>

#include "physics/pair_geometry.hpp"
#include "state/contact_history.hpp"
#include "state/particles.hpp"

namespace granpipe {

/// The other side of a listed pair: a grain (or grain ghost), or a wall grain (or wall
/// image) of infinite mass or of the mass of its volume (docs/model.md, "Frame and
/// geometry").
enum class Partner { Grain, WallInfinite, WallDensity };

template <class Law>
class PairKernel {
  public:
    PairKernel(const Law& law, const Particles& p)
        : law_(law),
          x_(p.x.data()),
          y_(p.y.data()),
          vx_(p.vx.data()),
          vy_(p.vy.data()),
          omega_(p.omega.data()),
          radius_(p.radius.data()),
          mass_(p.mass.data()),
          id_(p.id.data()) {}

    /// The push of particle j on grain i into `out` when they touch (returns true); a
    /// pair apart gets nothing and forgets its history (H1). memory: the pair's entry.
    template <Partner kPartner>
    [[gnu::always_inline]] bool push(std::uint32_t i, std::uint32_t j, ContactMemory* memory,
                                     PairPush& out) const {
        const double dx = x_[i] - x_[j], dy = y_[i] - y_[j];
        const double rsum = radius_[i] + radius_[j];
        const double dist2 = dx * dx + dy * dy;
        if (dist2 >= rsum * rsum) {
            if constexpr (Law::kHistory) *memory = {};
            return false;
        }
        const DiscState a = disc(i);
        double m_eff, omega_j;
        DiscState b;
        if constexpr (kPartner == Partner::Grain) {
            m_eff = effective_mass(mass_[i], mass_[j]);
            b = disc(j);
            omega_j = b.omega;
        } else {
            // Wall grains never move: their velocities are zero, whatever the store holds.
            m_eff =
                kPartner == Partner::WallInfinite ? mass_[i] : effective_mass(mass_[i], mass_[j]);
            b = {x_[j], y_[j], 0.0, 0.0, 0.0, radius_[j]};
            omega_j = 0.0;
        }
        const PairFrame pf = pair_frame(a, b, dx, dy, dist2, m_eff, law_.contact_point_arm);
        double r_eff = 0.0, rolling_speed = 0.0;
        if constexpr (Law::kRolling) {
            r_eff = a.radius * b.radius / rsum;  // (R1)
            rolling_speed = r_eff * (a.omega - omega_j);
        }
        out = apply(pf, r_eff, rolling_speed, memory);
        return true;
    }

    /// Both flat walls, the lines y = lo and y = hi, on grain i, added to (fx, fy, torque).
    /// memory: the grain's two entries (lower wall, upper wall).
    [[gnu::always_inline]] void flat_walls(std::uint32_t i, double lo, double hi,
                                           ContactMemory* memory, double& fx, double& fy,
                                           double& torque) const {
        const DiscState a = disc(i);
        for (int side = 0; side < 2; ++side) {
            const double ny = side == 0 ? 1.0 : -1.0;  // normal from the wall to the grain
            const double gap = side == 0 ? a.y - lo : hi - a.y;
            ContactMemory* m = Law::kHistory ? memory + side : nullptr;
            if (a.radius - gap <= 0.0) {
                if constexpr (Law::kHistory) *m = {};
                continue;
            }
            const PairFrame pf = flat_wall_frame(a, ny, gap, mass_[i], law_.contact_point_arm);
            // (R1) A flat wall is a disc of infinite radius: R_eff = r_i.
            const double rolling_speed = Law::kRolling ? a.radius * a.omega : 0.0;
            const PairPush f = apply(pf, a.radius, rolling_speed, m);
            fx += f.fx;
            fy += f.fy;
            torque += f.torque_i;
        }
    }

    /// The entry of pair k of a list's history (`history`: its first entry; null for a law
    /// without history, which keeps none).
    static ContactMemory* entry(ContactMemory* history, std::size_t k) {
        if constexpr (Law::kHistory) return history + k;
        return nullptr;
    }
    /// The two flat-wall entries of grain i.
    ContactMemory* flat_entries(ContactMemory* history, std::uint32_t i) const {
        if constexpr (Law::kHistory) return history + 2 * std::size_t{id_[i]};
        return nullptr;
    }

  private:
    [[gnu::always_inline]] DiscState disc(std::uint32_t k) const {
        return {x_[k], y_[k], vx_[k], vy_[k], omega_[k], radius_[k]};
    }

    [[gnu::always_inline]] PairPush apply(const PairFrame& pf, double r_eff, double rolling_speed,
                                          ContactMemory* memory) const {
        if constexpr (Law::kHistory) {
            return contact_push(law_, pf, r_eff, rolling_speed, memory->spring_m, memory->roll_m);
        } else {
            double unused_spring = 0.0, unused_roll = 0.0;
            return contact_push(law_, pf, r_eff, rolling_speed, unused_spring, unused_roll);
        }
    }

    Law law_;
    const double* __restrict x_;
    const double* __restrict y_;
    const double* __restrict vx_;
    const double* __restrict vy_;
    const double* __restrict omega_;
    const double* __restrict radius_;
    const double* __restrict mass_;
    const std::uint32_t* __restrict id_;
};

}  // namespace granpipe
