// Verlet time stepping (as in DualSPHysics): one rate evaluation per step; positions
// x_{n+1} = x_n + dt (v_n + v_xsph) + dt^2/2 a_n, every leap level f_{n+1} = f_{n-1} + 2 dt f'_n,
// and every `reset` steps an Euler step f_{n+1} = f_n + dt f'_n so the two interleaved
// sequences stay coupled.
#pragma once

#include "core/integrator.hpp"

namespace geosph {

template <int D>
class VerletScheme final : public TimeScheme<D> {
 public:
  explicit VerletScheme(int reset) : reset_(static_cast<std::size_t>(reset)) {}
  std::string name() const override { return "verlet"; }

  void step(Integrator<D>& in, double dt) override {
    using Base = typename Integrator<D>::Base;
    const bool euler = in.world.step % reset_ == 0;
    const Base base = euler ? Base::current : Base::previous;
    const double s = euler ? dt : 2.0 * dt;
    in.implicit_velocity(base, s);
    in.drift(dt, 0.5 * dt * dt);
    in.leap(base, true, s);
    in.forward(dt);
    in.after_advance();
  }

 private:
  std::size_t reset_;
};

}  // namespace geosph
