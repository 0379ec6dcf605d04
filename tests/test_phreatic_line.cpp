// The free-surface seepage solver against results that do not depend on it: the discharge through
// a rectangular dam is exactly Dupuit's k (H1^2 - H2^2) / (2 L) (Charnyi's proof), whatever the
// seepage face; on the embankment of Bui & Nguyen (2017) its discharge and exit point lie near
// Casagrande's construction (a few per cent: the construction is itself approximate), water goes
// in where it comes out, and the line starts at the reservoir's level on the upstream face.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "apps/seepage_failure/phreatic_line.hpp"

using geosph::EmbankmentSection;
using geosph::solve_phreatic_line;

namespace {
EmbankmentSection rectangular_dam(double length, double upstream, double downstream) {
  EmbankmentSection s;
  s.surface = {{0.0, 1.2}, {length, 1.2}};
  s.upstream_level = upstream, s.downstream_level = downstream;
  return s;
}

// 0.4 m high, 0.4 m crest, 1:1 slopes, the reservoir at 0.3 m, no tailwater.
EmbankmentSection bui_nguyen() {
  EmbankmentSection s;
  s.surface = {{0.0, 0.0}, {0.4, 0.4}, {0.8, 0.4}, {1.2, 0.0}};
  s.upstream_level = 0.3, s.downstream_level = 0.0;
  return s;
}
}  // namespace

TEST(PhreaticLine, RectangularDamPassesDupuitsDischarge) {
  for (const double tail : {0.0, 0.2}) {
    const auto line = solve_phreatic_line(rectangular_dam(1.0, 1.0, tail), 0.02);
    const double dupuit = (1.0 - tail * tail) / 2.0;
    EXPECT_NEAR(line.discharge, dupuit, 0.01 * dupuit) << "tailwater " << tail;
    EXPECT_NEAR(line.outflow, line.discharge, 1e-4 * line.discharge);
    // A seepage face stands above the tailwater, and the line falls from the reservoir to it.
    EXPECT_GT(line.exit_height, tail + 0.05);
    EXPECT_NEAR(line.line.front(), 1.0, 0.02);
    EXPECT_NEAR(line.line.back(), line.exit_height, 0.02);
    for (std::size_t i = 1; i < line.line.size(); ++i) EXPECT_LE(line.line[i], line.line[i - 1]);
  }
}

TEST(PhreaticLine, RectangularDamConvergesOnDupuitWithTheGrid) {
  const double coarse = solve_phreatic_line(rectangular_dam(1.0, 1.0, 0.0), 0.04).discharge;
  const double fine = solve_phreatic_line(rectangular_dam(1.0, 1.0, 0.0), 0.02).discharge;
  EXPECT_LT(std::fabs(fine - 0.5), std::fabs(coarse - 0.5) + 1e-4);
}

TEST(PhreaticLine, EmbankmentNearCasagrandesConstruction) {
  const auto line = solve_phreatic_line(bui_nguyen(), 0.01);
  // Casagrande: the basic parabola from 0.3 of the wetted upstream slope's width back of where
  // the reservoir meets it (d = 0.99 m to the toe, H = 0.3 m), y0 = sqrt(d^2 + H^2) - d; for a
  // 45 deg face the line leaves it a = sqrt(d^2 + H^2) - sqrt(d^2 - H^2 cot^2 45) along the
  // slope, q = k a sin^2 45. The constructions for the exit point differ by a third: it lies
  // between Schaffernak's a and the basic parabola's a + da = y0 / (1 - cos 45).
  const double d = 0.99, H = 0.3, y0 = std::sqrt(d * d + H * H) - d;
  const double a = std::sqrt(d * d + H * H) - std::sqrt(d * d - H * H);
  const double q = 0.5 * a, sin45 = std::sqrt(0.5);
  EXPECT_NEAR(line.discharge, q, 0.1 * q);
  const double schaffernak = d / sin45 - std::sqrt(d * d / 0.5 - H * H / 0.5);
  EXPECT_GT(line.exit_height, schaffernak * sin45);
  EXPECT_LT(line.exit_height, y0 / (1.0 - sin45) * sin45);
  EXPECT_NEAR(line.outflow, line.discharge, 1e-4 * line.discharge);
  // Where the reservoir meets the upstream slope (x = 0.3 m) the line is at its level.
  EXPECT_NEAR(line.height_at(0.3), 0.3, 0.01);
  for (std::size_t i = 1; i < line.line.size(); ++i)
    EXPECT_LE(line.line[i], line.line[i - 1] + 1e-12) << "x = " << line.x_of(i);
}

TEST(PhreaticLine, RefusesASectionNotOfWholeCells) {
  EXPECT_THROW(solve_phreatic_line(rectangular_dam(1.003, 1.0, 0.0), 0.01), std::invalid_argument);
  EmbankmentSection dry = bui_nguyen();
  dry.upstream_level = 0.0;
  EXPECT_THROW(solve_phreatic_line(dry, 0.01), std::invalid_argument);
}
