// Blow-ups found, not written (docs/model.md, "Blow-ups"). A state is healthy when
//   - every position, velocity and spin of a mobile grain is finite;
//   - every grain centre lies inside the pipe: between the wall centre lines
//     (0 <= y <= D; no bound for a pipe without walls) and within one period of it along
//     the axis (-L <= x <= 2 L, x is wrapped at list rebuilds);
//   - no two discs overlap by more than kMaxOverlapFraction of the smaller radius (Hertz's
//     law assumes xi << r; at r/2 the smaller disc's centre is half-way into the other);
//   - the grains' energy is no more than what the start and gravity can have supplied.
//     Every contact force is elastic (Hertz, potential 2/5 k_N xi^(5/2)) or dissipative
//     (dashpot, friction) and the walls do not move, so
//       E_kin + E_rot + E_el <= E_0 + W_g,   W_g = sum_i m_i g . (X_i - X_i(0))
//     with X the unwrapped position and E_0 = E_kin + E_rot + E_el at the run's start;
//     the integrator's error is allowed for by kEnergyTolerance (E_0 + |W_g|).
// The run checks a state every kCheckEvery steps and before every snapshot, trajectory
// frame, checkpoint and final state it writes; the rows written since the last healthy
// state are dropped when one is not (run/run_driver.cpp). Between checks the step loop
// stops early when a grain moves by more than the pipe's width in one stretch between
// list rebuilds (Simulation::watch_runaway), so a violent blow-up is caught within a step
// or two. The checks read the store only: a run that stays healthy keeps its bits.
#pragma once

#include <cstdint>

#include "engine/simulation.hpp"
#include "scenario/config.hpp"

namespace granpipe {

/// The energy and the mass moment of a run's start, against which its states are judged
/// (saved in checkpoints, so a resumed run judges as the uninterrupted one).
struct EnergyReference {
    double energy_J = 0.0;          ///< E_kin + E_rot + E_el of the grains at step 0 (J)
    double mass_moment_kg_m = 0.0;  ///< sum_i m_i X_i at step 0, X unwrapped (kg m)
};

class HealthCheck {
  public:
    /// Steps between two checks of a running simulation.
    static constexpr std::int64_t kCheckEvery = 100;
    /// Largest overlap, as a fraction of the smaller radius of the pair.
    static constexpr double kMaxOverlapFraction = 0.5;
    /// Energy allowed beyond E_0 + W_g, as a fraction of E_0 + |W_g|.
    static constexpr double kEnergyTolerance = 1.0;

    HealthCheck(const Config& config, EnergyReference reference);

    /// The reference of a run starting from this state (step 0).
    EnergyReference reference_of(const Simulation& sim) const;

    /// Throws BlowUpError naming the step, the grain id, the quantity, its value and its
    /// bound, when the state is not healthy (the first failing check of the list above;
    /// among several grains, the lowest id).
    void check(const Simulation& sim) const;
    /// The first check only (finite, inside the pipe), of a store at `step`: what can be
    /// checked before lists are built on it.
    void check_grains(const Particles& p, std::int64_t step) const;

    /// For Simulation::watch_runaway: a grain that moves by more than the pipe's width
    /// between two list rebuilds (m) has left physics.
    double runaway_displacement_m() const { return width_m_; }

    const EnergyReference& reference() const { return reference_; }

  private:
    struct Overlaps;
    Overlaps overlaps(const Simulation& sim) const;
    void check_overlaps(const Simulation& sim, const Overlaps& o) const;
    void check_energy(const Simulation& sim, const Overlaps& o) const;

    double length_m_, width_m_;
    bool walled_;  // the pipe has walls, so y is bounded by their centre lines
    double k_n_, gravity_m_s2_;
    bool flat_walls_;
    EnergyReference reference_;
};

}  // namespace granpipe
