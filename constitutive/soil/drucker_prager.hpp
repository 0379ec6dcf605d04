// Drucker-Prager elastic-perfectly-plastic soil (REFERENCES.md section 3), plane strain:
// f = sqrt(J2) + alpha_phi I1 - k_c, potential g = sqrt(J2) + alpha_psi I1 (dilatancy psi),
// constants matched to Mohr-Coulomb at plane-strain failure (default) or the seed paper's
// (exact only for psi = phi). After each update: tension cracking, then a return to the cone.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "constitutive/soil/linear_elastic.hpp"

namespace geosph {

class DruckerPrager final : public SoilModel {
 public:
  enum class Matching { mohr_coulomb_plane_strain, seed_paper };

  DruckerPrager(double young, double poisson, double cohesion, double friction_deg,
                double dilatancy_deg, Matching matching)
      : k_(young / (3.0 * (1.0 - 2.0 * poisson))),
        g_(young / (2.0 * (1.0 + poisson))),
        young_(young),
        poisson_(poisson),
        cohesion_(cohesion),
        friction_deg_(friction_deg),
        dilatancy_deg_(dilatancy_deg),
        matching_(matching) {
    const double phi = friction_deg * std::numbers::pi / 180.0,
                 psi = dilatancy_deg * std::numbers::pi / 180.0;
    const double tpsi = std::tan(psi), tphi = std::tan(phi);
    alpha_psi_ = tpsi / std::sqrt(9.0 + 12.0 * tpsi * tpsi);
    if (matching == Matching::seed_paper) {
      alpha_phi_ = tphi / std::sqrt(9.0 + 12.0 * tphi * tphi);
      k_c_ = 3.0 * cohesion / std::sqrt(9.0 + 12.0 * tphi * tphi);
    } else {
      const double root = std::sqrt(1.0 - 3.0 * alpha_psi_ * alpha_psi_);
      alpha_phi_ = std::sin(phi) / (3.0 * (root + alpha_psi_ * std::sin(phi)));
      k_c_ = cohesion * std::cos(phi) * (1.0 - 3.0 * alpha_phi_ * alpha_psi_) / root;
    }
  }

  static std::vector<ParamSpec> parameters() {
    return {{"young_modulus", "Pa", NAN, 0.0, 1e13, "E", true},
            {"poisson_ratio", "-", 0.3, -0.999, 0.4999, "nu, in (-1, 0.5)", false},
            {"cohesion", "Pa", 0.0, 0.0, 1e12, "c"},
            {"friction_angle", "deg", NAN, 0.0, 89.999, "phi, in [0, 90)"},
            {"dilatancy_angle", "deg", 0.0, 0.0, 89.999, "psi, in [0, phi]"},
            ParamSpec::choice("matching", {"mohr_coulomb_plane_strain", "seed_paper"},
                              "mohr_coulomb_plane_strain", "how alpha and k follow c and phi")};
  }

  std::vector<std::string> state_variables() const override { return {"plastic_strain"}; }

  std::vector<std::pair<std::string, double>> strength() const override {
    return {{"cohesion", cohesion_}, {"friction_angle", friction_deg_}};
  }
  // c / F and atan(tan(phi) / F); the dilatancy angle stays, at most the reduced phi, but an
  // associated law stays associated at any factor: below 1 a kept psi would make it
  // non-associated, and a strip held to simple shear (an infinite slope) then fails at Davis's
  // tan(phi*) = sin(phi) cos(psi) / (1 - sin(phi) sin(psi)), not at the limit-equilibrium factor.
  std::unique_ptr<SoilModel> strength_reduced(double factor) const override {
    const double rad = std::numbers::pi / 180.0;
    const double phi = std::atan(std::tan(friction_deg_ * rad) / factor) / rad;
    const double psi = dilatancy_deg_ >= friction_deg_ ? phi : std::min(dilatancy_deg_, phi);
    return std::make_unique<DruckerPrager>(young_, poisson_, cohesion_ / factor, phi, psi,
                                           matching_);
  }
  double bulk_modulus() const override { return k_; }
  double shear_modulus() const override { return g_; }
  double alpha_phi() const { return alpha_phi_; }
  double alpha_psi() const { return alpha_psi_; }
  double k_c() const { return k_c_; }
  double yield(const Mat3& s) const { return sqrt_j2(s) + alpha_phi_ * s.trace() - k_c_; }

  void rates(const SoilPoints& pts, const SoilPointRates& out) const override {
    // Equivalent plastic strain rate per unit multiplier: sqrt(2/3 dg:dg), dg = alpha_psi I + s/(2
    // sqrt J2).
    const double eq = std::sqrt(2.0 / 3.0 * (3.0 * alpha_psi_ * alpha_psi_ + 0.5));
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Mat3& sigma = pts.stress[i];
      const Mat3& de = pts.strain_rate[i];
      Mat3 r = jaumann_rotation(sigma, pts.spin[i]) + LinearElastic::elastic_rate(de, k_, g_);
      const double lambda = plastic_multiplier(sigma, de);
      if (lambda > 0.0)
        r -= lambda *
             (3.0 * k_ * alpha_psi_ * Mat3::Identity() + g_ / sqrt_j2(sigma) * deviator(sigma));
      out.stress[i] = r;
      out.state[0][i] = lambda * eq;
    }
  }

  void correct(const SoilPoints& pts) const override {
    for (std::size_t i = 0; i < pts.size(); ++i) pts.stress[i] = corrected(pts.stress[i]);
  }

  // lambda_dot at yield, only when positive; zero inside the cone.
  double plastic_multiplier(const Mat3& sigma, const Mat3& de) const {
    const double sj2 = sqrt_j2(sigma);
    if (sj2 <= 0.0 || yield(sigma) < -1e-10 * (k_c_ + sj2 + std::fabs(alpha_phi_ * sigma.trace())))
      return 0.0;
    const Mat3 s = deviator(sigma);
    const double l =
        (3.0 * alpha_phi_ * k_ * de.trace() + g_ / sj2 * (s.array() * de.array()).sum()) /
        (9.0 * alpha_phi_ * alpha_psi_ * k_ + g_);
    return l > 0.0 ? l : 0.0;
  }

  // Tension cracking (I1 back to the apex k_c / alpha_phi), then back to the cone along the flow
  // rule: sigma - dl (3 K alpha_psi I + G s / sqrt J2), along which f falls linearly, so dl =
  // f / (G + 9 K alpha_phi alpha_psi); with psi = 0 that scales the deviator at a fixed I1, and a
  // return past the apex ends on it. (Scaling at a fixed I1 whatever psi, as before, made a
  // dilatant law flow as a non-dilatant one whenever it drifted: an associated infinite slope at
  // tan b = 1.84 and phi = 66.8 deg slid at a factor of 1.0 against the limit's 1.27.)
  Mat3 corrected(Mat3 sigma) const {
    const double i1 = sigma.trace();
    if (alpha_phi_ > 0.0 && -alpha_phi_ * i1 + k_c_ < 0.0)
      sigma -= (i1 - k_c_ / alpha_phi_) / 3.0 * Mat3::Identity();
    const double strength = -alpha_phi_ * sigma.trace() + k_c_;
    const double sj2 = sqrt_j2(sigma);
    if (!(sj2 > strength && sj2 > 0.0)) return sigma;
    if (alpha_psi_ == 0.0) {  // the same return, in the form that keeps psi = 0 runs bit for bit
      const double mean = sigma.trace() / 3.0;
      return std::max(strength, 0.0) / sj2 * deviator(sigma) + mean * Mat3::Identity();
    }
    const double dl = (sj2 - strength) / (g_ + 9.0 * k_ * alpha_phi_ * alpha_psi_);
    const double r = 1.0 - g_ * dl / sj2;
    if (r <= 0.0) return k_c_ / (3.0 * alpha_phi_) * Mat3::Identity();
    const double mean = sigma.trace() / 3.0 - 3.0 * k_ * alpha_psi_ * dl;
    return r * deviator(sigma) + mean * Mat3::Identity();
  }

 private:
  double k_, g_;
  double young_, poisson_, cohesion_, friction_deg_, dilatancy_deg_;  // as given
  Matching matching_;
  double alpha_phi_ = 0.0, alpha_psi_ = 0.0, k_c_ = 0.0;
};

}  // namespace geosph
