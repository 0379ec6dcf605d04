// The soil phase's start: a K0 state outside the law's yield surface is named before the first
// step (what the first correction would do to it), one inside is not. Its stress regularisation:
// exact for a linear stress field, only where the soil flows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "phases/soil/soil_phase.hpp"
#include "tests/case_runner.hpp"

using namespace geosph;
using testing_support::build_from_text;

namespace {
const char* kBlock = R"(name: block
particles: {dx: 0.005}
time: {end: 0.01}
phases:
  - {name: soil, model: soil, density: 2000, stress_regularisation: 1,
     law: {model: drucker_prager, young_modulus: 1.0e6, poisson_ratio: 0.3, cohesion: 0,
           friction_angle: 30, dilatancy_angle: 0},
     blocks: [{min: [0, 0], max: [0.1, 0.05]}]}
walls:
  - {name: base, holds: [soil], slip: no_slip, block: {min: [-0.02, -0.015], max: [0.12, 0.0], normal: [0, 1]}}
)";

// The same block in 3D, 0.03 m across (6 particles).
const char* kBlock3D = R"(name: block3d
dimension: 3
particles: {dx: 0.005}
gravity: [0, 0, -9.81]
time: {end: 0.01}
domain: {min: [-0.03, -0.03, -0.03], max: [0.13, 0.06, 0.08]}
phases:
  - {name: soil, model: soil, density: 2000, stress_regularisation: 1,
     law: {model: drucker_prager, young_modulus: 1.0e6, poisson_ratio: 0.3, cohesion: 0,
           friction_angle: 30, dilatancy_angle: 0},
     blocks: [{min: [0, 0, 0], max: [0.1, 0.03, 0.05]}]}
walls:
  - {name: base, holds: [soil], slip: no_slip, block: {min: [-0.02, -0.02, -0.015], max: [0.12, 0.05, 0.0], normal: [0, 0, 1]}}
)";

template <int D>
SoilPhase<D>& soil_of(Case<D>& cs) {
  for (auto& c : cs.sim.components)
    if (auto* s = dynamic_cast<SoilPhase<D>*>(c.get())) return *s;
  throw std::logic_error("no soil phase");
}

// A stress linear in the coordinates, different in each component, compressive and inside the
// cone (the law's correction would change it otherwise).
template <int D>
Mat3 linear_stress(const Vec<D>& x) {
  const double slope = 2.0e4 * x[0] - 1.0e4 * x[D - 2] + 3.0e4 * x[D - 1];
  Mat3 s = Mat3::Identity() * -(5000.0 + slope);
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) {
      const double d = 50.0 * (1 + a + b) * (1.0 + 10.0 * x[0] - 20.0 * x[D - 1]);
      s(a, b) += d;
      s(b, a) = s(a, b);
    }
  return s;
}

// The largest error of the regularised stress against the linear field, in kPa.
template <int D>
double linear_field_error(Case<D>& cs) {
  auto& L = cs.sim.world.layers[0];
  auto& sigma = L.tensor("stress");
  auto& flow = L.scalar("plastic_strain_rate");
  EXPECT_GT(L.owned(), 100u);
  for (std::size_t i = 0; i < L.owned(); ++i) {
    sigma[i] = linear_stress<D>(L.x[i]);
    flow[i] = 1.0;
  }
  soil_of(cs).regularise_stress(cs.sim.world);
  double worst = 0.0;
  for (std::size_t i = 0; i < L.owned(); ++i)
    worst = std::max(worst, (sigma[i] - linear_stress<D>(L.x[i])).norm() / 1000.0);
  return worst;
}

// A block 0.1 m x 0.05 m (dx = 0.005: 200 particles) of cohesionless Drucker-Prager soil (phi =
// 30 deg, psi = 0: alpha_phi = sin(phi) / 3) started geostatic at `k0` on a no-slip base.
std::vector<std::string> start_notes(double k0) {
  auto cs = build_from_text(R"(name: block
particles: {dx: 0.005}
time: {end: 0.01}
phases:
  - {name: soil, model: soil, density: 2000, artificial_stress: {epsilon: 0},
     law: {model: drucker_prager, young_modulus: 1.0e6, poisson_ratio: 0.3, cohesion: 0,
           friction_angle: 30, dilatancy_angle: 0},
     initial_stress: {model: k0, k0: )" +
                                std::to_string(k0) +
                                R"(}, blocks: [{min: [0, 0], max: [0.1, 0.05]}]}
walls:
  - {name: base, holds: [soil], slip: no_slip, block: {min: [-0.02, -0.015], max: [0.12, 0.0], normal: [0, 1]}}
)",
                            "block.yaml");
  std::vector<std::string> out;
  for (const auto& c : cs->sim.components)
    for (const auto& n : c->start_notes(cs->sim.world)) out.push_back(n);
  return out;
}
}  // namespace

// K0 = 0.5 (Jaky's 1 - sin(phi)): sqrt(J2) = 0.289 sigma_v against the cone's 0.333 sigma_v;
// K0 = 0.2: 0.462 against 0.233, every particle outside.
TEST(SoilPhase, AStartOutsideTheYieldSurfaceIsNamed) {
  EXPECT_TRUE(start_notes(0.5).empty());
  const auto outside = start_notes(0.2);
  ASSERT_EQ(outside.size(), 1u);
  EXPECT_NE(outside.front().find("layer 'soil': 200 of 200 particles start outside their law's "
                                 "yield surface"),
            std::string::npos)
      << outside.front();
}

// The linear fit reproduces a linear stress field at every flowing particle, the block's edges
// and corners included, in 2D and 3D (a Shepard mean would not: it would pull the edges towards
// the inside).
TEST(SoilPhase, StressRegularisationKeepsALinearField) {
  EXPECT_LT(linear_field_error(*build_from_text(kBlock, "block.yaml")), 1e-9);
  auto cs3 = build_case<3>(Config::load_string(kBlock3D, "block3d.yaml"), builtin_registries<3>());
  cs3->sim.initialize();
  EXPECT_LT(linear_field_error(*cs3), 1e-9);
}

// Only the flowing soil is regularised: a particle inside the yield surface (no plastic flow)
// keeps its stress bit for bit; a particle cut to zero stress inside a loaded block takes its
// neighbours' stress.
TEST(SoilPhase, StressRegularisationActsWhereTheSoilFlows) {
  auto cs = build_from_text(kBlock, "block.yaml");
  auto& L = cs->sim.world.layers[0];
  auto& sigma = L.tensor("stress");
  auto& flow = L.scalar("plastic_strain_rate");
  const Mat3 loaded = Mat3::Identity() * -2000.0;
  std::size_t centre = 0;
  for (std::size_t i = 0; i < L.owned(); ++i) {
    sigma[i] = loaded * (1.0 + 0.1 * std::sin(1e3 * L.x[i][0]));  // not linear
    flow[i] = 0.0;
    if ((L.x[i] - Vec<2>(0.05, 0.025)).norm() < (L.x[centre] - Vec<2>(0.05, 0.025)).norm())
      centre = i;
  }
  sigma[centre].setZero();
  const std::vector<Mat3> before(sigma.begin(), sigma.begin() + static_cast<long>(L.owned()));
  soil_of<2>(*cs).regularise_stress(cs->sim.world);
  for (std::size_t i = 0; i < L.owned(); ++i)
    if (i != centre) {
      EXPECT_EQ(sigma[i], before[i]) << i;
    }
  // At least 70 % of it in one pass (its own zero carries about a fifth of the fit's weight).
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(sigma[centre](a, a), -0.7 * 2000.0);
    EXPECT_GT(sigma[centre](a, a), -1.1 * 2000.0);
  }
}
