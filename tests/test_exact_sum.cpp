#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/exact_sum.hpp"

using geosph::ExactSum;

namespace {
double exact_value(const std::vector<double>& terms) {
  ExactSum s;
  for (double x : terms) s.add(x);
  return s.value();
}
}  // namespace

// The same bits in any order and any split into parts merged afterwards (ranks, threads).
TEST(ExactSum, OrderAndSplitDoNotChangeTheValue) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> terms;
  for (int k = 0; k < 20000; ++k) terms.push_back(u(rng) * std::pow(10.0, (k % 31) - 15));
  const double first = exact_value(terms);
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(terms.begin(), terms.end(), rng);
    EXPECT_EQ(exact_value(terms), first);
    ExactSum a, b, c;
    for (std::size_t k = 0; k < terms.size(); ++k)
      (k % 3 == 0 ? a : k % 3 == 1 ? b : c).add(terms[k]);
    b.merge(c);
    a.merge(b);
    EXPECT_EQ(a.value(), first);
  }
  double plain = 0.0;  // a plain sum in some order differs in its last bits, not more
  for (double x : terms) plain += x;
  EXPECT_NEAR(plain, first, 1e-12 * std::abs(first) + 1e-9);
}

// Cancellation a double sum loses entirely, negative sums, the extremes of the range.
TEST(ExactSum, KeepsWhatADoubleSumLoses) {
  EXPECT_EQ(exact_value({1e20, 1.0, -1e20}), 1.0);
  EXPECT_EQ(exact_value({-3.5, 1.25}), -2.25);
  EXPECT_EQ(exact_value({-1e-300, -1e-300}), -2e-300);
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(exact_value({tiny, tiny, tiny}), 3 * tiny);
  const double big = std::numeric_limits<double>::max();
  EXPECT_EQ(exact_value({big, -big, big}), big);
  EXPECT_EQ(exact_value({}), 0.0);
  EXPECT_TRUE(std::isnan(exact_value({1.0, std::nan("")})));
  std::vector<double> many(3000000, 0.1);  // 0.1 is not 1/10 in binary: 3e6 of it, exactly
  EXPECT_NEAR(exact_value(many), 300000.0, 1e-9);
}
