// The built-in probes. Vertical is the last axis (y in 2D, z in 3D).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <utility>
#include <variant>
#include <vector>

#include "core/free_surface.hpp"
#include "core/run/probes/probe.hpp"

namespace geosph {

// The free-surface height (core/free_surface.hpp) on a vertical line, averaged over lines at
// most dx/2 apart across a band when one is given.
template <int D>
class SurfaceHeightProbe final : public Probe<D> {
 public:
  SurfaceHeightProbe(std::string name, std::size_t layer, Vec<D - 1> at, double band, double dx)
      : Probe<D>(std::move(name)), layer_(layer), at_(at), band_(band), dx_(dx) {}
  double sample(const World<D>& w) const override {
    return std::visit([&](const auto& kernel) { return averaged(w, kernel); }, w.kernel);
  }

 private:
  template <class Kern>
  double averaged(const World<D>& w, const Kern& kernel) const {
    const int per_side = band_ > 0.0 ? static_cast<int>(std::ceil(band_ / dx_)) : 0;
    const double step = per_side > 0 ? band_ / (2.0 * per_side) : 0.0;
    int lines = 1;
    for (int d = 0; d < D - 1; ++d) lines *= 2 * per_side + 1;
    double sum = 0.0;
    int found = 0;
    for (int k = 0; k < lines; ++k) {
      Vec<D - 1> a = at_;
      for (int d = 0, rest = k; d < D - 1; ++d, rest /= 2 * per_side + 1)
        a[d] += step * (rest % (2 * per_side + 1) - per_side);
      const double level = at_line(w, kernel, a);
      if (std::isnan(level)) continue;
      sum += level;
      ++found;
    }
    return found ? sum / found : std::numeric_limits<double>::quiet_NaN();
  }

  template <class Kern>
  double at_line(const World<D>& w, const Kern& kernel, const Vec<D - 1>& a) const {
    return free_surface_height<D>(w.layers[layer_], nullptr, kernel, a, dx_);
  }

  std::size_t layer_;
  Vec<D - 1> at_;
  double band_, dx_;
};

// Furthest extent of a layer along an axis, measured from an origin (dam-break front).
template <int D>
class FrontProbe final : public Probe<D> {
 public:
  FrontProbe(std::string name, std::size_t layer, int axis, double origin, double dx)
      : Probe<D>(std::move(name)), layer_(layer), axis_(axis), origin_(origin), dx_(dx) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    double front = std::numeric_limits<double>::lowest();
    for (std::size_t i = 0; i < L.owned(); ++i) front = std::max(front, L.x[i][axis_]);
    return front + 0.5 * dx_ - origin_;
  }

 private:
  std::size_t layer_;
  int axis_;
  double origin_, dx_;
};

// Shepard-interpolated pressure of a layer at a point.
template <int D>
class PressureProbe final : public Probe<D> {
 public:
  PressureProbe(std::string name, std::size_t layer, Vec<D> at)
      : Probe<D>(std::move(name)), layer_(layer), at_(at) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    double sw = 0.0, spw = 0.0;
    std::visit(
        [&](const auto& k) {
          w.neighbours.visit(at_, layer_, L.x, [&](std::uint32_t j, const Vec<D>&, double r2) {
            const double wv = k.w(std::sqrt(r2)) * L.m[j] / L.rho[j];
            sw += wv;
            spw += wv * L.p[j];
          });
        },
        w.kernel);
    return sw > 0.0 ? spw / sw : 0.0;
  }

 private:
  std::size_t layer_;
  Vec<D> at_;
};

// The kernel sum of a layer's particle volumes at a point, sum_j (m_j / rho_j) W: 1 inside a
// layer whose volumes tile its space, below 1 where the particles are denser than their volumes
// say (a density carried off by diffusion, not by motion), about 1/2 at a free surface.
template <int D>
double kernel_volume_sum(const World<D>& w, std::size_t layer, const Vec<D>& at) {
  const auto& L = w.layers[layer];
  double sum = 0.0;
  std::visit(
      [&](const auto& k) {
        w.neighbours.visit(at, layer, L.x, [&](std::uint32_t j, const Vec<D>&, double r2) {
          sum += k.w(std::sqrt(r2)) * L.m[j] / L.rho[j];
        });
      },
      w.kernel);
  return sum;
}

template <int D>
class KernelSumProbe final : public Probe<D> {
 public:
  KernelSumProbe(std::string name, std::size_t layer, Vec<D> at)
      : Probe<D>(std::move(name)), layer_(layer), at_(at) {}
  double sample(const World<D>& w) const override { return kernel_volume_sum(w, layer_, at_); }

 private:
  std::size_t layer_;
  Vec<D> at_;
};

// Normalised L2 error of the particle pressures against rho g (H - z).
template <int D>
class HydrostaticErrorProbe final : public Probe<D> {
 public:
  HydrostaticErrorProbe(std::string name, std::size_t layer, double surface, double density)
      : Probe<D>(std::move(name)), layer_(layer), surface_(surface), density_(density) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    const double g = w.gravity.norm();
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < L.owned(); ++i) {
      const double exact = density_ * g * (surface_ - L.x[i][D - 1]);
      num += (L.p[i] - exact) * (L.p[i] - exact);
      den += exact * exact;
    }
    return den > 0.0 ? std::sqrt(num / den) : 0.0;
  }

 private:
  std::size_t layer_;
  double surface_, density_;
};

// Volume of a layer, sum of m / rho.
template <int D>
class VolumeProbe final : public Probe<D> {
 public:
  VolumeProbe(std::string name, std::size_t layer) : Probe<D>(std::move(name)), layer_(layer) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    double v = 0.0;
    for (std::size_t i = 0; i < L.owned(); ++i) v += L.m[i] / L.rho[i];
    return v;
  }

 private:
  std::size_t layer_;
};

// Largest relative density deviation from a reference density.
template <int D>
class DensityVariationProbe final : public Probe<D> {
 public:
  DensityVariationProbe(std::string name, std::size_t layer, double density)
      : Probe<D>(std::move(name)), layer_(layer), density_(density) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    double dev = 0.0;
    for (std::size_t i = 0; i < L.owned(); ++i)
      dev = std::max(dev, std::fabs(L.rho[i] / density_ - 1.0));
    return dev;
  }

 private:
  std::size_t layer_;
  double density_;
};

}  // namespace geosph

namespace geosph {

// Number of particles of a layer outside a box (e.g. the tank): any is a leak through a wall.
// Displacement magnitude of a layer carrying a `displacement` field: the largest over the layer,
// or that of the particle that started nearest a point (crest, toe).
template <int D>
class DisplacementProbe final : public Probe<D> {
 public:
  DisplacementProbe(std::string name, std::size_t layer, std::int64_t id)
      : Probe<D>(std::move(name)), layer_(layer), id_(id) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    const auto& u = L.vector("displacement");
    double m = 0.0;
    for (std::size_t i = 0; i < L.owned(); ++i)
      if (id_ < 0 || L.id[i] == id_) m = std::max(m, u[i].norm());
    return m;
  }

 private:
  std::size_t layer_;
  std::int64_t id_;  // -1: the whole layer
};

// Angle to the horizontal of the boundary of the undisturbed zone (|u| below a threshold), as
// seen from the side the material slides to: for each band of initial heights the undisturbed
// particle furthest along `direction`, then a least-squares line through those points.
template <int D>
class FailureLineAngleProbe final : public Probe<D> {
 public:
  FailureLineAngleProbe(std::string name, std::size_t layer, int axis, double direction,
                        double from, double to, double threshold, double dx)
      : Probe<D>(std::move(name)),
        layer_(layer),
        axis_(axis),
        direction_(direction),
        from_(from),
        to_(to),
        threshold_(threshold),
        dx_(dx) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    const auto& u = L.vector("displacement");
    const std::size_t bands =
        static_cast<std::size_t>(std::max(1.0, std::floor((to_ - from_) / dx_)));
    std::vector<double> edge(bands, std::numeric_limits<double>::lowest());
    for (std::size_t i = 0; i < L.owned(); ++i) {
      if (u[i].norm() >= threshold_) continue;
      const Vec<D> x0 = L.x[i] - u[i];
      const double z = x0[D - 1];
      if (z < from_ || z >= to_) continue;
      const auto b = std::min(bands - 1, static_cast<std::size_t>((z - from_) / dx_));
      edge[b] = std::max(edge[b], direction_ * x0[axis_]);
    }
    double n = 0, sx = 0, sz = 0, sxx = 0, sxz = 0;
    for (std::size_t b = 0; b < bands; ++b) {
      if (edge[b] == std::numeric_limits<double>::lowest()) continue;
      const double z = from_ + (static_cast<double>(b) + 0.5) * dx_, x = edge[b];
      n += 1;
      sx += x;
      sz += z;
      sxx += x * x;
      sxz += x * z;
    }
    const double var = n * sxx - sx * sx;
    if (n < 2 || var <= 0.0) return 90.0;            // a vertical boundary (or none found)
    const double slope = (n * sxz - sx * sz) / var;  // dz / d(distance along direction)
    return std::atan(std::fabs(slope)) * 180.0 / std::numbers::pi;
  }

 private:
  std::size_t layer_;
  int axis_;
  double direction_, from_, to_, threshold_, dx_;
};

// Largest value of a named scalar field of a layer (plastic strain, ...), over the layer or
// over the particles inside a box (the toe of a slope).
template <int D>
class FieldMaximumProbe final : public Probe<D> {
 public:
  FieldMaximumProbe(std::string name, std::size_t layer, std::string field, Vec<D> lo, Vec<D> hi)
      : Probe<D>(std::move(name)), layer_(layer), field_(std::move(field)), lo_(lo), hi_(hi) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    const auto& f = L.scalar(field_);
    double m = 0.0;
    bool any = false;
    for (std::size_t i = 0; i < L.owned(); ++i) {
      if (!inside_box<D>(L.x[i], lo_, hi_)) continue;
      m = any ? std::max(m, f[i]) : f[i];
      any = true;
    }
    return m;
  }

 private:
  std::size_t layer_;
  std::string field_;
  Vec<D> lo_, hi_;
};

// Sum V f and sum V over a layer's particles inside a box, V = m / rho.
template <int D>
std::pair<double, double> volume_sums(const ParticleSet<D>& L, const std::vector<double>& f,
                                      const Vec<D>& lo, const Vec<D>& hi) {
  double sum = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < L.owned(); ++i) {
    if (!inside_box<D>(L.x[i], lo, hi)) continue;
    const double v = L.m[i] / L.rho[i];
    sum += v * f[i];
    volume += v;
  }
  return {sum, volume};
}

// Volume-weighted mean of a named scalar field over a layer or a box of it, sum V f / sum V with
// V = m / rho (the mean pore pressure of a consolidating layer: U = 1 - mean / u0).
template <int D>
class FieldMeanProbe final : public Probe<D> {
 public:
  FieldMeanProbe(std::string name, std::size_t layer, std::string field, Vec<D> lo, Vec<D> hi)
      : Probe<D>(std::move(name)), layer_(layer), field_(std::move(field)), lo_(lo), hi_(hi) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    const auto [sum, volume] = volume_sums<D>(L, L.scalar(field_), lo_, hi_);
    return volume > 0.0 ? sum / volume : 0.0;
  }

 private:
  std::size_t layer_;
  std::string field_;
  Vec<D> lo_, hi_;
};

// Volume integral of a scalar field over a box, sum of f m / rho, over an area where one is
// given (the water stored in a soil column as a depth: its water content over the column's
// cross-section).
template <int D>
class FieldIntegralProbe final : public Probe<D> {
 public:
  FieldIntegralProbe(std::string name, std::size_t layer, std::string field, Vec<D> lo, Vec<D> hi,
                     double area)
      : Probe<D>(std::move(name)),
        layer_(layer),
        field_(std::move(field)),
        lo_(lo),
        hi_(hi),
        area_(area) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    return volume_sums<D>(L, L.scalar(field_), lo_, hi_).first / area_;
  }

 private:
  std::size_t layer_;
  std::string field_;
  Vec<D> lo_, hi_;
  double area_;
};

// Volume-weighted mean of one component of a layer's stress tensor over a box (a soil's
// effective stress: the vertical one on Terzaghi's prism beside a sheet pile), Pa, tension
// positive.
template <int D>
class StressMeanProbe final : public Probe<D> {
 public:
  StressMeanProbe(std::string name, std::size_t layer, int row, int column, Vec<D> lo, Vec<D> hi)
      : Probe<D>(std::move(name)), layer_(layer), row_(row), column_(column), lo_(lo), hi_(hi) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    const auto& stress = L.tensor("stress");
    double sum = 0.0, volume = 0.0;
    for (std::size_t i = 0; i < L.owned(); ++i) {
      if (!inside_box<D>(L.x[i], lo_, hi_)) continue;
      const double v = L.m[i] / L.rho[i];
      sum += v * stress[i](row_, column_);
      volume += v;
    }
    return volume > 0.0 ? sum / volume : 0.0;
  }

 private:
  std::size_t layer_;
  int row_, column_;
  Vec<D> lo_, hi_;
};

// Darcy flux of a fluid layer through a box along the vertical axis (upward positive), m/s:
// q = sum V_i n_i (v_i - v_s) / sum V_i over the layer's particles in the box, V = m / rho the
// mixture volume, n the porosity where the layer carries it (1 otherwise), v_s the
// volume-weighted mean velocity of the solid layer in the box when one is named (else 0).
template <int D>
class DarcyFluxProbe final : public Probe<D> {
 public:
  static constexpr std::size_t kNoSolid = static_cast<std::size_t>(-1);
  // The flux along `axis` (the vertical by default); a discharge is the sum over the box per unit
  // of its length along the axis: the volume crossing a section per unit time (m^2/s in 2D).
  DarcyFluxProbe(std::string name, std::size_t layer, Vec<D> lo, Vec<D> hi,
                 std::size_t solid = kNoSolid, int axis = D - 1, bool discharge = false)
      : Probe<D>(std::move(name)),
        layer_(layer),
        solid_(solid),
        axis_(axis),
        discharge_(discharge),
        lo_(lo),
        hi_(hi) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    const double* n = L.has_scalar(kPorosity) ? L.scalar(kPorosity).data() : nullptr;
    const double v_solid = solid_ == kNoSolid ? 0.0 : mean_velocity(w.layers[solid_]);
    double q = 0.0, volume = 0.0;
    for (std::size_t i = 0; i < L.owned(); ++i) {
      if (!inside_box<D>(L.x[i], lo_, hi_)) continue;
      const double vol = L.m[i] / L.rho[i];
      q += vol * (n ? n[i] : 1.0) * (L.v[i][axis_] - v_solid);
      volume += vol;
    }
    if (discharge_) return q / (hi_[axis_] - lo_[axis_]);
    return volume > 0.0 ? q / volume : 0.0;
  }

 private:
  double mean_velocity(const ParticleSet<D>& S) const {
    double v = 0.0, volume = 0.0;
    for (std::size_t i = 0; i < S.owned(); ++i) {
      if (!inside_box<D>(S.x[i], lo_, hi_)) continue;
      const double vol = S.m[i] / S.rho[i];
      v += vol * S.v[i][axis_];
      volume += vol;
    }
    return volume > 0.0 ? v / volume : 0.0;
  }

  std::size_t layer_, solid_;
  int axis_;
  bool discharge_;
  Vec<D> lo_, hi_;
};

// Piezometric head of a fluid layer over a box: the volume-weighted mean of p / (rho_w g) + z
// (m), z the height along -gravity, rho_w the reference density: a piezometer whose reading is
// averaged across the box, so that the particles' pressure noise at one point does not decide it.
template <int D>
class HeadProbe final : public Probe<D> {
 public:
  HeadProbe(std::string name, std::size_t layer, Vec<D> lo, Vec<D> hi, double specific_weight,
            Vec<D> up)
      : Probe<D>(std::move(name)),
        layer_(layer),
        lo_(lo),
        hi_(hi),
        specific_weight_(specific_weight),
        up_(up) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    double head = 0.0, volume = 0.0;
    for (std::size_t i = 0; i < L.owned(); ++i) {
      if (!inside_box<D>(L.x[i], lo_, hi_)) continue;
      const double vol = L.m[i] / L.rho[i];
      head += vol * (L.p[i] / specific_weight_ + L.x[i].dot(up_));
      volume += vol;
    }
    return volume > 0.0 ? head / volume : NAN;
  }

 private:
  std::size_t layer_;
  Vec<D> lo_, hi_;
  double specific_weight_;  // rho_w g, N/m^3
  Vec<D> up_;               // unit vector against gravity
};

template <int D>
class OutsideCountProbe final : public Probe<D> {
 public:
  OutsideCountProbe(std::string name, std::size_t layer, Vec<D> lo, Vec<D> hi)
      : Probe<D>(std::move(name)), layer_(layer), lo_(lo), hi_(hi) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    double n = 0;
    for (std::size_t i = 0; i < L.owned(); ++i)
      if (!inside_box<D>(L.x[i], lo_, hi_)) n += 1;
    return n;
  }

 private:
  std::size_t layer_;
  Vec<D> lo_, hi_;
};

}  // namespace geosph

namespace geosph {

// Normalised L2 error of a layer's stress against the geostatic state
// sigma_v = -rho g (H - z), sigma_h = K0 sigma_v (tension positive).
template <int D>
class GeostaticErrorProbe final : public Probe<D> {
 public:
  GeostaticErrorProbe(std::string name, std::size_t layer, double surface, double density,
                      double k0, bool vertical)
      : Probe<D>(std::move(name)),
        layer_(layer),
        surface_(surface),
        density_(density),
        k0_(k0),
        vertical_(vertical) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    const auto& sigma = L.tensor("stress");
    const double g = w.gravity.norm();
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < L.owned(); ++i) {
      const double sv = -density_ * g * (surface_ - L.x[i][D - 1]);
      const double exact = vertical_ ? sv : k0_ * sv;
      const double got = vertical_ ? sigma[i](D - 1, D - 1) : sigma[i](0, 0);
      num += (got - exact) * (got - exact);
      den += exact * exact;
    }
    return den > 0.0 ? std::sqrt(num / den) : 0.0;
  }

 private:
  std::size_t layer_;
  double surface_, density_, k0_;
  bool vertical_;
};

// Normalised L2 error of a porous layer's vertical total stress sigma'_v - p_w (its stress less
// the pore pressure a coupling interpolates to it) against a target, over the particles in a
// box: after a surface load q, -q everywhere (Terzaghi).
template <int D>
class TotalStressErrorProbe final : public Probe<D> {
 public:
  TotalStressErrorProbe(std::string name, std::size_t layer, double target, const Vec<D>& lo,
                        const Vec<D>& hi)
      : Probe<D>(std::move(name)), layer_(layer), target_(target), lo_(lo), hi_(hi) {}
  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    const auto& sigma = L.tensor("stress");
    const auto& pore = L.scalar("pore_pressure");
    double num = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < L.owned(); ++i) {
      if (!inside_box<D>(L.x[i], lo_, hi_)) continue;
      const double e = sigma[i](D - 1, D - 1) - pore[i] - target_;
      num += e * e;
      ++n;
    }
    return n > 0 ? std::sqrt(num / static_cast<double>(n)) / std::fabs(target_) : 0.0;
  }

 private:
  std::size_t layer_;
  double target_;
  Vec<D> lo_, hi_;
};

}  // namespace geosph
