// Drucker-Prager: constants, return mapping, tension apex, elastic interior, simple shear on the
// yield line (REFERENCES.md section 3, unit checks).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "constitutive/soil/drucker_prager.hpp"

using namespace geosph;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

DruckerPrager law(double c = 20e3, double phi = 30, double psi = 0,
                  DruckerPrager::Matching m = DruckerPrager::Matching::mohr_coulomb_plane_strain) {
  return DruckerPrager(10e6, 0.3, c, phi, psi, m);
}

void step(const SoilModel& model, Mat3& sigma, const Mat3& L, double dt, double& eps_p) {
  std::vector<Mat3> stress{sigma}, rate{0.5 * (L + L.transpose())}, spin{0.5 * (L - L.transpose())};
  double* state[] = {&eps_p};
  model.update({stress, rate, spin, state}, dt);
  sigma = stress[0];
}
}  // namespace

TEST(DruckerPrager, PlaneStrainConstants) {
  // psi = 0: alpha_phi = sin(phi) / 3, k_c = c cos(phi).
  const auto m = law(20e3, 30, 0);
  EXPECT_NEAR(m.alpha_phi(), std::sin(30 * deg) / 3, 1e-15);
  EXPECT_NEAR(m.k_c(), 20e3 * std::cos(30 * deg), 1e-9);
  EXPECT_EQ(m.alpha_psi(), 0.0);
  // The seed paper's constants: tan(phi)/sqrt(9 + 12 tan^2 phi), 3c/sqrt(...).
  const auto p = law(20e3, 30, 0, DruckerPrager::Matching::seed_paper);
  const double t = std::tan(30 * deg);
  EXPECT_NEAR(p.alpha_phi(), t / std::sqrt(9 + 12 * t * t), 1e-15);
  EXPECT_NEAR(p.k_c(), 3 * 20e3 / std::sqrt(9 + 12 * t * t), 1e-9);
  // With psi = 0 a plane-strain failure state has s_zz = 0, so sqrt(J2) = (s1 - s3)/2 and the
  // matched constants reproduce Mohr-Coulomb; the paper's constants then give 1-5 % less shear
  // strength for phi = 15-35 deg (REFERENCES.md says 1-7 % more: see docs/VALIDATION.md).
  for (double phi : {15.0, 25.0, 35.0}) {
    const auto mc = law(10e3, phi, 0), sp = law(10e3, phi, 0, DruckerPrager::Matching::seed_paper);
    const double mean = -100e3;  // (s1 + s3) / 2
    const double tau_mc = 10e3 * std::cos(phi * deg) - mean * std::sin(phi * deg);
    EXPECT_NEAR(mc.k_c() - mc.alpha_phi() * 3 * mean, tau_mc, 1e-9 * tau_mc) << phi;
    const double ratio = (sp.k_c() - sp.alpha_phi() * 3 * mean) / tau_mc;
    EXPECT_GT(ratio, 0.94) << phi;
    EXPECT_LT(ratio, 0.995) << phi;
  }
}

TEST(DruckerPrager, ReturnMappingLandsOnTheCone) {
  const auto m = law();
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-600e3, 100e3);
  for (int k = 0; k < 2000; ++k) {
    Mat3 s;
    s << u(gen), 0.3 * u(gen), 0, 0.3 * u(gen), u(gen), 0, 0, 0, u(gen);
    s(1, 0) = s(0, 1);
    const Mat3 r = m.corrected(s);
    const double f = m.yield(r);
    EXPECT_LE(f, 1e-8 * (m.k_c() + m.alpha_phi() * std::fabs(r.trace()) + sqrt_j2(r))) << s;
    if (m.yield(s) <= 0.0) {
      EXPECT_EQ(r, s);  // inside the cone nothing changes
    }
  }
}

// A dilatant law returns along its flow rule, d sigma = -dl (3 K alpha_psi I + G s / sqrt J2):
// its deviator keeps its direction and I1 falls 9 K alpha_psi / G times as fast as sqrt(J2)
// (with psi = 0 I1 stays, as the case above checks).
TEST(DruckerPrager, DilatantReturnFollowsTheFlowRule) {
  const DruckerPrager m(10e6, 0.3, 0.0, 60.0, 60.0,
                        DruckerPrager::Matching::mohr_coulomb_plane_strain);
  Mat3 s;
  s << -100e3, 80e3, 0, 80e3, -50e3, 0, 0, 0, -120e3;
  ASSERT_GT(m.yield(s), 0.0);
  const Mat3 r = m.corrected(s);
  EXPECT_NEAR(m.yield(r), 0.0, 1e-9 * sqrt_j2(s));
  const Mat3 ds = deviator(s), dr = deviator(r);
  EXPECT_NEAR((dr / sqrt_j2(r) - ds / sqrt_j2(s)).norm(), 0.0, 1e-12);
  const double k = m.bulk_modulus(), g = m.shear_modulus();
  EXPECT_NEAR((s.trace() - r.trace()) / (sqrt_j2(s) - sqrt_j2(r)), 9.0 * k * m.alpha_psi() / g,
              1e-9);
  EXPECT_LT(r.trace(), s.trace());  // the dilatant return adds compression
}

TEST(DruckerPrager, TensionBranchLandsOnTheApex) {
  const auto m = law();
  Mat3 s = Mat3::Identity() * 200e3;  // far beyond the apex I1 = k_c / alpha_phi
  s(0, 1) = s(1, 0) = 50e3;
  const Mat3 r = m.corrected(s);
  EXPECT_NEAR(r.trace(), m.k_c() / m.alpha_phi(), 1e-6);
  EXPECT_NEAR(sqrt_j2(r), 0.0, 1e-6);
  // phi = 0 (Tresca-like): no apex, no cracking, scaling still bounds J2.
  const auto tresca = law(20e3, 0, 0);
  const Mat3 t = tresca.corrected(s);
  EXPECT_NEAR(sqrt_j2(t), tresca.k_c(), 1e-6);
}

// An associated law stays associated when its strength is raised (a factor below 1) as when it
// is lowered; a non-associated one keeps its psi, at most the reduced phi.
TEST(DruckerPrager, StrengthReductionKeepsAnAssociatedLawAssociated) {
  for (double factor : {0.5, 0.8, 1.0, 1.4}) {
    const auto a = law(10e3, 35, 35).strength_reduced(factor);
    const auto* dp = dynamic_cast<const DruckerPrager*>(a.get());
    ASSERT_NE(dp, nullptr);
    EXPECT_NEAR(dp->alpha_psi(), dp->alpha_phi(), 1e-14) << factor;
  }
  const auto reduced = law(10e3, 35, 10).strength_reduced(0.5);
  const auto* kept = dynamic_cast<const DruckerPrager*>(reduced.get());
  ASSERT_NE(kept, nullptr);
  EXPECT_NEAR(kept->alpha_psi(), law(10e3, 35, 10).alpha_psi(), 1e-15);
}

TEST(DruckerPrager, ElasticInsideTheCone) {
  const auto m = law();
  Mat3 sigma = Mat3::Identity() * -200e3, elastic = sigma;
  Mat3 L = Mat3::Zero();
  L(0, 0) = -1e-4;
  double eps = 0.0;
  step(m, sigma, L, 1.0, eps);
  LinearElastic hooke(10e6, 0.3);
  std::vector<Mat3> st{elastic}, rt{0.5 * (L + L.transpose())}, sp{Mat3::Zero()};
  hooke.update({st, rt, sp, {}}, 1.0);
  EXPECT_TRUE(sigma.isApprox(st[0], 1e-14));
  EXPECT_EQ(eps, 0.0);
}

TEST(DruckerPrager, SimpleShearStaysOnTheYieldLine) {
  // REFERENCES 3: phi = 30 deg, c = 20 kPa, E = 10 MPa, nu = 0.3, psi = 0, confining stress
  // -150 / -225 / -300 kPa, shear rate 1 %/s, no gravity: after yield the path stays on f = 0.
  const auto m = law();
  for (double confining : {-150e3, -225e3, -300e3}) {
    Mat3 sigma = Mat3::Identity() * confining;
    Mat3 L = Mat3::Zero();
    L(0, 1) = 0.01;  // dv_x/dy: simple shear
    double eps = 0.0;
    bool yielded = false;
    const double dt = 1e-3;
    for (int k = 0; k < 20000; ++k) {  // 20 % shear strain
      step(m, sigma, L, dt, eps);
      const double scale = m.k_c() + m.alpha_phi() * std::fabs(sigma.trace()) + sqrt_j2(sigma);
      const double f = m.yield(sigma);
      EXPECT_LE(f, 1e-8 * scale) << "confining " << confining << " step " << k;
      if (eps > 0.0) {
        yielded = true;
        EXPECT_GT(f, -1e-3 * scale) << "left the yield line at step " << k;
      }
    }
    EXPECT_TRUE(yielded) << confining;
    // Past yield the shear is plastic: eps_p = sqrt(1/3) gamma_p, gamma_p = 20 % minus the elastic
    // part tau_y / G (at most 4.5 % here).
    EXPECT_GT(eps, std::sqrt(1.0 / 3.0) * (0.2 - 0.045)) << confining;
  }
}

TEST(SoilModelRegistry, CreatesLawsAndNamesBadParameters) {
  SoilModelRegistry r("soil model");
  register_soil_models(r);
  auto ok = r.create(
      "drucker_prager",
      Config::load_string(
          "model: drucker_prager\nyoung_modulus: 1e7\nfriction_angle: 30\ncohesion: 2e4\n"));
  EXPECT_EQ(ok->state_variables(), std::vector<std::string>{"plastic_strain"});
  EXPECT_NEAR(ok->shear_modulus(), 1e7 / 2.6, 1e-6);
  try {
    r.create(
        "drucker_prager",
        Config::load_string("model: drucker_prager\nyoung_modulus: 1e7\nfriction_angle: 95\n"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "key 'friction_angle': expected a number in [0, 89.999], got 95"),
              std::string::npos)
        << e.what();
  }
  try {
    r.create("drucker_prager",
             Config::load_string("model: drucker_prager\nyoung_modulus: 1e7\nfriction_angle: "
                                 "20\ndilatancy_angle: 25\n"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("dilatancy_angle"), std::string::npos) << e.what();
  }
  EXPECT_THROW(r.create("mohr_coulomb", Config::load_string("a: 1\n")), UnknownKeyError);
}
