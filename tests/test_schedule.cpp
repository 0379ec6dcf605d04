// The step as a stage list: the order follows what the stages read and write, a missing producer
// and a cycle are errors naming the fields, halo marks sit where a neighbour-read field was last
// written; and a new coupling is one factory plus one registration line (the example of
// docs/ARCHITECTURE.md, built and run here).
#include <gtest/gtest.h>

#include <cmath>

#include "apps/case/case_builder.hpp"
#include "core/pair_loop.hpp"
#include "core/schedule.hpp"

using namespace geosph;

namespace {
Stage<2> stage(std::string name, std::vector<std::string> neighbour_reads,
               std::vector<std::string> writes, std::vector<std::string> reads = {}) {
  return {std::move(name), "a", {}, std::move(neighbour_reads), std::move(reads), std::move(writes),
          [](World<2>&) {}};
}
std::vector<std::string> names(const Schedule<2>& s) {
  std::vector<std::string> out;
  for (const auto& st : s.stages) out.push_back(st.name);
  return out;
}
}  // namespace

TEST(Schedule, ReadersRunAfterTheirProducersWhateverTheDeclaredOrder) {
  const std::set<std::string> given{"a.x", "a.rho"};
  const auto s = make_schedule<2>(
      {stage("rates", {"a.x", "a.p"}, {"a.acc"}), stage("pressure", {}, {"a.p"}, {"a.rho"}),
       stage("other", {"a.x"}, {"a.q"})},
      given, given);
  EXPECT_EQ(names(s), (std::vector<std::string>{"pressure", "rates", "other"}));
  // Halo: the moved positions before the first neighbour read, the pressure after its writer.
  EXPECT_EQ(s.halo[0], std::vector<std::string>{});
  EXPECT_EQ(s.halo[1], (std::vector<std::string>{"a.x", "a.p"}));
  EXPECT_EQ(s.halo[2], std::vector<std::string>{});
}

TEST(Schedule, WritersOfOneFieldKeepTheirDeclaredOrder) {
  const std::set<std::string> given{"a.x"};
  const auto s =
      make_schedule<2>({stage("drag", {"a.x"}, {"a.acc"}), stage("rates", {"a.p"}, {"a.acc"}),
                        stage("pressure", {}, {"a.p"})},
                       given, given);
  EXPECT_EQ(names(s), (std::vector<std::string>{"drag", "pressure", "rates"}));
}

TEST(Schedule, MissingProducerAndCycleNameTheFields) {
  try {
    make_schedule<2>({stage("rates", {"a.p"}, {"a.acc"})}, {}, {});
    FAIL();
  } catch (const ScheduleError& e) {
    EXPECT_NE(std::string(e.what()).find("'a.p' (read by rates)"), std::string::npos) << e.what();
  }
  try {
    make_schedule<2>({stage("one", {"a.q"}, {"a.p"}), stage("two", {"a.p"}, {"a.q"})}, {}, {});
    FAIL();
  } catch (const ScheduleError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cycle"), std::string::npos) << m;
    EXPECT_NE(m.find("one (reads a.q)"), std::string::npos) << m;
    EXPECT_NE(m.find("two (reads a.p)"), std::string::npos) << m;
  }
}

// A user's coupling: a linear drag of one layer toward the kernel-weighted velocity of another,
// dv_i/dt = rate (sum V_j v_j W / sum V_j W - v_i). One class, one registration line.
namespace {
template <int D>
class LinearDrag final : public Component<D> {
 public:
  LinearDrag(std::size_t dst, std::size_t src, double rate) : dst_(dst), src_(src), rate_(rate) {}
  std::string name() const override { return "linear drag"; }
  std::vector<Stage<D>> stages(const World<D>& w) override {
    const std::string dst = w.layers[dst_].name(), src = w.layers[src_].name();
    return {{"linear drag",
             dst,
             {src},
             fields_of(src, {"x", "v", "m", "rho"}),
             fields_of(dst, {"x", "v"}),
             fields_of(dst, {"a"}),
             [this](World<D>& world) { drag(world); }}};
  }

 private:
  void drag(World<D>& w) {
    struct Pairs {
      struct Acc {
        Vec<D> vw = Vec<D>::Zero();
        double w = 0.0;
      };
      ParticleSet<D>& self;
      double rate;
      Acc initialize(std::size_t) const { return {}; }
      void interact(Acc& a, std::size_t, const Source<D>& s, std::uint32_t j,
                    const Pair<D>& p) const {
        const double vol = s.set->m[j] / s.set->rho[j];
        a.vw += vol * p.w * s.set->v[j];
        a.w += vol * p.w;
      }
      void update(std::size_t i, const Acc& a) const {
        if (a.w > 0.0) self.a[i] += rate * (a.vw / a.w - self.v[i]);
      }
    } pairs{w.layers[dst_], rate_};
    run_interaction<D>(w.neighbours, dst_, w.layers[dst_], {{src_, &w.layers[src_]}}, w.kernel,
                       pairs);
  }
  std::size_t dst_, src_;
  double rate_;
};

const char* kTwoLayers = R"(name: drag
particles: {dx: 0.05}
gravity: [0, 0]
time: {end: 0.05}
phases:
  - {name: water, model: water, eos: {model: tait, sound_speed: 20}, initial_pressure: none,
     blocks: [{min: [0, 0], max: [0.5, 0.5]}]}
  - {name: tracer, model: water, eos: {model: tait, sound_speed: 20}, initial_pressure: none,
     blocks: [{min: [0, 0], max: [0.5, 0.5], velocity: [1, 0]}]}
)";

double mean_speed(const ParticleSet<2>& L) {
  double s = 0.0;
  for (std::size_t i = 0; i < L.size(); ++i) s += L.v[i].norm();
  return s / static_cast<double>(L.size());
}
}  // namespace

TEST(NewCoupling, IsOneClassAndOneRegistrationLine) {
  Registries<2> reg = builtin_registries<2>();
  reg.couplings.add("linear_drag",
                    [](const Config& c, CouplingContext<2>& ctx) -> std::unique_ptr<Component<2>> {
                      ctx.overlapping = true;  // the tracer shares the water's space
                      return std::make_unique<LinearDrag<2>>(ctx.between[0]->layer(),
                                                             ctx.between[1]->layer(),
                                                             c.number("rate", Range::positive()));
                    },
                    {{"rate", "1/s", NAN, 0.0, 1e300, "drag rate", true}});
  const std::string with = std::string(kTwoLayers) +
                           "couplings:\n  - {model: linear_drag, between: [tracer, water], "
                           "rate: 50}\n";
  auto coupled = build_case<2>(Config::load_string(with, "drag.yaml"), reg);
  auto& sim = coupled->sim;
  const auto order = describe(sim.schedule());
  EXPECT_NE(order.find("linear drag  [tracer <- water]"), std::string::npos) << order;
  sim.initialize();
  for (int k = 0; k < 20; ++k) sim.step();
  const double t = sim.world.t;
  const double v = mean_speed(sim.world.layers[sim.world.layer_index("tracer")]);
  // The tracer starts at 1 m/s over still water: the drag relaxes it as exp(-rate t).
  EXPECT_GT(t, 0.005);
  EXPECT_NEAR(v, std::exp(-50.0 * t), 0.05) << "after " << t << " s";
  // Without a coupling that lets them share space, two overlapping layers are refused.
  EXPECT_THROW(build_case<2>(Config::load_string(kTwoLayers, "free.yaml"), reg), ConfigError);
}
