// The step loop: Verlet time stepping (as in DualSPHysics) over all moving layers, one rate
// evaluation per step with x, v and rho at the same time level, an Euler step every
// `verlet_reset` steps so the two interleaved Verlet sequences stay coupled, adaptive dt from
// every component, particles re-sorted by cell every few steps.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/parallel.hpp"
#include "core/schedule.hpp"
#include "core/world.hpp"

namespace geosph {

class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StepControl {
  double cfl = 0.2;
  double dt_max = 1e-2;
  double dt_min = 1e-9;  // a step below this means the run has blown up
  int sort_interval = 25;
  int verlet_reset = 40;
  bool check_domain = false;
  std::vector<double> domain_min, domain_max;  // D numbers each when check_domain
};

template <int D>
class Simulation {
 public:
  World<D> world;
  std::vector<std::unique_ptr<Component<D>>> components;
  StepControl control;

  // Rates and dt at t = 0, so the first half kick has something to use.
  void initialize() {
    for (std::size_t l = 0; l < world.layers.size(); ++l) {
      if (!world.integrated[l]) continue;
      auto& L = world.layers[l];
      L.add_vector("velocity_previous");
      L.add_scalar("density_previous");
      L.vector("velocity_previous") = L.v;
      L.scalar("density_previous") = L.rho;
    }
    sort_layers(true);
    for (auto& c : components) c->start(world);
    evaluate_rates();
    world.dt = next_dt();
  }

  // The step's stages in run order, built from the components' declarations on first use.
  const Schedule<D>& schedule() {
    if (!schedule_) {
      std::vector<Stage<D>> all;
      for (auto& c : components)
        for (auto& st : c->stages(world)) all.push_back(std::move(st));
      std::set<std::string> given, moved;
      for (std::size_t l = 0; l < world.layers.size(); ++l) {
        const auto& L = world.layers[l];
        std::vector<std::string> names{"x", "v", "m", "rho", "id"};
        for (const auto& [k, v] : L.scalars()) names.push_back(k);
        for (const auto& [k, v] : L.vectors()) names.push_back(k);
        for (const auto& [k, v] : L.tensors()) names.push_back(k);
        for (const auto& f : names) {
          given.insert(L.name() + "." + f);
          if (world.integrated[l]) moved.insert(L.name() + "." + f);
        }
      }
      schedule_ = make_schedule<D>(std::move(all), given, moved);
    }
    return *schedule_;
  }

  void step() {
    const double dt = world.dt;
    world.euler_step = world.step % static_cast<std::size_t>(control.verlet_reset) == 0;
    for (auto& c : components) c->before_drift(world);
    advance(dt, world.euler_step);
    for (auto& c : components) c->after_drift(world);
    world.t += dt;
    ++world.step;
    check_state();
    sort_layers(world.step % static_cast<std::size_t>(control.sort_interval) == 0);
    evaluate_rates();
    world.dt = next_dt();
  }

 private:
  std::optional<Schedule<D>> schedule_;

  void evaluate_rates() {
    for (std::size_t l = 0; l < world.layers.size(); ++l) {
      if (!world.integrated[l]) continue;
      auto& L = world.layers[l];
      auto* xsph_field = L.find_vector(kXsphVelocity);
      Vec<D>* xsph = xsph_field ? xsph_field->data() : nullptr;
      const long n = static_cast<long>(L.size());
#pragma omp parallel for schedule(static)
      for (long i = 0; i < n; ++i) {
        L.a[i].setZero();
        L.drho[i] = 0.0;
        if (xsph) xsph[i].setZero();
      }
    }
    for (auto& st : schedule().stages) st.run(world);
  }

  void sort_layers(bool resort) {
    world.rebuild_neighbours();
    if (!resort) return;
    for (std::size_t l = 0; l < world.layers.size(); ++l)
      world.layers[l].permute(world.neighbours.cell_order(l));
    world.rebuild_neighbours();
  }

  // x_{n+1} = x_n + dt (v_n + v_xsph) + dt^2/2 a_n; v_{n+1} = v_{n-1} + 2 dt a_n (Euler: v_n + dt
  // a_n).
  void advance(double dt, bool euler) {
    for (std::size_t l = 0; l < world.layers.size(); ++l) {
      if (!world.integrated[l]) continue;
      auto& L = world.layers[l];
      auto& v_prev = L.vector("velocity_previous");
      auto& rho_prev = L.scalar("density_previous");
      const auto* xsph_field = L.find_vector(kXsphVelocity);
      const Vec<D>* xsph = xsph_field ? xsph_field->data() : nullptr;
      const double half_dt2 = 0.5 * dt * dt;
      const double step_v = euler ? dt : 2.0 * dt;
      const long n = static_cast<long>(L.owned());
#pragma omp parallel for schedule(static)
      for (long i = 0; i < n; ++i) {
        L.x[i] += dt * (xsph ? Vec<D>(L.v[i] + xsph[i]) : L.v[i]) + half_dt2 * L.a[i];
        const Vec<D> v_base = euler ? L.v[i] : v_prev[i];
        const double rho_base = euler ? L.rho[i] : rho_prev[i];
        v_prev[i] = L.v[i];
        rho_prev[i] = L.rho[i];
        L.v[i] = v_base + step_v * L.a[i];
        L.rho[i] = rho_base + step_v * L.drho[i];
      }
    }
  }

  double next_dt() const {
    double dt = control.dt_max;
    for (const auto& c : components) dt = std::min(dt, control.cfl * c->max_dt(world));
    if (!(dt >= control.dt_min)) {
      std::ostringstream os;
      os << "time step collapsed to " << dt << " s (below " << control.dt_min << ") at step "
         << world.step << ", t = " << world.t << " s";
      throw SimulationError(os.str());
    }
    return dt;
  }

  // Stops the run on the first non-finite or escaped particle, naming it.
  void check_state() const {
    for (std::size_t l = 0; l < world.layers.size(); ++l) {
      if (!world.integrated[l]) continue;
      const auto& L = world.layers[l];
      auto problem = [&](std::size_t i) -> const char* {
        if (!L.x[i].allFinite() || !L.v[i].allFinite() || !std::isfinite(L.rho[i]))
          return "non-finite position, velocity or density";
        if (control.check_domain)
          for (int d = 0; d < D; ++d)
            if (L.x[i][d] < control.domain_min[d] || L.x[i][d] > control.domain_max[d])
              return "left the domain";
        if (!(L.rho[i] > 0.0)) return "density not positive";
        return nullptr;
      };
      const std::size_t i =
          first_index_where(L.owned(), [&](std::size_t k) { return problem(k) != nullptr; });
      if (i == L.owned()) continue;
      std::ostringstream os;
      os << "step " << world.step << ", t = " << world.t << " s: layer '" << L.name()
         << "' particle id " << L.id[i] << " at (" << L.x[i].transpose() << "): " << problem(i)
         << " (rho = " << L.rho[i] << ", |v| = " << L.v[i].norm() << ")";
      throw SimulationError(os.str());
    }
  }
};

}  // namespace geosph
