// A reservoir whose free-surface level is held at a target, fixed or following a table of level
// against time (a head ramp): between steps it adds water particles on top of the lowest columns
// of its zone, or takes the top particle off the highest, until the level is within half a
// particle's volume over the zone's area of the target. The level is the free surface of
// core/free_surface.hpp (where the kernel sum of the water's volume falls to half the bulk's),
// averaged over the zone's columns: what a level probe reads, and unlike a count of particle
// volumes blind to a drift of the water's density. New particles are placed by the fluid's phase
// (every field set, at the free surface's zero pressure) with the zone's mean velocity.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "boundaries/flow_boundary_model.hpp"
#include "core/free_surface.hpp"
#include "core/piecewise_linear.hpp"
#include "core/simulation.hpp"

namespace geosph {

template <int D>
class Reservoir final : public FlowBoundary<D> {
 public:
  // lo, hi: the zone (its horizontal extent whole spacings, its top above any level asked for).
  // tolerance: how far (m) the level may stray from the target before water is added or taken
  // off; then as much as brings it back within half a particle's volume over the zone's area.
  Reservoir(std::string name, std::size_t layer, Vec<D> lo, Vec<D> hi, PiecewiseLinear target,
            double dx, double tolerance = 0.0)
      : name_(std::move(name)),
        layer_(layer),
        lo_(lo),
        hi_(hi),
        target_(std::move(target)),
        dx_(dx) {
    area_ = 1.0;
    columns_ = 1;
    for (int d = 0; d + 1 < D; ++d) {
      area_ *= hi_[d] - lo_[d];
      per_axis_[d] = std::max(1L, std::lround((hi_[d] - lo_[d]) / dx_));
      columns_ *= static_cast<std::size_t>(per_axis_[d]);
    }
    particle_volume_ = std::pow(dx_, D);
    band_ = std::max(0.5, tolerance * area_ / particle_volume_);
  }

  std::string name() const override { return name_; }
  double target(double t) const { return target_.at(t); }

  void exchange(const World<D>& w, ParticleChanges<D>& ch) override {
    const auto& L = w.layers[layer_];
    // The zone's particles (and those within a kernel of it); per column its top particle.
    const double support = kernel_support(w.kernel);
    near_.clear();
    std::vector<double> top(columns_, lo_[D - 1] - 0.5 * dx_);
    std::vector<std::size_t> top_index(columns_, kNone);
    double volume = 0.0;
    Vec<D> momentum = Vec<D>::Zero();
    for (std::size_t i = 0; i < L.owned(); ++i) {
      bool close = L.x[i][D - 1] >= lo_[D - 1] - support && L.x[i][D - 1] <= hi_[D - 1];
      for (int d = 0; d + 1 < D; ++d)
        close = close && L.x[i][d] > lo_[d] - support && L.x[i][d] < hi_[d] + support;
      if (!close) continue;
      near_.push_back(i);
      const std::size_t c = column_of(L.x[i]);
      if (c == kNone || L.x[i][D - 1] < lo_[D - 1]) continue;
      const double vol = L.m[i] / L.rho[i];
      volume += vol;
      momentum += vol * L.v[i];
      if (L.x[i][D - 1] > top[c]) {
        top[c] = L.x[i][D - 1];
        top_index[c] = i;
      }
    }
    const double level = level_among(w, near_, surface_);
    // In particles: once the level strays past the band (at least half a particle), add or
    // remove what brings it back within half a particle.
    const double deficit = (target_.at(w.t) - level) * area_ / particle_volume_;
    std::vector<std::size_t> order(columns_);
    std::iota(order.begin(), order.end(), std::size_t{0});
    if (deficit > band_) {
      const auto n =
          std::min<std::size_t>(columns_, static_cast<std::size_t>(std::ceil(deficit - 0.5)));
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return top[a] < top[b]; });
      const Vec<D> v = volume > 0.0 ? Vec<D>(momentum / volume) : Vec<D>::Zero();
      for (std::size_t k = 0; k < n; ++k) {
        // On the column's top particle; but where that lies deep under the column's free
        // surface (its water has drifted a little over its edge, against a wall, leaving a
        // particle low down), half a spacing over the surface, not inside the water.
        Vec<D> x = column_centre(order[k]);
        const double on_top = top[order[k]] + dx_, surface = surface_[order[k]];
        x[D - 1] = on_top < surface - 0.5 * dx_ ? surface + 0.5 * dx_ : on_top;
        if (x[D - 1] > hi_[D - 1]) {
          std::ostringstream os;
          os << "reservoir '" << name_ << "' at t = " << w.t << " s: its zone is full up to "
             << hi_[D - 1] << " m and the level " << level << " m is still below the target "
             << target_.at(w.t) << " m (raise the zone's max)";
          throw SimulationError(os.str());
        }
        ch.add(layer_, {x, v, x[D - 1]});
        let_in_ += particle_volume_;
      }
    } else if (deficit < -band_) {
      const auto n =
          std::min<std::size_t>(columns_, static_cast<std::size_t>(std::ceil(-deficit - 0.5)));
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return top[a] > top[b]; });
      for (std::size_t k = 0; k < n && top_index[order[k]] != kNone; ++k) {
        const std::size_t i = top_index[order[k]];
        ch.remove(layer_, i);
        let_out_ += L.m[i] / L.rho[i];
      }
    }
  }

  // Volumes (m^3; m^2 per metre in 2D) of the water let in and taken out.
  std::map<std::string, double> totals() const override {
    return {{"inflow_volume", let_in_}, {"outflow_volume", let_out_}};
  }
  void save_state(StateMap& s) const override { s["reservoir." + name_] = {let_in_, let_out_}; }
  void load_state(const StateMap& s) override {
    const auto it = s.find("reservoir." + name_);
    if (it != s.end() && it->second.size() == 2) {
      let_in_ = it->second[0];
      let_out_ = it->second[1];
    }
  }

 private:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

  std::size_t column_of(const Vec<D>& x) const {
    std::size_t c = 0;
    for (int d = 0; d + 1 < D; ++d) {
      const long k = static_cast<long>(std::floor((x[d] - lo_[d]) / dx_));
      if (k < 0 || k >= per_axis_[d]) return kNone;
      c = c * static_cast<std::size_t>(per_axis_[d]) + static_cast<std::size_t>(k);
    }
    return c;
  }
  Vec<D> column_centre(std::size_t c) const {
    Vec<D> x = Vec<D>::Zero();
    for (int d = D - 2; d >= 0; --d) {
      const auto n = static_cast<std::size_t>(per_axis_[d]);
      x[d] = lo_[d] + (static_cast<double>(c % n) + 0.5) * dx_;
      c /= n;
    }
    return x;
  }
  // The free surface averaged over the zone's columns, from the particles `among`; each
  // column's into `surface`.
  double level_among(const World<D>& w, const std::vector<std::size_t>& among,
                     std::vector<double>& surface) const {
    surface.resize(columns_);
    return std::visit(
        [&](const auto& kernel) {
          double sum = 0.0;
          for (std::size_t c = 0; c < columns_; ++c) {
            const Vec<D> x = column_centre(c);
            const double z = free_surface_height<D>(w.layers[layer_], &among, kernel,
                                                    x.template head<D - 1>(), dx_);
            surface[c] = std::isnan(z) ? lo_[D - 1] : z;
            sum += surface[c];
          }
          return sum / static_cast<double>(columns_);
        },
        w.kernel);
  }

  std::string name_;
  std::size_t layer_;
  Vec<D> lo_, hi_;
  PiecewiseLinear target_;
  double dx_, band_ = 0.5, area_ = 1.0, particle_volume_ = 0.0;  // band_: in particles
  std::array<long, 3> per_axis_{1, 1, 1};
  std::size_t columns_ = 1;
  double let_in_ = 0.0, let_out_ = 0.0;
  std::vector<std::size_t> near_;  // a step's scratch
  std::vector<double> surface_;    // each column's free surface, a step's scratch
};

}  // namespace geosph
