// The integrator and its schemes on one particle: exact free fall, second order on an
// oscillator, leap and forward levels, and the implicit velocity hook.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "core/schemes/symplectic.hpp"
#include "core/schemes/verlet.hpp"
#include "core/simulation.hpp"

using namespace geosph;

namespace {

using Force = std::function<Vec<2>(const Vec<2>&, const Vec<2>&)>;

// a += f(x, v) on every particle of one layer, and a scalar "clock" that leaps and a scalar
// "count" that goes forward, both at rate 1.
class PointForce final : public Component<2> {
 public:
  PointForce(std::size_t layer, Force f) : layer_(layer), f_(std::move(f)) {}
  std::string name() const override { return "point force"; }
  std::vector<Stage<2>> stages(const World<2>& w) override {
    const std::string me = w.layers[layer_].name();
    return {{"point force",
             me,
             {},
             {},
             fields_of(me, {"x", "v"}),
             fields_of(me, {"a", "clock_rate", "count_rate"}),
             [this](World<2>& world) {
               auto& L = world.layers[layer_];
               for (std::size_t i = 0; i < L.size(); ++i) {
                 L.a[i] += f_(L.x[i], L.v[i]);
                 L.scalar("clock_rate")[i] = 1.0;
                 L.scalar("count_rate")[i] = 1.0;
               }
             }}};
  }
  std::vector<TimeLevel> time_levels(const World<2>&) const override {
    return {{layer_, "clock", "clock_rate", Advance::leap},
            {layer_, "count", "count_rate", Advance::forward}};
  }

 private:
  std::size_t layer_;
  Force f_;
};

// Pulls the velocity to zero at rate k, implicitly: v_new = (base + s a) / (1 + s k).
class StiffDrag final : public Component<2> {
 public:
  StiffDrag(std::size_t layer, double k) : layer_(layer), k_(k) {}
  std::string name() const override { return "stiff drag"; }
  void implicit_velocity(World<2>& w, const VelocityUpdate<2>& up) override {
    auto& L = w.layers[layer_];
    const auto& base = *up.base[layer_];
    for (std::size_t i = 0; i < L.size(); ++i) {
      const Vec<2> v_new = (base[i] + up.step * L.a[i]) / (1.0 + up.step * k_);
      L.a[i] = (v_new - base[i]) / up.step;
    }
  }

 private:
  std::size_t layer_;
  double k_;
};

std::unique_ptr<Simulation<2>> one_particle(std::unique_ptr<TimeScheme<2>> scheme, double dt,
                                            Vec<2> x0, Vec<2> v0) {
  auto sim = std::make_unique<Simulation<2>>();
  auto& w = sim->world;
  w.dx = 0.1;
  const std::size_t l = w.add_layer("body", true);
  auto& L = w.layers[l];
  L.add_scalar("clock");
  L.add_scalar("clock_rate");
  L.add_scalar("count");
  L.add_scalar("count_rate");
  L.push_back(x0, v0, 1.0, 1.0);
  sim->scheme = std::move(scheme);
  sim->control.cfl = 1.0;
  sim->control.dt_max = dt;
  return sim;
}

std::unique_ptr<TimeScheme<2>> scheme(const std::string& name, int verlet_reset = 40) {
  if (name == "verlet") return std::make_unique<VerletScheme<2>>(verlet_reset);
  return std::make_unique<SymplecticScheme<2>>();
}

// |x(T) - cos(omega T)| of a unit oscillator after `steps` steps over one period.
double oscillator_error(const std::string& name, int steps) {
  const double omega = 2.0 * M_PI, period = 1.0;
  auto sim = one_particle(scheme(name, 1000000), period / steps, Vec<2>(1.0, 0.0), Vec<2>::Zero());
  sim->components.push_back(std::make_unique<PointForce>(
      0, [omega](const Vec<2>& x, const Vec<2>&) { return Vec<2>(-omega * omega * x); }));
  sim->initialize();
  for (int k = 0; k < steps; ++k) sim->step();
  return std::abs(sim->world.layers[0].x[0][0] - std::cos(omega * sim->world.t));
}

}  // namespace

class EveryScheme : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryScheme, FallsFreelyExactlyAndStepsLeapAndForwardLevels) {
  const Vec<2> g(0.0, -9.81), x0(0.2, 1.0), v0(0.5, 2.0);
  auto sim = one_particle(scheme(GetParam()), 1e-3, x0, v0);
  sim->components.push_back(
      std::make_unique<PointForce>(0, [g](const Vec<2>&, const Vec<2>&) { return g; }));
  sim->initialize();
  for (int k = 0; k < 100; ++k) sim->step();
  const auto& L = sim->world.layers[0];
  const double t = sim->world.t;
  EXPECT_NEAR(t, 0.1, 1e-12);
  const Vec<2> x = x0 + v0 * t + 0.5 * g * t * t, v = v0 + g * t;
  EXPECT_NEAR((L.x[0] - x).norm(), 0.0, 1e-12);
  EXPECT_NEAR((L.v[0] - v).norm(), 0.0, 1e-12);
  // A constant rate: both kinds of level grow exactly as t.
  EXPECT_NEAR(L.scalar("clock")[0], t, 1e-12);
  EXPECT_NEAR(L.scalar("count")[0], t, 1e-12);
}

TEST_P(EveryScheme, ImplicitHookSeesTheComingUpdate) {
  // k dt = 100: an explicit drag would blow up; the implicit one divides v by 1 + k dt each
  // first step of a sequence (both schemes' first step updates v from v_n over dt).
  const double dt = 1e-2, k = 1e4;
  auto sim = one_particle(scheme(GetParam()), dt, Vec<2>::Zero(), Vec<2>(1.0, 0.0));
  sim->components.push_back(std::make_unique<StiffDrag>(0, k));
  sim->initialize();
  sim->step();
  EXPECT_NEAR(sim->world.layers[0].v[0][0], 1.0 / (1.0 + k * dt), 1e-14);
  for (int s = 0; s < 50; ++s) {
    sim->step();
    const double v = sim->world.layers[0].v[0][0];
    ASSERT_GE(v, 0.0);
    ASSERT_LE(v, 1.0 / (1.0 + k * dt));
  }
}

INSTANTIATE_TEST_SUITE_P(Schemes, EveryScheme, ::testing::Values("verlet", "symplectic"));

TEST(SymplecticScheme, IsSecondOrder) {
  const double coarse = oscillator_error("symplectic", 100);
  const double fine = oscillator_error("symplectic", 200);
  EXPECT_LT(coarse, 5e-3);
  EXPECT_GT(coarse / fine, 3.6) << coarse << " -> " << fine;  // 4 for second order
}

TEST(SymplecticScheme, EvaluatesTheRatesTwicePerStep) {
  int evaluations = 0;
  auto sim = one_particle(scheme("symplectic"), 1e-3, Vec<2>::Zero(), Vec<2>::Zero());
  sim->components.push_back(std::make_unique<PointForce>(0, [&](const Vec<2>&, const Vec<2>&) {
    ++evaluations;
    return Vec<2>::Zero();
  }));
  sim->initialize();
  EXPECT_EQ(evaluations, 1);
  sim->step();
  EXPECT_EQ(evaluations, 3);  // the midpoint and the step's end
}

TEST(Integrator, ListsEveryTimeLevel) {
  auto sim = one_particle(scheme("verlet"), 1e-3, Vec<2>::Zero(), Vec<2>::Zero());
  sim->components.push_back(
      std::make_unique<PointForce>(0, [](const Vec<2>&, const Vec<2>&) { return Vec<2>::Zero(); }));
  sim->initialize();
  const auto levels = sim->integrator().describe();
  ASSERT_EQ(levels.size(), 5u);
  EXPECT_EQ(levels[0], "body: x from v (drift)");
  EXPECT_EQ(levels[1], "body: v from a");
  EXPECT_EQ(levels[4], "body: count from count_rate (forward)");
  EXPECT_TRUE(sim->world.layers[0].has_scalar("clock_previous"));
  EXPECT_FALSE(sim->world.layers[0].has_scalar("count_previous"));
}
