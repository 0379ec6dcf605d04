// Symplectic position Verlet (as DualSPHysics' "Symplectic"): two rate evaluations per step,
// second order. Predictor to the midpoint: x = x_n + dt/2 (v_n + v_xsph), f = f_n + dt/2 f'_n;
// rates there; corrector: f_{n+1} = f_n + dt f'_{n+1/2}, x_{n+1} = x_{n+1/2} + dt/2 (v_{n+1} +
// v_xsph). Forward levels take dt/2 of each evaluation's rate.
#pragma once

#include "core/integrator.hpp"

namespace geosph {

template <int D>
class SymplecticScheme final : public TimeScheme<D> {
 public:
  std::string name() const override { return "symplectic"; }

  void step(Integrator<D>& in, double dt) override {
    using Base = typename Integrator<D>::Base;
    const double half = 0.5 * dt;
    in.implicit_velocity(Base::current, half);
    in.drift(half, 0.0);
    in.leap(Base::current, true, half);
    in.forward(half);
    in.after_advance();
    in.evaluate_at(in.world.t + half);
    in.implicit_velocity(Base::previous, dt);
    in.leap(Base::previous, false, dt);
    in.forward(half);
    in.drift(half, 0.0);
    in.after_advance();
  }
};

}  // namespace geosph
