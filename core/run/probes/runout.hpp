// The run-out of a deposit along a horizontal axis, two ways (REFERENCES 3 measures the
// deposit, not the one particle that strays furthest): the front of a fraction of the mass
// (the leftmost 99 %), and the end of the part at least a few particles thick; and the slope of
// the deposit's surface over its middle third, against the friction angle.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "core/free_surface.hpp"
#include "core/run/probes/probe.hpp"

namespace geosph {

// Where the leftmost `fraction` of the layer's mass ends along `axis`, plus half a spacing
// (the particle's extent), from `origin`.
template <int D>
class MassFrontProbe final : public Probe<D> {
 public:
  MassFrontProbe(std::string name, std::size_t layer, int axis, double origin, double fraction,
                 double dx)
      : Probe<D>(std::move(name)),
        layer_(layer),
        axis_(axis),
        origin_(origin),
        fraction_(fraction),
        dx_(dx) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    std::vector<std::pair<double, double>> along;  // (position, mass)
    along.reserve(L.owned());
    double total = 0.0;
    for (std::size_t i = 0; i < L.owned(); ++i) {
      along.emplace_back(L.x[i][axis_], L.m[i]);
      total += L.m[i];
    }
    if (along.empty()) return NAN;
    std::sort(along.begin(), along.end());
    double sum = 0.0;
    for (const auto& [x, m] : along) {
      sum += m;
      if (sum >= fraction_ * total * (1.0 - 1e-12)) return x + 0.5 * dx_ - origin_;
    }
    return along.back().first + 0.5 * dx_ - origin_;
  }

 private:
  std::size_t layer_;
  int axis_;
  double origin_, fraction_, dx_;
};

// The far edge of the deposit where it is still at least `min_particles` particles thick: the
// layer binned in columns one spacing wide along `axis` (and across it in 3D), counted from the
// column of the rearmost particle; the front is the end of the last of the unbroken run of
// columns holding that many.
template <int D>
class DepositFrontProbe final : public Probe<D> {
 public:
  DepositFrontProbe(std::string name, std::size_t layer, int axis, double origin, int min_particles,
                    double dx)
      : Probe<D>(std::move(name)),
        layer_(layer),
        axis_(axis),
        origin_(origin),
        min_particles_(min_particles),
        dx_(dx) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    if (L.owned() == 0) return NAN;
    // The other horizontal axis in 3D: a column is one spacing across it too.
    const int across = D == 3 ? (axis_ == 0 ? 1 : 0) : -1;
    std::map<std::pair<long, long>, int> count;
    long first = std::numeric_limits<long>::max();
    for (std::size_t i = 0; i < L.owned(); ++i) {
      const long b = static_cast<long>(std::floor((L.x[i][axis_] - origin_) / dx_));
      const long c = across >= 0 ? static_cast<long>(std::floor(L.x[i][across] / dx_)) : 0;
      ++count[{b, c}];
      first = std::min(first, b);
    }
    std::map<long, int> thickest;  // by column along the axis, the fullest one across it
    for (const auto& [key, n] : count) thickest[key.first] = std::max(thickest[key.first], n);
    long last = first - 1;
    for (long b = first;; ++b) {
      const auto it = thickest.find(b);
      if (it == thickest.end() || it->second < min_particles_) break;
      last = b;
    }
    return static_cast<double>(last + 1) * dx_;
  }

 private:
  std::size_t layer_;
  int axis_;
  double origin_;
  int min_particles_;
  double dx_;
};

// The angle (deg) of a deposit's free surface over the middle third of its extent along `axis`:
// from `origin` to the mass front of `fraction` of the layer, the free-surface height (kernel sum
// of the volumes at half the bulk's, core/free_surface.hpp) on lines a spacing apart, a least-
// squares line through them; positive where the surface falls away from the origin. In 3D the
// lines lie at `across` on the other horizontal axis. NaN with fewer than 3 lines.
template <int D>
class SurfaceSlopeProbe final : public Probe<D> {
 public:
  SurfaceSlopeProbe(std::string name, std::size_t layer, int axis, double origin, double fraction,
                    double across, double dx)
      : Probe<D>(std::move(name)),
        layer_(layer),
        axis_(axis),
        origin_(origin),
        across_(across),
        dx_(dx),
        front_("", layer, axis, origin, fraction, dx) {}
  double sample(const World<D>& w) const override {
    const double extent = front_.sample(w);
    if (!(extent > 0.0)) return NAN;
    return std::visit([&](const auto& kernel) { return fitted(w, kernel, extent); }, w.kernel);
  }

 private:
  template <class Kern>
  double fitted(const World<D>& w, const Kern& kernel, double extent) const {
    const auto& L = w.layers[layer_];
    double n = 0, sx = 0, sz = 0, sxx = 0, sxz = 0;
    for (double s = extent / 3.0; s <= 2.0 * extent / 3.0 + 1e-12; s += dx_) {
      Vec<D - 1> a = Vec<D - 1>::Constant(across_);
      a[axis_] = origin_ + s;
      const double z = free_surface_height<D>(L, nullptr, kernel, a, dx_);
      if (std::isnan(z)) continue;
      n += 1, sx += s, sz += z, sxx += s * s, sxz += s * z;
    }
    const double det = n * sxx - sx * sx;
    if (n < 3 || !(det > 0.0)) return NAN;
    const double slope = (n * sxz - sx * sz) / det;
    return -std::atan(slope) * 180.0 / std::numbers::pi;
  }

  std::size_t layer_;
  int axis_;
  double origin_, across_, dx_;
  MassFrontProbe<D> front_;
};

}  // namespace geosph
