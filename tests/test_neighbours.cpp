// Cell-list neighbour search against brute force, within and between layers, 2D and 3D.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>

#include "core/neighbours.hpp"

using namespace geosph;

namespace {
template <int D>
ParticleSet<D> random_layer(std::size_t n, unsigned seed, double size) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, size);
  ParticleSet<D> s;
  for (std::size_t i = 0; i < n; ++i) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = u(gen);
    s.push_back(x, Vec<D>::Zero(), 1.0, 1.0);
  }
  return s;
}

template <int D>
void compare_with_brute_force() {
  std::vector<ParticleSet<D>> layers;
  layers.push_back(random_layer<D>(D == 2 ? 800 : 600, 1, 1.0));
  layers.push_back(random_layer<D>(D == 2 ? 300 : 300, 2, 1.3));
  const double support = 0.13;
  NeighbourSearch<D> ns;
  ns.rebuild(layers, support);
  for (std::size_t a = 0; a < 2; ++a)
    for (std::size_t b = 0; b < 2; ++b)
      for (std::size_t i = 0; i < layers[a].size(); ++i) {
        std::set<std::uint32_t> found, expected;
        ns.visit(layers[a].x[i], b, layers[b].x,
                 [&](std::uint32_t j, const Vec<D>& xij, double r2) {
                   EXPECT_NEAR((layers[a].x[i] - layers[b].x[j] - xij).norm(), 0.0, 1e-15);
                   EXPECT_NEAR(r2, xij.squaredNorm(), 1e-15);
                   found.insert(j);
                 });
        for (std::size_t j = 0; j < layers[b].size(); ++j)
          if ((layers[a].x[i] - layers[b].x[j]).norm() < support)
            expected.insert(static_cast<std::uint32_t>(j));
        ASSERT_EQ(found, expected) << "layer " << a << " -> " << b << ", particle " << i;
      }
}
}  // namespace

TEST(NeighbourSearch, MatchesBruteForce2D) {
  compare_with_brute_force<2>();
}
TEST(NeighbourSearch, MatchesBruteForce3D) {
  compare_with_brute_force<3>();
}

TEST(NeighbourSearch, CellOrderSortsParticlesByCell) {
  std::vector<ParticleSet<2>> layers{random_layer<2>(500, 3, 1.0)};
  NeighbourSearch<2> ns;
  ns.rebuild(layers, 0.1);
  layers[0].permute(ns.cell_order(0));
  ns.rebuild(layers, 0.1);
  const auto& cl = ns.cells(0);
  for (std::size_t k = 0; k < layers[0].size(); ++k) EXPECT_EQ(cl.order[k], k);
  for (std::size_t i = 1; i < layers[0].size(); ++i)
    EXPECT_LE(ns.cell_index(layers[0].x[i - 1]), ns.cell_index(layers[0].x[i]));
}

TEST(NeighbourSearch, ParticleOutsideTheGridStillFindsItsNeighbours) {
  std::vector<ParticleSet<2>> layers{random_layer<2>(200, 4, 1.0)};
  NeighbourSearch<2> ns;
  ns.rebuild(layers, 0.2);
  int count = 0;
  ns.visit(Vec<2>(5.0, 5.0), 0, layers[0].x,
           [&](std::uint32_t, const Vec<2>&, double) { ++count; });
  EXPECT_EQ(count, 0);
}

namespace {
// Periodic axes against brute force with the shortest image of each pair.
template <int D>
void compare_periodic_with_brute_force(const std::array<bool, D>& axes) {
  Periodicity<D> p;
  p.axis = axes;
  p.min = Vec<D>::Constant(-0.2);
  p.length = Vec<D>::Constant(1.0);
  std::vector<ParticleSet<D>> layers;
  layers.push_back(random_layer<D>(D == 2 ? 700 : 600, 5, 1.0));
  layers.push_back(random_layer<D>(300, 6, 1.0));
  for (auto& L : layers)
    for (auto& x : L.x) {
      x.array() -= 0.2;
      p.wrap(x);
    }
  const double support = 0.13;
  NeighbourSearch<D> ns;
  ns.rebuild(layers, support, p);
  auto shortest = [&](Vec<D> xij) {
    for (int d = 0; d < D; ++d)
      if (axes[d]) xij[d] -= p.length[d] * std::round(xij[d] / p.length[d]);
    return xij;
  };
  for (std::size_t a = 0; a < 2; ++a)
    for (std::size_t b = 0; b < 2; ++b)
      for (std::size_t i = 0; i < layers[a].size(); ++i) {
        std::set<std::uint32_t> found, expected;
        ns.visit(layers[a].x[i], b, layers[b].x, [&](std::uint32_t j, const Vec<D>& xij, double) {
          EXPECT_NEAR((shortest(layers[a].x[i] - layers[b].x[j]) - xij).norm(), 0.0, 1e-12);
          EXPECT_TRUE(found.insert(j).second) << "visited twice";
        });
        for (std::size_t j = 0; j < layers[b].size(); ++j)
          if (shortest(layers[a].x[i] - layers[b].x[j]).norm() < support)
            expected.insert(static_cast<std::uint32_t>(j));
        ASSERT_EQ(found, expected) << "layer " << a << " -> " << b << ", particle " << i;
      }
}
}  // namespace

TEST(NeighbourSearch, PeriodicAxesSeeAcrossTheSeam2D) {
  compare_periodic_with_brute_force<2>({true, false});
  compare_periodic_with_brute_force<2>({true, true});
}
TEST(NeighbourSearch, PeriodicAxesSeeAcrossTheSeam3D) {
  compare_periodic_with_brute_force<3>({false, true, false});
  compare_periodic_with_brute_force<3>({true, true, true});
}

TEST(NeighbourSearch, PeriodicWrapBringsPointsIntoThePeriod) {
  Periodicity<2> p;
  p.axis = {true, false};
  p.min = Vec<2>(1.0, 0.0);
  p.length = Vec<2>(2.0, 0.0);
  Vec<2> x(3.5, 7.0), y(0.25, -1.0), z(3.0, 0.0);
  p.wrap(x);
  p.wrap(y);
  p.wrap(z);
  EXPECT_DOUBLE_EQ(x[0], 1.5);
  EXPECT_DOUBLE_EQ(x[1], 7.0);
  EXPECT_DOUBLE_EQ(y[0], 2.25);
  EXPECT_DOUBLE_EQ(z[0], 1.0);
}

TEST(NeighbourSearch, PeriodShorterThanThreeSupportsIsRefused) {
  Periodicity<2> p;
  p.axis = {true, false};
  p.length = Vec<2>(0.25, 0.0);
  std::vector<ParticleSet<2>> layers{random_layer<2>(10, 7, 0.2)};
  NeighbourSearch<2> ns;
  EXPECT_THROW(ns.rebuild(layers, 0.1, p), std::invalid_argument);
}
