// Everything one step acts on: the layers, the shared neighbour grid, the kernel and the clock.
#pragma once

#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/distribution.hpp"
#include "core/energy.hpp"
#include "core/kernel.hpp"
#include "core/neighbours.hpp"
#include "core/parallel.hpp"
#include "core/particle_changes.hpp"
#include "core/particles.hpp"
#include "core/periodic.hpp"
#include "core/stage.hpp"
#include "core/time_level.hpp"

namespace geosph {

// Named lists of numbers that are not particle fields (component counters, the run schedule),
// carried through checkpoints.
using StateMap = std::map<std::string, std::vector<double>>;

template <int D>
struct World {
  std::vector<ParticleSet<D>> layers;
  std::vector<bool> integrated;  // layers the time integrator moves (walls stay put)
  Kernel<D> kernel{CubicSpline<D>(1.0)};
  NeighbourSearch<D> neighbours;
  Vec<D> gravity = Vec<D>::Zero();
  Periodicity<D> periodic;  // the domain's periodic axes (none unless a case names them)
  double dx = 0.0;          // initial particle spacing
  bool placed = true;       // false while a case is only checked: its layers stay empty
  double t = 0.0, dt = 0.0;
  std::size_t step = 0;
  std::vector<EnergyRecord> energy;  // by layer, where a phase keeps one (energy_of)
  // The ranks of a distributed run (null: one process owns every particle).
  std::shared_ptr<Distribution<D>> distribution;

  // The largest of every rank's v (v itself in a serial run): time-step limits.
  double max_over_ranks(double v) const { return distribution ? distribution->max(v) : v; }
  // The sum of every rank's v: exact for counts.
  double sum_over_ranks(double v) const { return distribution ? distribution->sum(v) : v; }

  EnergyRecord& energy_of(std::size_t layer) {
    if (energy.size() <= layer) energy.resize(layer + 1);
    return energy[layer];
  }

  std::size_t add_layer(const std::string& name, bool moves) {
    for (const auto& l : layers)
      if (l.name() == name) throw std::invalid_argument("two layers named '" + name + "'");
    layers.emplace_back(name);
    integrated.push_back(moves);
    return layers.size() - 1;
  }
  std::size_t layer_index(const std::string& name) const {
    for (std::size_t k = 0; k < layers.size(); ++k)
      if (layers[k].name() == name) return k;
    throw std::out_of_range("no layer named '" + name + "'");
  }
  bool has_layer(const std::string& name) const {
    for (const auto& l : layers)
      if (l.name() == name) return true;
    return false;
  }
  // Particles of every layer, on every rank (halo copies not counted).
  std::size_t particle_count() const {
    std::size_t n = 0;
    for (const auto& l : layers) n += l.owned();
    if (distribution) n = static_cast<std::size_t>(distribution->sum(static_cast<double>(n)));
    return n;
  }
  // The cell grid at the particles' positions; on a distributed run, the halo copies first and a
  // grid over the whole domain, the same on every rank (so pairs are summed in the same order).
  void rebuild_neighbours() {
    if (!distribution) {
      neighbours.rebuild(layers, kernel_support(kernel), periodic);
      return;
    }
    Vec<D> lo, hi;
    distribution->bounds(*this, lo, hi);
    distribution->make_halos(*this);
    neighbours.rebuild(layers, kernel_support(kernel), periodic, &lo, &hi);
  }

  // Moved particles that left through a periodic face enter through the other one. Between
  // steps only: within a step a particle may lie just outside the period (the search allows it).
  void wrap_positions() {
    if (!periodic.any()) return;
    for (std::size_t l = 0; l < layers.size(); ++l) {
      if (!integrated[l]) continue;
      auto& L = layers[l];
      double potential_jump = 0.0;  // -m g . (x after - x before), summed in order
      for (std::size_t i = 0; i < L.owned(); ++i) {
        const Vec<D> before = L.x[i];
        periodic.wrap(L.x[i]);
        potential_jump -= L.m[i] * gravity.dot(L.x[i] - before);
      }
      // A wrap moves no mass in the field of gravity: the energy record's potential start
      // follows the jump, so its balance sees only the motion.
      if (l < energy.size() && energy[l].kept) energy[l].potential_start += potential_jump;
    }
  }
};

// Sums of K numbers over particles [0, n) of a layer's owned ones, add(i, sums) adding particle
// i's: in fixed chunks on one process (the same on any thread count); exactly, over every rank,
// in a distributed run (the same on any number of ranks; the last bits may differ from the
// chunks').
template <std::size_t K, int D, class Add>
std::array<double, K> sums_over_ranks(const World<D>& w, std::size_t n, Add add) {
  if (!w.distribution) return chunked_sums<K>(n, add);
  std::vector<ExactSum> total(K);
  const long count = static_cast<long>(n);
#pragma omp parallel
  {
    std::vector<ExactSum> mine(K);
#pragma omp for schedule(static)
    for (long i = 0; i < count; ++i) {
      std::array<double, K> s{};
      add(static_cast<std::size_t>(i), s);
      for (std::size_t k = 0; k < K; ++k) mine[k].add(s[k]);
    }
#pragma omp critical
    for (std::size_t k = 0; k < K; ++k) total[k].merge(mine[k]);  // exact: any order
  }
  w.distribution->sum_exactly(total);
  std::array<double, K> out{};
  for (std::size_t k = 0; k < K; ++k) out[k] = total[k].value();
  return out;
}

// A phase, boundary or coupling: contributes its work to the ordered stages of a step.
template <int D>
class Component {
 public:
  virtual ~Component() = default;
  virtual std::string name() const = 0;
  // The stages this component adds to each step's rate evaluation, with what they read and
  // write; the schedule orders them (core/schedule.hpp).
  virtual std::vector<Stage<D>> stages(const World<D>&) { return {}; }
  // Once, after the first neighbour search of a new run (not on a restart): state that needs
  // the neighbours of the initial configuration.
  virtual void start(World<D>&) {}
  // Once every component has started: what a user should know of the start (a note each,
  // printed before the first step and kept in summary.json), e.g. a state its law cannot hold.
  virtual std::vector<std::string> start_notes(const World<D>&) const { return {}; }
  // The fields it integrates in time beyond x, v and rho (core/integrator.hpp steps them).
  virtual std::vector<TimeLevel> time_levels(const World<D>&) const { return {}; }
  // The coming velocity update, before it runs: the hook for implicit corrections (a drag).
  virtual void implicit_velocity(World<D>&, const VelocityUpdate<D>&) {}
  // After each update of the integrated fields (a law's return to its yield surface).
  virtual void after_advance(World<D>&) {}
  // Between steps, before the rates of the new state: particles to add or remove.
  virtual void exchange(const World<D>&, ParticleChanges<D>&) {}
  // After particles were added to `layer` (indices [first, size), neighbours rebuilt), once their
  // phase placed them: what a coupling sets on them (the partial density of pore water).
  virtual void added(World<D>&, std::size_t /*layer*/, std::size_t /*first*/) {}
  // Before a step moves any particle and after it has moved them all (monitors, displacement).
  virtual void before_step(World<D>&) {}
  virtual void after_step(World<D>&) {}
  // State kept outside particle fields, for checkpoints and restarts.
  virtual void save_state(StateMap&) const {}
  virtual void load_state(const StateMap&) {}
  // The largest stable step this component allows at CFL = 1.
  virtual double max_dt(const World<D>&) const { return std::numeric_limits<double>::infinity(); }
};

}  // namespace geosph
