// The step loop: a time scheme (core/schemes/, Verlet by default) moves every time level of
// every moving layer from rates evaluated with x, v and rho at the same level; adaptive dt from
// every component, particles re-sorted by cell every few steps.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/integrator.hpp"
#include "core/parallel.hpp"
#include "core/phase.hpp"
#include "core/schedule.hpp"
#include "core/schemes/verlet.hpp"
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
  bool check_domain = false;
  std::vector<double> domain_min, domain_max;  // D numbers each when check_domain
};

template <int D>
class Simulation {
 public:
  World<D> world;
  std::vector<std::unique_ptr<Component<D>>> components;
  StepControl control;
  std::unique_ptr<TimeScheme<D>> scheme = std::make_unique<VerletScheme<D>>(40);

  Simulation() = default;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Rates and dt at t = 0, so the first step has something to use.
  void initialize() {
    integrator_.start();
    world.wrap_positions();
    sort_layers(true);
    for (auto& c : components) c->start(world);
    evaluate_rates();
    world.dt = next_dt();
  }

  // After a restart: the restored state's rates again (the same as those it was saved with),
  // so that what a component keeps of its last rate evaluation (the soil's forces by kind, for
  // its energy record) is there for the first step.
  void resume() { evaluate_rates(); }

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

  const Integrator<D>& integrator() const { return integrator_; }

  // Removes, then adds: each new particle placed by its layer's phase, finished by every
  // component (couplings), then its previous time levels set. Ids are never reused.
  void change_particles(const ParticleChanges<D>& ch) {
    for (std::size_t l = 0; l < world.layers.size(); ++l) {
      if (ch.removals(l).empty()) continue;
      auto& L = world.layers[l];
      std::vector<bool> drop(L.size(), false);
      for (std::size_t i : ch.removals(l)) drop.at(i) = true;
      L.remove(drop);
    }
    std::vector<std::size_t> first(world.layers.size(), 0);
    std::vector<bool> grew(world.layers.size(), false);
    for (std::size_t l = 0; l < world.layers.size(); ++l) {
      if (ch.additions(l).empty()) continue;
      Phase<D>* phase = nullptr;
      for (auto& c : components)
        if (auto* p = dynamic_cast<Phase<D>*>(c.get()); p && p->layer() == l) phase = p;
      if (!phase || !world.integrated[l])
        throw std::logic_error("particles added to layer '" + world.layers[l].name() +
                               "', which no phase moves");
      first[l] = world.layers[l].size();
      grew[l] = true;
      phase->place(world, ch.additions(l));
    }
    if (std::find(grew.begin(), grew.end(), true) == grew.end()) return;
    world.rebuild_neighbours();
    for (std::size_t l = 0; l < world.layers.size(); ++l) {
      if (!grew[l]) continue;
      for (auto& c : components) c->added(world, l, first[l]);
      integrator_.start_particles(l, first[l]);  // of the finished values
    }
  }

  void step() {
    const double dt = world.dt;
    for (auto& c : components) c->before_step(world);
    scheme->step(integrator_, dt);
    for (auto& c : components) c->after_step(world);
    world.wrap_positions();
    world.t += dt;
    ++world.step;
    changes_.reset(world.layers.size());
    for (auto& c : components) c->exchange(world, changes_);
    if (!changes_.empty() && world.distribution)
      throw SimulationError(
          "a boundary adds or removes particles (a reservoir, an outflow, rain), which a "
          "distributed run does not do yet: run this case on one rank");
    if (!changes_.empty()) change_particles(changes_);
    check_state();
    sort_layers(world.step % static_cast<std::size_t>(control.sort_interval) == 0);
    evaluate_rates();
    world.dt = next_dt();
  }

 private:
  std::optional<Schedule<D>> schedule_;
  ParticleChanges<D> changes_;
  std::vector<std::vector<std::size_t>> refresh_after_;  // by stage: layers whose halos to refresh
  Integrator<D> integrator_{world, components, [this] { evaluate_rates(); }};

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
    const auto& stages = schedule().stages;
    if (world.distribution && refresh_after_.size() != stages.size()) plan_halo_refreshes();
    for (std::size_t k = 0; k < stages.size(); ++k) {
      stages[k].run(world);
      if (!world.distribution) continue;
      for (std::size_t l : refresh_after_[k]) world.distribution->refresh_halos(world, l);
    }
  }

  // After each stage, the layers whose fields it wrote and a later stage reads at neighbours:
  // their halo copies are refreshed there in a distributed run. A field read at neighbours that
  // the particle store does not carry (a component's own scratch) cannot travel: refused.
  void plan_halo_refreshes() {
    const auto& stages = schedule_->stages;
    refresh_after_.assign(stages.size(), {});
    auto layer_of = [&](const std::string& key) -> std::optional<std::size_t> {
      const std::string name = key.substr(0, key.find('.'));
      for (std::size_t l = 0; l < world.layers.size(); ++l)
        if (world.layers[l].name() == name) return l;
      return std::nullopt;
    };
    auto carried = [&](std::size_t l, const std::string& field) {
      const auto& L = world.layers[l];
      for (const char* core : {"x", "v", "a", "m", "rho", "drho", "p", "id"})
        if (field == core) return true;
      return L.has_scalar(field) || L.has_vector(field) || L.has_tensor(field);
    };
    for (std::size_t k = 0; k < stages.size(); ++k) {
      std::set<std::size_t> written;
      for (const auto& key : stages[k].writes)
        if (const auto l = layer_of(key)) written.insert(*l);
      for (std::size_t l : written) {
        bool read_later = false;
        for (std::size_t j = k + 1; j < stages.size() && !read_later; ++j)
          for (const auto& key : stages[j].neighbour_reads)
            if (layer_of(key) == l) read_later = true;
        if (read_later) refresh_after_[k].push_back(l);
      }
      for (const auto& key : stages[k].neighbour_reads) {
        const auto l = layer_of(key);
        const std::string field = key.substr(key.find('.') + 1);
        // A per-particle stage computes its scratch at the halo copies too (from their own
        // fields, current there): only a sum over neighbours cannot be had at a copy.
        bool per_particle_scratch = false;
        for (std::size_t j = 0; j < k; ++j)
          if (stages[j].sources.empty() &&
              std::find(stages[j].writes.begin(), stages[j].writes.end(), key) !=
                  stages[j].writes.end())
            per_particle_scratch = true;
        if (l && !carried(*l, field) && !per_particle_scratch)
          throw SimulationError("stage '" + stages[k].name + "' reads " + key +
                                " at neighbours, which its component keeps outside the particle "
                                "store: a distributed run cannot refresh it yet (run on one rank)");
      }
    }
  }

  void sort_layers(bool resort) {
    if (world.distribution && resort) {
      // Owned particles only, on the grid of the whole domain: each one's cell is its key.
      auto& dist = *world.distribution;
      dist.balance(world);
      Vec<D> lo, hi;
      dist.bounds(world, lo, hi);
      world.neighbours.rebuild(world.layers, kernel_support(world.kernel), world.periodic, &lo,
                               &hi);
      for (std::size_t l = 0; l < world.layers.size(); ++l) {
        auto& L = world.layers[l];
        L.permute(world.neighbours.cell_order(l));
        std::vector<std::size_t> cells(L.size());
        for (std::size_t i = 0; i < L.size(); ++i) cells[i] = world.neighbours.cell_index(L.x[i]);
        dist.sorted(world, l, cells);
      }
    }
    world.rebuild_neighbours();
    if (!resort || world.distribution) return;
    for (std::size_t l = 0; l < world.layers.size(); ++l)
      world.layers[l].permute(world.neighbours.cell_order(l));
    world.rebuild_neighbours();
  }

  double next_dt() const {
    double dt = control.dt_max;
    for (const auto& c : components) dt = std::min(dt, control.cfl * c->max_dt(world));
    // The smallest of every rank's (each component's limit is a least over its particles; a
    // limit that is not, like the water's, takes its maxima over the ranks itself).
    dt = -world.max_over_ranks(-dt);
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
            if (!world.periodic.axis[d] &&
                (L.x[i][d] < control.domain_min[d] || L.x[i][d] > control.domain_max[d]))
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
