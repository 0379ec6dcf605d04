// The soil probes on made-up states with known answers: displacement, failure-line angle and
// the field maximum over a box, the total stress against a load.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/run/probes/probes.hpp"
#include "core/run/probes/runout.hpp"
#include "core/run/probes/stress_free.hpp"
#include "core/run/probes/wetting_front.hpp"

using namespace geosph;

namespace {
// A 1 m x 0.5 m block of particles (dx = 0.01) whose material beyond a line through (x_toe, 0)
// at `angle` degrees has slid 0.05 m to the right; the rest has not moved.
World<2> slid_block(double angle_deg, double x_toe) {
  World<2> w;
  w.dx = 0.01;
  const auto l = w.add_layer("soil", true);
  auto& L = w.layers[l];
  L.add_vector("displacement");
  L.add_scalar("plastic_strain");
  const double slope = std::tan(angle_deg * std::numbers::pi / 180.0);
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 100; ++i) {
      const Vec<2> x0(0.005 + 0.01 * i, 0.005 + 0.01 * j);
      const bool slid = x0[1] < slope * (x0[0] - x_toe);
      const Vec<2> u = slid ? Vec<2>(0.05, -0.01) : Vec<2>(0.0, 0.0);
      L.push_back(x0 + u, Vec<2>::Zero(), 1.0, 1.0);
      L.vector("displacement").back() = u;
      L.scalar("plastic_strain").back() = slid ? 0.1 : 0.0;
    }
  return w;
}
}  // namespace

TEST(Probes, FailureLineAngleFindsTheBoundaryOfTheUndisturbedZone) {
  for (double angle : {35.0, 55.0, 70.0}) {
    const auto w = slid_block(angle, 0.3);
    // Undisturbed particles lie above the line: for each height, the furthest one right is on it.
    FailureLineAngleProbe<2> p("angle", 0, 0, -1.0, 0.05, 0.45, w.dx, w.dx);
    // Looking from the left (direction -1) sees the left edge instead: the block's, vertical.
    EXPECT_NEAR(p.sample(w), 90.0, 1e-9);
    FailureLineAngleProbe<2> right("angle", 0, 0, 1.0, 0.05, 0.45, w.dx, w.dx);
    EXPECT_NEAR(right.sample(w), angle, 2.0) << angle;
  }
}

TEST(Probes, DisplacementOfTheLayerAndOfOneParticle) {
  const auto w = slid_block(45.0, 0.3);
  DisplacementProbe<2> all("u", 0, -1);
  EXPECT_NEAR(all.sample(w), std::hypot(0.05, 0.01), 1e-12);
  // Particle id 0 starts at (0.005, 0.005), left of the toe: it has not moved.
  DisplacementProbe<2> one("u0", 0, 0);
  EXPECT_EQ(one.sample(w), 0.0);
}

TEST(Probes, FieldMeanIsVolumeWeighted) {
  auto w = slid_block(45.0, 0.3);
  auto& L = w.layers[0];
  // Half the particles at twice the volume: the mean weights them twice.
  for (std::size_t i = 0; i < L.size(); ++i) {
    L.scalar("plastic_strain")[i] = i % 2 == 0 ? 1.0 : 4.0;
    L.rho[i] = i % 2 == 0 ? 0.5 : 1.0;
  }
  const Vec<2> inf = Vec<2>::Constant(std::numeric_limits<double>::infinity());
  FieldMeanProbe<2> all("mean", 0, "plastic_strain", -inf, inf);
  EXPECT_NEAR(all.sample(w), (2.0 * 1.0 + 1.0 * 4.0) / 3.0, 1e-12);
  FieldMeanProbe<2> none("mean", 0, "plastic_strain", Vec<2>(5.0, 5.0), Vec<2>(6.0, 6.0));
  EXPECT_EQ(none.sample(w), 0.0);
}

// The integral sums f m / rho over the box and divides by the area it is given: a water content
// of 0.3 over a 1 m x 0.2 m strip (m / rho = 1e-4 m^2 each) is 0.06 m^2, 0.06 m over 1 m.
TEST(Probes, FieldIntegralIsTheVolumeSumOverAnArea) {
  auto w = slid_block(45.0, 0.3);
  auto& L = w.layers[0];
  for (std::size_t i = 0; i < L.size(); ++i) {
    L.scalar("plastic_strain")[i] = 0.3;
    L.m[i] = 1e-4;
  }
  const Vec<2> inf = Vec<2>::Constant(std::numeric_limits<double>::infinity());
  FieldIntegralProbe<2> strip("stored", 0, "plastic_strain", Vec<2>(-inf[0], 0.3),
                              Vec<2>(inf[0], 0.5), 1.0);
  // The slid material moved down 0.01 m: the rows whose particles sit in 0.3..0.5 now.
  double expected = 0.0;
  for (std::size_t i = 0; i < L.size(); ++i)
    if (L.x[i][1] >= 0.3 && L.x[i][1] <= 0.5) expected += 0.3 * 1e-4;
  EXPECT_NEAR(strip.sample(w), expected, 1e-12);
  EXPECT_GT(expected, 0.05);
  FieldIntegralProbe<2> per_area("stored", 0, "plastic_strain", -inf, inf, 0.5);
  EXPECT_NEAR(per_area.sample(w), 0.3 * 1e-4 * 5000 / 0.5, 1e-9);
}

// Water losing head at a gradient of 0.5 downward (p = rho g (0.8 - 1.5 y)): the head over a
// box is its volume-weighted mean, the same wherever the particles sit in it, and the gradient
// between two boxes is the field's; no particle in the box reads NaN.
TEST(Probes, HeadIsTheVolumeWeightedPiezometricHead) {
  World<2> w;
  w.dx = 0.01;
  w.gravity = Vec<2>(0.0, -9.81);
  const auto l = w.add_layer("water", true);
  auto& L = w.layers[l];
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 10; ++i) {
      const double y = 0.005 + 0.01 * j;
      // Every other particle twice the volume and 3 mm off its row: a mean of the rows' heads
      // weighted by volume, not by count.
      const double off = i % 2 == 0 ? 0.0 : 0.003;
      L.push_back(Vec<2>(0.005 + 0.01 * i, y + off), Vec<2>::Zero(), 1.0, i % 2 == 0 ? 2.0 : 1.0);
      L.p.back() = 1000.0 * 9.81 * (0.8 - 1.5 * (y + off));
    }
  HeadProbe<2> low("low", 0, Vec<2>(0.0, 0.1), Vec<2>(0.1, 0.2), 1000.0 * 9.81, Vec<2>(0.0, 1.0));
  HeadProbe<2> high("high", 0, Vec<2>(0.0, 0.3), Vec<2>(0.1, 0.4), 1000.0 * 9.81, Vec<2>(0.0, 1.0));
  double vh = 0.0, v = 0.0;  // the expected mean over the low box, by hand
  for (std::size_t k = 0; k < L.size(); ++k)
    if (L.x[k][1] >= 0.1 && L.x[k][1] <= 0.2) {
      vh += 1.0 / L.rho[k] * (0.8 - 0.5 * L.x[k][1]);
      v += 1.0 / L.rho[k];
    }
  EXPECT_NEAR(low.sample(w), vh / v, 1e-12);
  EXPECT_NEAR((low.sample(w) - high.sample(w)) / 0.2, 0.5, 0.01);
  HeadProbe<2> none("none", 0, Vec<2>(5.0, 5.0), Vec<2>(6.0, 6.0), 1000.0 * 9.81, Vec<2>(0.0, 1.0));
  EXPECT_TRUE(std::isnan(none.sample(w)));
}

// Pore water (porosity 0.4, partial density n rho_w, volumes dx^2) flowing in x at a pore velocity
// rising with height, v = 0.01 (1 + y), over a soil moving at 0.002 m/s: through a section 0.3 m
// deep the discharge is n (v - v_s) integrated over the depth, 0.4 (0.01 (0.3 + 0.045) - 0.002 0.3)
// = 1.14e-3 m^2/s, whatever the box's length along the flow.
TEST(Probes, DischargeIsTheVolumeCrossingASectionPerUnitTime) {
  World<2> w;
  w.dx = 0.01;
  const auto l = w.add_layer("water", true);
  const auto s = w.add_layer("soil", true);
  auto& L = w.layers[l];
  L.add_scalar(kPorosity);
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 40; ++i) {
      const double y = 0.005 + 0.01 * j;
      L.push_back(Vec<2>(0.005 + 0.01 * i, y), Vec<2>(0.01 * (1.0 + y), 0.0), 0.04, 400.0);
      L.scalar(kPorosity).back() = 0.4;
      w.layers[s].push_back(Vec<2>(0.005 + 0.01 * i, y), Vec<2>(0.002, 0.0), 0.159, 1590.0);
    }
  const double expected = 0.4 * (0.01 * (0.3 + 0.045) - 0.002 * 0.3);
  for (const double length : {0.04, 0.2}) {
    DarcyFluxProbe<2> q("q", l, Vec<2>(0.1, 0.0), Vec<2>(0.1 + length, 0.5), s, 0, true);
    EXPECT_NEAR(q.sample(w), expected, 1e-9) << "box " << length << " m long";
  }
}

// A geostatic block: sigma_yy = -10 (0.5 - y) kPa/m, sigma_xy = 3 Pa; the mean over the top
// 0.2 m is the stress at its middle depth.
TEST(Probes, StressMeanOfOneComponentOverABox) {
  auto w = slid_block(45.0, 0.3);
  auto& L = w.layers[0];
  L.add_tensor("stress");
  for (std::size_t i = 0; i < L.size(); ++i) {
    Mat3 s = Mat3::Zero();
    s(1, 1) = -10e3 * (0.5 - L.x[i][1]);
    s(0, 1) = s(1, 0) = 3.0;
    L.tensor("stress")[i] = s;
  }
  const Vec<2> lo(0.0, 0.3), hi(0.2, 0.5);
  StressMeanProbe<2> vertical("s", 0, 1, 1, lo, hi);
  EXPECT_NEAR(vertical.sample(w), -10e3 * 0.1, 1e-9);
  StressMeanProbe<2> shear("s", 0, 0, 1, lo, hi);
  EXPECT_NEAR(shear.sample(w), 3.0, 1e-12);
}

TEST(Probes, FieldMaximumOverABox) {
  const auto w = slid_block(45.0, 0.3);
  const Vec<2> inf = Vec<2>::Constant(std::numeric_limits<double>::infinity());
  FieldMaximumProbe<2> all("ep", 0, "plastic_strain", -inf, inf);
  EXPECT_EQ(all.sample(w), 0.1);
  // Top left corner: no slid material there.
  FieldMaximumProbe<2> corner("ep", 0, "plastic_strain", Vec<2>(0.0, 0.4), Vec<2>(0.2, 0.5));
  EXPECT_EQ(corner.sample(w), 0.0);
}

// A front 0.12 m deep in a 0.5 m column of 50 rows (dx = 0.01): saturation 0.9 above it, 0.4
// below, and a wet layer at the base (water on an impermeable floor) that is not the front: the
// front is the foot of the last wet row counted down from the top without a gap.
TEST(Probes, WettingFrontCountsDownFromTheSurfaceWithoutAGap) {
  auto w = slid_block(0.0, 2.0);  // nothing slid: 100 columns x 50 rows
  auto& L = w.layers[0];
  auto& sat = L.scalar("plastic_strain");
  for (std::size_t i = 0; i < L.size(); ++i) {
    const double depth = 0.5 - L.x[i][1];  // of the particle's centre below the block's top
    sat[i] = depth < 0.12 || L.x[i][1] < 0.05 ? 0.9 : 0.4;
  }
  const Vec<2> inf = Vec<2>::Constant(std::numeric_limits<double>::infinity());
  WettingFrontProbe<2> front("front", 0, "plastic_strain", 0.8, -inf, inf, w.dx);
  // The twelve rows from the top particle (0.495) down to 0.385 are wet: the front 0.12 m below
  // the surface (0.5), not at the wet base.
  EXPECT_NEAR(front.sample(w), 0.12, 1e-12);
  WettingFrontProbe<2> dry("front", 0, "plastic_strain", 0.95, -inf, inf, w.dx);
  EXPECT_EQ(dry.sample(w), 0.0);
  WettingFrontProbe<2> all("front", 0, "plastic_strain", 0.3, -inf, inf, w.dx);
  EXPECT_NEAR(all.sample(w), 0.5, 1e-12);
  WettingFrontProbe<2> none("front", 0, "plastic_strain", 0.3, Vec<2>(5.0, 5.0), Vec<2>(6.0, 6.0),
                            w.dx);
  EXPECT_EQ(none.sample(w), 0.0);
}

// A deposit of 10 columns x 5 rows (dx = 0.01, from x = 0) with a one-particle film of 6 more
// particles sliding ahead of it, 0.05 m beyond: three run-outs, three answers.
TEST(Probes, RunOutOfTheDepositNotOfTheFilm) {
  World<2> w;
  w.dx = 0.01;
  auto& L = w.layers[w.add_layer("soil", true)];
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 10; ++i)
      L.push_back(Vec<2>(0.005 + 0.01 * i, 0.005 + 0.01 * j), Vec<2>::Zero(), 1.0, 1.0);
  for (int i = 0; i < 6; ++i)
    L.push_back(Vec<2>(0.155 + 0.01 * i, 0.005), Vec<2>::Zero(), 1.0, 1.0);
  EXPECT_NEAR(FrontProbe<2>("f", 0, 0, 0.0, w.dx).sample(w), 0.21, 1e-12);  // the film's tip
  EXPECT_NEAR(DepositFrontProbe<2>("d", 0, 0, 0.0, 3, w.dx).sample(w), 0.10, 1e-12);
  // 90 % of 56 particles: the 51st from the back, the first of the film.
  EXPECT_NEAR(MassFrontProbe<2>("m", 0, 0, 0.0, 0.90, w.dx).sample(w), 0.16, 1e-12);
  // 86 %: the 49th, in the deposit's last column (particles 46-50 lie at x = 0.095).
  EXPECT_NEAR(MassFrontProbe<2>("m", 0, 0, 0.0, 0.86, w.dx).sample(w), 0.10, 1e-12);
  // One particle thick counts as deposit when asked: then the film is in, but not past its gap.
  EXPECT_NEAR(DepositFrontProbe<2>("d", 0, 0, 0.0, 1, w.dx).sample(w), 0.10, 1e-12);
}

// A deposit 0.6 m long whose surface falls from 0.3 m at the wall to 0 at its end (26.6 deg): the
// slope over its middle third within half a degree; a flat layer reads zero; a bump on the
// surface outside the middle third changes nothing.
TEST(Probes, SurfaceSlopeOverTheDepositsMiddleThird) {
  auto deposit = [](double bump_x) {
    World<2> w;
    w.dx = 0.01;
    w.kernel = CubicSpline<2>(1.3 * w.dx);
    auto& L = w.layers[w.add_layer("soil", true)];
    for (int i = 0; i < 60; ++i) {
      const double x = 0.005 + 0.01 * i;
      double top = 0.3 * (1.0 - x / 0.6);
      if (std::fabs(x - bump_x) < 0.02) top += 0.05;
      for (int j = 0; 0.005 + 0.01 * j < top; ++j)
        L.push_back(Vec<2>(x, 0.005 + 0.01 * j), Vec<2>::Zero(), 0.1, 1000.0);
    }
    return w;
  };
  const double expected = std::atan(0.5) * 180.0 / std::numbers::pi;
  const World<2> w = deposit(-1.0);
  const SurfaceSlopeProbe<2> slope("slope", 0, 0, 0.0, 0.99, 0.0, w.dx);
  EXPECT_NEAR(slope.sample(w), expected, 0.5);
  EXPECT_NEAR(slope.sample(deposit(0.05)), slope.sample(w), 0.1);  // the bump near the wall
  World<2> flat;
  flat.dx = 0.01;
  flat.kernel = CubicSpline<2>(1.3 * flat.dx);
  auto& F = flat.layers[flat.add_layer("soil", true)];
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 5; ++j)
      F.push_back(Vec<2>(0.005 + 0.01 * i, 0.005 + 0.01 * j), Vec<2>::Zero(), 0.1, 1000.0);
  EXPECT_NEAR(slope.sample(flat), 0.0, 0.05);
}

// A column whose effective stress and pore pressure sum to -q except in one particle of ten
// that is 10 % off: the normalised L2 error over the column is 0.1 / sqrt(10); a box without
// that particle sees none.
TEST(Probes, TotalStressErrorAgainstTheLoad) {
  World<2> w;
  w.dx = 0.01;
  auto& L = w.layers[w.add_layer("soil", true)];
  L.add_tensor("stress");
  L.add_scalar("pore_pressure");
  const double q = 1e4;
  for (int j = 0; j < 10; ++j) {
    L.push_back(Vec<2>(0.005, 0.005 + 0.01 * j), Vec<2>::Zero(), 1.0, 1.0);
    const double p = 1000.0 * j, total = j == 9 ? -1.1 * q : -q;
    Mat3 s = Mat3::Zero();
    s(1, 1) = total + p;
    L.tensor("stress").back() = s;
    L.scalar("pore_pressure").back() = p;
  }
  const Vec<2> inf = Vec<2>::Constant(std::numeric_limits<double>::infinity());
  TotalStressErrorProbe<2> all("e", 0, -q, -inf, inf);
  EXPECT_NEAR(all.sample(w), 0.1 / std::sqrt(10.0), 1e-12);
  TotalStressErrorProbe<2> below("e", 0, -q, -inf, Vec<2>(1.0, 0.09));
  EXPECT_NEAR(below.sample(w), 0.0, 1e-15);
}

// The level of a still lattice (top row at 0.495 m, cells up to 0.5 m) at every x across a column
// and up to the tank's walls, within 2 % of a spacing; a stray drop above does not count; a band
// averages. The old probe (highest particle within dx/2, plus dx/2) gave 0.26 m midway between
// two columns once they drifted out of its band.
TEST(Probes, SurfaceHeightAtEveryPositionAcrossAColumn) {
  World<2> w;
  w.dx = 0.01;
  w.kernel = CubicSpline<2>(0.013);
  const auto l = w.add_layer("water", true);
  auto& L = w.layers[l];
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 40; ++i)
      L.push_back(Vec<2>(0.005 + 0.01 * i, 0.005 + 0.01 * j), Vec<2>::Zero(), 0.1, 1000.0);
  for (int k = 0; k <= 40; ++k) {
    const double x = 0.1 + 0.00025 * k;  // one column to the next in 40 steps
    const SurfaceHeightProbe<2> probe("level", l, Vec<1>(x), 0.0, w.dx);
    EXPECT_NEAR(probe.sample(w), 0.5, 0.02 * w.dx) << "x " << x;
  }
  for (double x : {0.0, 0.002, 0.398, 0.4}) {  // at the block's sides, where the kernel is cut
    const SurfaceHeightProbe<2> probe("level", l, Vec<1>(x), 0.0, w.dx);
    EXPECT_NEAR(probe.sample(w), 0.5, 0.02 * w.dx) << "x " << x;
  }
  L.push_back(Vec<2>(0.105, 0.56), Vec<2>::Zero(), 0.1, 1000.0);  // a drop 6 cm above
  const SurfaceHeightProbe<2> line("level", l, Vec<1>(0.105), 0.0, w.dx);
  EXPECT_NEAR(line.sample(w), 0.5, 0.02 * w.dx);
  // A step: the left half of the block 5 cm lower; a 4 cm band across it averages.
  World<2> step;
  step.dx = w.dx;
  step.kernel = w.kernel;
  step.add_layer("water", true);
  for (std::size_t i = 0; i < L.size(); ++i)
    if (!(L.x[i][0] < 0.2 && L.x[i][1] > 0.45))
      step.layers[l].push_back(L.x[i], Vec<2>::Zero(), 0.1, 1000.0);
  const SurfaceHeightProbe<2> left("left", l, Vec<1>(0.1), 0.0, w.dx);
  EXPECT_NEAR(left.sample(step), 0.45, 0.02 * w.dx);
  const SurfaceHeightProbe<2> band("band", l, Vec<1>(0.3), 0.04, w.dx);
  EXPECT_NEAR(band.sample(step), 0.5, 0.02 * w.dx);
  const SurfaceHeightProbe<2> nothing("none", l, Vec<1>(2.0), 0.0, w.dx);
  EXPECT_TRUE(std::isnan(nothing.sample(w)));
}

// A 20 x 20 soil lattice (dx = 0.01) framed by 5 rows of wall particles (on top too, when `lid`):
// its right half has moved 0.02 m; row 10 and the top row carry no stress, the rest -1 kPa.
World<2> framed_soil(bool lid) {
  World<2> w;
  w.dx = 0.01;
  w.kernel = CubicSpline<2>(1.3 * w.dx);
  const auto soil = w.add_layer("soil", true), wall = w.add_layer("wall", false);
  w.layers[soil].add_tensor("stress");
  w.layers[soil].add_vector("displacement");
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 30; ++i) {
      const Vec<2> x(0.005 + 0.01 * i, 0.005 + 0.01 * j);
      const bool inside = i >= 5 && i < 25 && j >= 5 && j < 25;
      if (!inside) {
        if (lid || j < 25) w.layers[wall].push_back(x, Vec<2>::Zero(), 1e-4, 1.0);
        continue;
      }
      auto& L = w.layers[soil];
      L.push_back(x, Vec<2>::Zero(), 1e-4, 1.0);
      L.vector("displacement").back() = i >= 15 ? Vec<2>(0.02, 0.0) : Vec<2>::Zero();
      L.tensor("stress").back() =
          (j == 10 || j == 24) ? Mat3::Zero() : Mat3(-1e3 * Mat3::Identity());
    }
  w.rebuild_neighbours();
  return w;
}

TEST(Probes, StressFreeShareOfTheMovedInteriorSoil) {
  // Enclosed: all 200 moved particles are interior, 20 of them stress-free (rows 10 and 24).
  const auto enclosed = framed_soil(true);
  StressFreeFractionProbe<2> p("free", 0, enclosed.dx, 0.9, 1e-3);
  EXPECT_NEAR(p.sample(enclosed), 20.0 / 200.0, 1e-12);
  // With a free top the top row is not interior (the second may not be): only row 10 counts.
  const auto open = framed_soil(false);
  const double f = p.sample(open);
  EXPECT_GE(f, 10.0 / 190.0 - 1e-12);
  EXPECT_LE(f, 10.0 / 180.0 + 1e-12);
  // Nothing moved further than 0.05 m: nothing counted.
  StressFreeFractionProbe<2> far("free", 0, 0.05, 0.9, 1e-3);
  EXPECT_EQ(far.sample(enclosed), 0.0);
}
