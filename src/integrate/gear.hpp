// Gear predictor-corrector (docs/model.md, "Integration"): 6 values for positions with the
// coefficients for velocity-dependent forces (3/16, 251/360, 1, 11/18, 1/6, 1/60), 4 for
// the angle (1/6, 5/6, 1, 1/3). The Nordsieck vector is stored unscaled (x, v, a, x3, x4,
// x5: plain time derivatives), so observers read velocities directly; the predictor is the
// Taylor series and the corrector scales each coefficient by k!/dt^k.
#pragma once

#include <array>

#include "integrate/integrator.hpp"

namespace granpipe {

struct GearCoefficients {
    std::array<double, 6> position{3.0 / 16.0,  251.0 / 360.0, 1.0,
                                   11.0 / 18.0, 1.0 / 6.0,     1.0 / 60.0};
    std::array<double, 4> rotation{1.0 / 6.0, 5.0 / 6.0, 1.0, 1.0 / 3.0};
    /// The set for forces that depend on positions only (first coefficient 3/20).
    static GearCoefficients position_only() {
        GearCoefficients c;
        c.position[0] = 3.0 / 20.0;
        return c;
    }
};

class GearIntegrator final : public Integrator {
  public:
    explicit GearIntegrator(double dt_s, GearCoefficients c = {});
    void predict_range(Particles& p, std::size_t b, std::size_t e) const override;
    void correct_range(Particles& p, std::size_t b, std::size_t e) const override;
    void correct_and_predict_range(Particles& p, std::size_t b, std::size_t e) const override;
    void forecast_range(const Particles& p, std::size_t b, std::size_t e, double* next_x,
                        double* next_y) const override;
    void initialise(Particles& p) const override;
    const char* name() const override { return "gear"; }

    /// The predictor's Taylor factors dt^k / k!, k = 1..5.
    struct Taylor {
        double t1, t2, t3, t4, t5;
    };
    /// The corrector's factors c_k k! dt^(2-k) / 2 per unit acceleration error (rotation:
    /// c4 = c5 = 0, unused).
    struct Corrector {
        double c0, c1, c2, c3, c4, c5;
    };

  private:
    Taylor taylor_;
    Corrector position_, rotation_;
};

}  // namespace granpipe
