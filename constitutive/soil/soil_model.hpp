// A soil constitutive law: advances the stress of a batch of material points from the strain
// rate and spin (Jaumann rate, tension positive). One virtual call per batch, the loop over the
// batch's points inside the law; the layer hands out batches of a few dozen points from its
// threads, so a law is written serially. State variables are declared by name and kept by the
// layer.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/config.hpp"
#include "core/registry.hpp"
#include "core/vec.hpp"

namespace geosph {

// One batch of material points; every span has size() entries.
struct SoilPoints {
  std::span<Mat3> stress;             // Cauchy stress, tension positive; 3x3 also in plane strain
  std::span<const Mat3> strain_rate;  // (L + L^T) / 2, L_ab = dv_a/dx_b; zz = 0 in plane strain
  std::span<const Mat3> spin;         // (L - L^T) / 2
  std::span<double* const> state;     // state[k][i]: state_variables()[k] at point i
  std::size_t size() const { return stress.size(); }
};

// Where a law writes the rates of a batch: the stress rate and state[k][i], as in SoilPoints.
struct SoilPointRates {
  std::span<Mat3> stress;
  std::span<double* const> state;
};

class SoilModel {
 public:
  virtual ~SoilModel() = default;
  virtual std::vector<std::string> state_variables() const { return {}; }
  // Stress rate (Jaumann part included) and state-variable rates at the current stress.
  virtual void rates(const SoilPoints& points, const SoilPointRates& out) const = 0;
  // Returns stresses that an explicit step left outside the admissible set (yield surface). It
  // reads the stress and the state only: the strain rate and spin spans may be empty.
  virtual void correct(const SoilPoints&) const {}
  // Strength reduction: the strength parameters by name (as the case names them), and a copy of
  // the law with its strength divided by a factor (c / F and tan(phi) / F; s_u / F); null where
  // the law has no strength to reduce.
  virtual std::vector<std::pair<std::string, double>> strength() const { return {}; }
  virtual std::unique_ptr<SoilModel> strength_reduced(double /*factor*/) const { return nullptr; }
  // One forward-Euler step over dt, then the correction (unit tests and small drivers).
  void update(const SoilPoints& points, double dt) const {
    const std::size_t n = points.size(), k_count = points.state.size();
    std::vector<Mat3> rate(n);
    std::vector<double> state_rate(k_count * n, 0.0);
    std::vector<double*> state_out(k_count);
    for (std::size_t k = 0; k < k_count; ++k) state_out[k] = state_rate.data() + k * n;
    rates(points, {rate, state_out});
    for (std::size_t i = 0; i < n; ++i) points.stress[i] += dt * rate[i];
    for (std::size_t k = 0; k < k_count; ++k)
      for (std::size_t i = 0; i < n; ++i) points.state[k][i] += dt * state_out[k][i];
    correct(points);
  }
  virtual double bulk_modulus() const = 0;
  virtual double shear_modulus() const = 0;
  // Constrained (oedometric) modulus K + 4G/3: the P-wave speed is sqrt(of it / rho).
  double p_wave_modulus() const { return bulk_modulus() + 4.0 * shear_modulus() / 3.0; }
};

// Objective (Jaumann) part of the stress rate: w sigma - sigma w.
inline Mat3 jaumann_rotation(const Mat3& sigma, const Mat3& spin) {
  return spin * sigma - sigma * spin;
}

inline Mat3 deviator(const Mat3& m) {
  return m - m.trace() / 3.0 * Mat3::Identity();
}

// sqrt(J2) of a stress, J2 = s:s / 2.
inline double sqrt_j2(const Mat3& sigma) {
  const Mat3 s = deviator(sigma);
  return std::sqrt(0.5 * (s.array() * s.array()).sum());
}

using SoilModelRegistry = Registry<std::unique_ptr<SoilModel>, const Config&>;

// linear_elastic, drucker_prager.
void register_soil_models(SoilModelRegistry& registry);

}  // namespace geosph
