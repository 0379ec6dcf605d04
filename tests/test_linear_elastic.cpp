// Hooke's law with the Jaumann rate: moduli, uniaxial strain, objectivity under rigid rotation.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <numbers>

#include "constitutive/soil/linear_elastic.hpp"

using namespace geosph;

namespace {
// Principal invariants of a stress: I1, J2, det.
Eigen::Vector3d invariants(const Mat3& s) {
  return {s.trace(), sqrt_j2(s), s.determinant()};
}

void step(const SoilModel& law, Mat3& sigma, const Mat3& L, double dt,
          std::vector<double>* state = nullptr) {
  std::vector<Mat3> stress{sigma}, rate{0.5 * (L + L.transpose())}, spin{0.5 * (L - L.transpose())};
  std::vector<double> eps{0.0};
  double* values[] = {state ? state->data() : eps.data()};
  law.update({stress, rate, spin, values}, dt);
  sigma = stress[0];
}
}  // namespace

TEST(LinearElastic, OedometricStrainGivesTheConstrainedModulus) {
  const double E = 10e6, nu = 0.3;
  LinearElastic law(E, nu);
  const double e_oed = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
  EXPECT_NEAR(law.p_wave_modulus(), e_oed, 1e-6 * e_oed);
  Mat3 sigma = Mat3::Zero();
  Mat3 L = Mat3::Zero();
  L(1, 1) = -1e-3;  // compression along y, plane strain (zz = 0), no lateral strain
  step(law, sigma, L, 1.0);
  EXPECT_NEAR(sigma(1, 1), -e_oed * 1e-3, 1e-6 * e_oed);
  // sigma_h / sigma_v = nu / (1 - nu) (the elastic K0), also sigma_zz in plane strain.
  EXPECT_NEAR(sigma(0, 0) / sigma(1, 1), nu / (1 - nu), 1e-12);
  EXPECT_NEAR(sigma(2, 2) / sigma(1, 1), nu / (1 - nu), 1e-12);
}

TEST(LinearElastic, RigidRotationKeepsTheInvariants) {
  // REFERENCES 3: a pre-stressed block in rigid rotation keeps its stress invariants.
  LinearElastic law(10e6, 0.3);
  Mat3 sigma;
  sigma << -100e3, 30e3, 0, 30e3, -50e3, 0, 0, 0, -40e3;
  const auto before = invariants(sigma);
  const double omega = 1.0, dt = 1e-4;  // rad/s; a quarter turn in about 15,700 steps
  Mat3 L = Mat3::Zero();
  L(0, 1) = -omega;
  L(1, 0) = omega;
  const int n = static_cast<int>(std::numbers::pi / 2 / (omega * dt));
  for (int k = 0; k < n; ++k) step(law, sigma, L, dt);
  const auto after = invariants(sigma);
  EXPECT_NEAR(after[0], before[0], 1e-3 * std::fabs(before[0]));
  EXPECT_NEAR(after[1], before[1], 1e-3 * before[1]);
  EXPECT_NEAR(after[2], before[2], 1e-3 * std::fabs(before[2]));
  // A quarter turn swaps the normal stresses and flips the shear.
  EXPECT_NEAR(sigma(0, 0), -50e3, 200.0);
  EXPECT_NEAR(sigma(1, 1), -100e3, 200.0);
  EXPECT_NEAR(sigma(0, 1), -30e3, 200.0);
}
