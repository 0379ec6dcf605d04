// Wall geometry and the thin-wall crossing monitor.
#include <gtest/gtest.h>

#include "boundaries/crossing_monitor.hpp"
#include "boundaries/wall_geometry.hpp"

using namespace geosph;

TEST(BoxWall, LayersSurroundTheBoxWithInwardNormals) {
  const double dx = 0.1;
  const auto pts = box_wall<2>(Vec<2>(0, 0), Vec<2>(1, 1), dx, 2, {});
  // (10 + 4)^2 - 10^2 particles in a closed frame of two rows.
  EXPECT_EQ(pts.size(), 14u * 14u - 100u);
  for (const auto& p : pts) {
    const bool outside = p.x[0] < 0 || p.x[0] > 1 || p.x[1] < 0 || p.x[1] > 1;
    EXPECT_TRUE(outside) << p.x.transpose();
    const Vec<2> inner = p.x.cwiseMax(Vec<2>(0, 0)).cwiseMin(Vec<2>(1, 1));
    EXPECT_GT((inner - p.x).dot(p.normal), 0.0);
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
  }
  const auto open_top = box_wall<2>(Vec<2>(0, 0), Vec<2>(1, 1), dx, 2, {3});
  EXPECT_EQ(open_top.size(), 14u * 12u - 100u);
  for (const auto& p : open_top) EXPECT_LT(p.x[1], 1.0);
}

TEST(BoxWall, ThreeDimensional) {
  const auto pts = box_wall<3>(Vec<3>(0, 0, 0), Vec<3>(1, 1, 1), 0.25, 1, {5});
  EXPECT_EQ(pts.size(), 6u * 6u * 5u - 64u);  // open top: no layer above z = 1
}

TEST(SegmentWall, RowsAcrossTheLineFaceTheirSide) {
  const auto two = segment_wall(Vec<2>(1, 0.2), Vec<2>(1, 1.2), 0.1, 2);
  ASSERT_EQ(two.size(), 20u);
  for (const auto& p : two) {
    EXPECT_NEAR(std::fabs(p.x[0] - 1.0), 0.05, 1e-12);
    EXPECT_NEAR(p.normal[0], p.x[0] > 1.0 ? 1.0 : -1.0, 1e-12);
  }
  const auto one = segment_wall(Vec<2>(1, 0.2), Vec<2>(1, 1.2), 0.1, 1);
  ASSERT_EQ(one.size(), 10u);
  for (const auto& p : one) EXPECT_EQ(p.normal.norm(), 0.0);  // faces both sides
}

TEST(CrossingMonitor, DetectsAStepThroughTheCentreLine) {
  const Vec<2> a(1, 0.2), b(1, 1.2);
  EXPECT_TRUE(CrossingMonitor::segments_cross(Vec<2>(0.99, 0.5), Vec<2>(1.01, 0.5), a, b));
  EXPECT_FALSE(CrossingMonitor::segments_cross(Vec<2>(0.99, 0.1), Vec<2>(1.01, 0.1), a,
                                               b));  // under the tip
  EXPECT_FALSE(CrossingMonitor::segments_cross(Vec<2>(0.9, 0.5), Vec<2>(0.95, 0.6), a, b));
}
