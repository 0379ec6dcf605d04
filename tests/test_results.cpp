// Case results from probe series: the time mean of a probe or of a difference of two, over a
// window and scaled (a permeameter's flux and gradient), and its errors.
#include <gtest/gtest.h>

#include <cmath>

#include "core/run/results.hpp"

using namespace geosph;

namespace {
ProbeSeries two_probes() {
  ProbeSeries s;
  s.names = {"upper", "lower"};
  s.values.resize(2);
  for (int k = 0; k <= 10; ++k) {
    s.t.push_back(k / 10.0);
    s.values[0].push_back(1.0 + k / 10.0);  // 1 .. 2
    s.values[1].push_back(0.5);
  }
  return s;
}
std::unique_ptr<Result> make(const std::string& yaml) {
  ResultRegistry r{"result"};
  register_results(r);
  const Config c = Config::load_string(yaml, "results.yaml");
  return r.create(c.string("model"), c, {"upper", "lower"});
}
}  // namespace

TEST(Results, MeanOverAWindowOfAProbeOrOfADifference) {
  const ProbeSeries s = two_probes();
  // Samples at t = 0.3 .. 0.6: values 1.3 .. 1.6.
  EXPECT_NEAR(make("{name: a, model: mean, probe: upper, from: 0.3, to: 0.6}")->evaluate(s), 1.45,
              1e-12);
  // (upper - lower) / 0.2 over the whole run: (1.5 - 0.5) / 0.2.
  EXPECT_NEAR(make("{name: g, model: mean, of: [upper, lower], scale: 5}")->evaluate(s), 5.0,
              1e-12);
  EXPECT_TRUE(std::isnan(make("{name: e, model: mean, probe: upper, from: 2}")->evaluate(s)));
}

// The change of a probe since its first sample, at a time (interpolated) or at the end.
TEST(Results, ChangeSinceTheStartAtATimeOrAtTheEnd) {
  const ProbeSeries s = two_probes();
  EXPECT_NEAR(make("{name: c, model: change, probe: upper}")->evaluate(s), 1.0, 1e-12);
  EXPECT_NEAR(make("{name: c, model: change, probe: upper, at: 0.35, scale: 100}")->evaluate(s),
              35.0, 1e-9);
  EXPECT_NEAR(make("{name: c, model: change, probe: lower, at: 0.5}")->evaluate(s), 0.0, 1e-12);
  // After the run's end there is nothing to read.
  EXPECT_TRUE(std::isnan(make("{name: c, model: change, probe: upper, at: 2}")->evaluate(s)));
  EXPECT_THROW(make("{name: c, model: change, probe: upper, at: -1}"), ConfigError);
}

// The first time a probe reaches a value, from below or from above, interpolated and scaled.
TEST(Results, FirstTimeAProbeReachesAValue) {
  const ProbeSeries s = two_probes();
  EXPECT_NEAR(make("{name: f, model: first_time, probe: upper, reaches: 1.55}")->evaluate(s), 0.55,
              1e-12);
  EXPECT_NEAR(
      make("{name: f, model: first_time, probe: upper, reaches: 1.25, scale: 1000}")->evaluate(s),
      250.0, 1e-9);
  EXPECT_NEAR(make("{name: f, model: first_time, probe: lower, reaches: 0.5}")->evaluate(s), 0.0,
              1e-12);  // there at the start
  ProbeSeries falling = s;
  for (auto& v : falling.values[0]) v = 3.0 - v;  // 2 .. 1
  EXPECT_NEAR(make("{name: f, model: first_time, probe: upper, reaches: 1.2}")->evaluate(falling),
              0.8,
              1e-12);  // from above
  EXPECT_TRUE(std::isnan(
      make("{name: f, model: first_time, probe: upper, reaches: 0.5}")->evaluate(s)));  // above
  EXPECT_TRUE(
      std::isnan(make("{name: f, model: first_time, probe: upper, reaches: 3}")->evaluate(s)));
}

TEST(Results, MeanRefusesWhatItCannotAverage) {
  for (const char* bad :
       {"{name: a, model: mean}", "{name: a, model: mean, probe: upper, of: [upper, lower]}",
        "{name: a, model: mean, probe: uper}", "{name: a, model: mean, of: [upper]}",
        "{name: a, model: mean, probe: upper, from: 0.5, to: 0.2}",
        "{name: a, model: mean, probe: upper, form: 0.5}",
        "{name: a, model: maximum, probe: upper, form: 0.5}"})
    EXPECT_THROW(make(bad), ConfigError) << bad;
}
