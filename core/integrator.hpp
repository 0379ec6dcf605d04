// The time levels of a run: every integrated (value, rate) pair of every moving layer, and the
// operations a time scheme composes from them (drift, leap, forward, the implicit velocity hook,
// a rate evaluation at an intermediate state). A scheme (core/schemes/) is a few calls of these.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/time_level.hpp"
#include "core/world.hpp"

namespace geosph {

template <int D>
class Integrator {
 public:
  // Where a leap starts from: the value now, or the previous time level the scheme kept.
  enum class Base { current, previous };

  Integrator(World<D>& w, std::vector<std::unique_ptr<Component<D>>>& components,
             std::function<void()> evaluate_rates)
      : world(w), components_(components), evaluate_rates_(std::move(evaluate_rates)) {}

  World<D>& world;

  // v from a and rho from drho of every moving layer, then what the components declare (asked
  // once: the layers and components of a run are fixed).
  const std::vector<TimeLevel>& levels() const {
    if (levels_) return *levels_;
    auto& out = levels_.emplace();
    for (std::size_t l = 0; l < world.layers.size(); ++l) {
      if (!world.integrated[l]) continue;
      out.push_back({l, "v", "a", Advance::leap});
      out.push_back({l, "rho", "drho", Advance::leap});
    }
    for (const auto& c : components_)
      for (auto& lv : c->time_levels(world)) {
        if (!world.integrated[lv.layer])
          throw std::logic_error(c->name() + " integrates a field of a layer that does not move");
        out.push_back(std::move(lv));
      }
    return out;
  }

  // A new run: each leap's previous time level starts equal to its value.
  void start() {
    for (const auto& lv : levels())
      if (lv.advance == Advance::leap) {
        auto& L = world.layers[lv.layer];
        add_field_like(L, previous_name(lv.value), field_named(L, lv.value));
      }
    for (std::size_t l = 0; l < world.layers.size(); ++l)
      if (world.integrated[l]) start_particles(l, 0);
  }

  // Particles [first, size) of a layer entered during a run: their previous levels are their
  // values, as at a start.
  void start_particles(std::size_t layer, std::size_t first) {
    for (const auto& lv : levels()) {
      if (lv.advance != Advance::leap || lv.layer != layer) continue;
      auto& L = world.layers[layer];
      const FieldRef<D> value = field_named(L, lv.value);
      const FieldRef<D> prev = field_named(L, previous_name(lv.value));
      std::visit(
          [&](auto* v) {
            using F = std::remove_pointer_t<decltype(v)>;
            F& p = *same_type<F>(prev, L, lv);
            for (std::size_t i = first; i < L.size(); ++i) p[i] = (*v)[i];
          },
          value);
    }
  }

  // x += dt (v + v_xsph) + a_weight a on every moving layer.
  void drift(double dt, double a_weight) {
    for (std::size_t l = 0; l < world.layers.size(); ++l) {
      if (!world.integrated[l]) continue;
      auto& L = world.layers[l];
      const auto* xsph_field = L.find_vector(kXsphVelocity);
      const Vec<D>* xsph = xsph_field ? xsph_field->data() : nullptr;
      const long n = static_cast<long>(L.owned());
#pragma omp parallel for schedule(static)
      for (long i = 0; i < n; ++i)
        L.x[i] += dt * (xsph ? Vec<D>(L.v[i] + xsph[i]) : L.v[i]) + a_weight * L.a[i];
    }
  }

  // Tells the components the coming velocity update v = base + s a (before `leap` runs it).
  void implicit_velocity(Base base, double s) {
    VelocityUpdate<D> up{s, std::vector<const std::vector<Vec<D>>*>(world.layers.size())};
    for (std::size_t l = 0; l < world.layers.size(); ++l) {
      if (!world.integrated[l]) continue;
      auto& L = world.layers[l];
      up.base[l] = base == Base::current ? &L.v : &L.vector(previous_name("v"));
    }
    for (auto& c : components_) c->implicit_velocity(world, up);
  }

  // value = base + s rate on every leap level; keep_previous: the previous level takes the value
  // the update starts from (before it is overwritten).
  void leap(Base base, bool keep_previous, double s) {
    for (const auto& lv : levels()) {
      if (lv.advance != Advance::leap) continue;
      auto& L = world.layers[lv.layer];
      const FieldRef<D> value = field_named(L, lv.value);
      const FieldRef<D> rate = field_named(L, lv.rate);
      const FieldRef<D> prev = field_named(L, previous_name(lv.value));
      std::visit(
          [&](auto* v) {
            using F = std::remove_pointer_t<decltype(v)>;
            const F& r = *same_type<F>(rate, L, lv);
            F& p = *same_type<F>(prev, L, lv);
            const bool from_prev = base == Base::previous;
            const long n = static_cast<long>(L.owned());
#pragma omp parallel for schedule(static)
            for (long i = 0; i < n; ++i) {
              const typename F::value_type b = from_prev ? p[i] : (*v)[i];
              if (keep_previous) p[i] = (*v)[i];
              (*v)[i] = b + s * r[i];
            }
          },
          value);
    }
  }

  // value += s rate on every forward level.
  void forward(double s) {
    for (const auto& lv : levels()) {
      if (lv.advance != Advance::forward) continue;
      auto& L = world.layers[lv.layer];
      const FieldRef<D> value = field_named(L, lv.value);
      const FieldRef<D> rate = field_named(L, lv.rate);
      std::visit(
          [&](auto* v) {
            using F = std::remove_pointer_t<decltype(v)>;
            const F& r = *same_type<F>(rate, L, lv);
            const long n = static_cast<long>(L.owned());
#pragma omp parallel for schedule(static)
            for (long i = 0; i < n; ++i) (*v)[i] += s * r[i];
          },
          value);
    }
  }

  // After every update of the fields (a law's return to its yield surface).
  void after_advance() {
    for (auto& c : components_) c->after_advance(world);
  }

  // The rates at the current state, at time t (a scheme's intermediate level); the clock
  // returns to where it was.
  void evaluate_at(double t) {
    const double t_step = world.t;
    world.t = t;
    world.rebuild_neighbours();
    evaluate_rates_();
    world.t = t_step;
  }

  // "layer: value from rate" of every level, for `geosph check --stages`.
  std::vector<std::string> describe() const {
    std::vector<std::string> out;
    for (std::size_t l = 0; l < world.layers.size(); ++l)
      if (world.integrated[l]) out.push_back(world.layers[l].name() + ": x from v (drift)");
    for (const auto& lv : levels())
      out.push_back(world.layers[lv.layer].name() + ": " + lv.value + " from " + lv.rate +
                    (lv.advance == Advance::forward ? " (forward)" : ""));
    return out;
  }

 private:
  template <class F>
  static F* same_type(const FieldRef<D>& f, const ParticleSet<D>& L, const TimeLevel& lv) {
    if (auto* p = std::get_if<F*>(&f)) return *p;
    throw std::logic_error("layer '" + L.name() + "': " + lv.value + " and " + lv.rate +
                           " (or its previous level) are fields of different types");
  }

  std::vector<std::unique_ptr<Component<D>>>& components_;
  std::function<void()> evaluate_rates_;
  mutable std::optional<std::vector<TimeLevel>> levels_;
};

// A time-stepping scheme: moves every time level over one step from the rates evaluated at
// the step's start (it may evaluate more on the way). One file each in core/schemes/.
template <int D>
class TimeScheme {
 public:
  virtual ~TimeScheme() = default;
  virtual std::string name() const = 0;
  virtual void step(Integrator<D>& in, double dt) = 0;
};

}  // namespace geosph
