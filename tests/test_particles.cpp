// Structure-of-arrays storage: all fields move together.
#include <gtest/gtest.h>

#include "core/particles.hpp"

using namespace geosph;

TEST(ParticleSet, PermuteAndRemoveMoveEveryField) {
  ParticleSet<2> s("water");
  s.add_scalar("porosity");
  s.add_vector("normal");
  s.add_tensor("stress");
  for (int i = 0; i < 5; ++i) {
    s.push_back(Vec<2>(i, 0), Vec<2>(0, i), 1.0 + i, 1000.0 + i);
    s.scalar("porosity").back() = 0.1 * i;
    s.vector("normal").back() = Vec<2>(i, i);
    s.tensor("stress").back() = Mat3::Identity() * i;
  }
  s.permute({4, 3, 2, 1, 0});
  EXPECT_EQ(s.id[0], 4);
  EXPECT_DOUBLE_EQ(s.x[0][0], 4.0);
  EXPECT_DOUBLE_EQ(s.m[0], 5.0);
  EXPECT_DOUBLE_EQ(s.scalar("porosity")[0], 0.4);
  EXPECT_DOUBLE_EQ(s.vector("normal")[0][1], 4.0);
  EXPECT_DOUBLE_EQ(s.tensor("stress")[0](2, 2), 4.0);
  s.remove({true, false, true, false, false});
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.id[0], 3);
  EXPECT_EQ(s.id[1], 1);
  EXPECT_DOUBLE_EQ(s.scalar("porosity")[1], 0.1);
  EXPECT_EQ(s.scalar("porosity").size(), 3u);
  EXPECT_EQ(s.tensor("stress").size(), 3u);
  s.resize(4);
  EXPECT_EQ(s.vector("normal").size(), 4u);
  EXPECT_THROW(s.scalar("saturation"), std::out_of_range);
  EXPECT_THROW(s.permute({0}), std::logic_error);
}

TEST(ParticleSet, ThreeDimensionsToo) {
  ParticleSet<3> s;
  s.push_back(Vec<3>(1, 2, 3), Vec<3>::Zero(), 1.0, 1.0);
  EXPECT_EQ(s.owned(), 1u);
  EXPECT_DOUBLE_EQ(s.x[0][2], 3.0);
}
