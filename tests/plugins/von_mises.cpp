// A law that geosph does not build in, shipped as a plugin: von Mises (J2) elastic-perfectly-
// plastic soil for undrained clay, f = sqrt(J2) - s_u (Tresca's s_u at plane-strain failure),
// associated flow, radial return after each update.
#include <cmath>

#include "apps/case/plugin_api.hpp"
#include "constitutive/soil/linear_elastic.hpp"

namespace {

using geosph::Mat3;

class VonMises final : public geosph::SoilModel {
 public:
  VonMises(double young, double poisson, double strength)
      : k_(young / (3.0 * (1.0 - 2.0 * poisson))),
        g_(young / (2.0 * (1.0 + poisson))),
        s_u_(strength) {}

  static std::vector<geosph::ParamSpec> parameters() {
    return {{"young_modulus", "Pa", NAN, 0.0, 1e13, "E", true},
            {"poisson_ratio", "-", 0.49, -0.999, 0.4999, "nu; near 0.5 for undrained clay", false},
            {"undrained_shear_strength", "Pa", NAN, 0.0, 1e12, "s_u", true}};
  }
  std::vector<std::string> state_variables() const override { return {"plastic_shear_strain"}; }
  std::vector<std::pair<std::string, double>> strength() const override {
    return {{"undrained_shear_strength", s_u_}};
  }
  std::unique_ptr<geosph::SoilModel> strength_reduced(double factor) const override {
    const double young = 9.0 * k_ * g_ / (3.0 * k_ + g_),
                 poisson = (3.0 * k_ - 2.0 * g_) / (6.0 * k_ + 2.0 * g_);
    return std::make_unique<VonMises>(young, poisson, s_u_ / factor);
  }
  double bulk_modulus() const override { return k_; }
  double shear_modulus() const override { return g_; }

  void rates(const geosph::SoilPoints& pts, const geosph::SoilPointRates& out) const override {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Mat3& sigma = pts.stress[i];
      const Mat3& de = pts.strain_rate[i];
      Mat3 r = geosph::jaumann_rotation(sigma, pts.spin[i]) +
               geosph::LinearElastic::elastic_rate(de, k_, g_);
      const double sj2 = geosph::sqrt_j2(sigma);
      double lambda = 0.0;
      if (sj2 >= s_u_ * (1.0 - 1e-10) && sj2 > 0.0) {
        const Mat3 s = geosph::deviator(sigma);
        lambda = std::max((s.array() * de.array()).sum() / sj2, 0.0);
        r -= lambda * g_ / sj2 * s;
      }
      out.stress[i] = r;
      out.state[0][i] = lambda;
    }
  }

  void correct(const geosph::SoilPoints& pts) const override {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double sj2 = geosph::sqrt_j2(pts.stress[i]);
      if (sj2 > s_u_) {
        const double mean = pts.stress[i].trace() / 3.0;
        pts.stress[i] = s_u_ / sj2 * geosph::deviator(pts.stress[i]) + mean * Mat3::Identity();
      }
    }
  }

 private:
  double k_, g_, s_u_;
};

}  // namespace

GEOSPH_PLUGIN(registries) {
  registries.soil_models.add(
      "von_mises",
      [](const geosph::Config& c) -> std::unique_ptr<geosph::SoilModel> {
        auto p = c.params(VonMises::parameters());
        return std::make_unique<VonMises>(p["young_modulus"], p["poisson_ratio"],
                                          p["undrained_shear_strength"]);
      },
      VonMises::parameters(),
      "von Mises (J2) elastic-perfectly-plastic, undrained clay (test plugin)");
}
