// Particles that enter and leave a layer during a run: placed by their phase with every field
// set (pore water at its partial density), ids never reused, and a restart in the middle of it
// continues bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "apps/case/case_builder.hpp"
#include "core/run/io/checkpoint.hpp"

using namespace geosph;
namespace fs = std::filesystem;

namespace {
const std::string submerged =
    std::string(GEOSPH_SOURCE_DIR) + "/cases/submerged_soil/submerged_soil.yaml";

std::unique_ptr<Case<2>> build_submerged() {
  return build_case<2>(Config::load_file(submerged, {"particles.dx=0.04"}),
                       builtin_registries<2>());
}

// Every 4 steps: the water particle highest up leaves, and one enters, alternately into the
// free water and into the soil's pores.
class Exchanger final : public Component<2> {
 public:
  explicit Exchanger(std::size_t water) : water_(water) {}
  std::string name() const override { return "exchanger"; }
  void exchange(const World<2>& w, ParticleChanges<2>& ch) override {
    if (w.step % 4 != 0) return;
    const auto& L = w.layers[water_];
    std::size_t top = 0;
    for (std::size_t i = 1; i < L.owned(); ++i)
      if (L.x[i][1] > L.x[top][1]) top = i;
    ch.remove(water_, top);
    const bool in_soil = (w.step / 4) % 2 == 1;
    ch.add(water_, {Vec<2>(0.12, in_soil ? 0.32 : 0.92), Vec<2>::Zero(), 1.0});
  }

 private:
  std::size_t water_;
};

void expect_same(const World<2>& a, const World<2>& b) {
  ASSERT_EQ(a.step, b.step);
  EXPECT_EQ(a.t, b.t);
  for (std::size_t l = 0; l < a.layers.size(); ++l) {
    const auto &A = a.layers[l], &B = b.layers[l];
    ASSERT_EQ(A.size(), B.size()) << A.name();
    EXPECT_EQ(A.next_id(), B.next_id()) << A.name();
    EXPECT_EQ(A.id, B.id) << A.name();
    EXPECT_EQ(A.x, B.x) << A.name();
    EXPECT_EQ(A.v, B.v) << A.name();
    EXPECT_EQ(A.rho, B.rho) << A.name();
    EXPECT_EQ(A.m, B.m) << A.name();
    for (const auto& [k, f] : A.scalars()) EXPECT_EQ(f, B.scalar(k)) << A.name() << " " << k;
    for (const auto& [k, f] : A.vectors()) EXPECT_EQ(f, B.vector(k)) << A.name() << " " << k;
    for (const auto& [k, f] : A.tensors()) EXPECT_EQ(f, B.tensor(k)) << A.name() << " " << k;
  }
}
}  // namespace

TEST(ParticleSet, IdsAreNeverReused) {
  ParticleSet<2> L("water");
  for (int k = 0; k < 3; ++k) L.push_back(Vec<2>(k, 0), Vec<2>::Zero(), 1.0, 1.0);
  L.remove({false, true, false});
  L.push_back(Vec<2>(5, 0), Vec<2>::Zero(), 1.0, 1.0);
  EXPECT_EQ(L.id, (std::vector<std::int64_t>{0, 2, 3}));
  EXPECT_EQ(L.next_id(), 4);
}

TEST(ParticleChanges, EnteringPoreWaterTakesItsPartialDensity) {
  auto cs = build_submerged();
  auto& sim = cs->sim;
  sim.initialize();
  auto& W = sim.world.layers[sim.world.layer_index("water")];
  // A particle of the pore water, deep in the soil, and one of the free water above it.
  std::size_t deep = 0, free = 0;
  for (std::size_t i = 0; i < W.size(); ++i) {
    if (std::abs(W.x[i][0] - W.x[0][0]) > 1e-9) continue;
    if (W.x[i][1] < W.x[deep][1] || std::abs(W.x[deep][0] - W.x[0][0]) > 1e-9) deep = i;
    if (W.x[i][1] > W.x[free][1]) free = i;
  }
  ASSERT_LT(W.scalar(kPorosity)[deep], 0.5);
  ParticleChanges<2> ch;
  ch.reset(sim.world.layers.size());
  const std::size_t water = sim.world.layer_index("water");
  for (std::size_t i : {deep, free}) ch.add(water, {W.x[i], Vec<2>::Zero(), 1.0});
  const std::size_t n = W.size();
  const std::int64_t next = W.next_id();
  sim.change_particles(ch);
  ASSERT_EQ(W.size(), n + 2);
  // Placed where a particle already is, each entering particle gets its density and mass, and
  // its previous time levels are its own values.
  for (std::size_t k = 0; k < 2; ++k) {
    const std::size_t old = k == 0 ? deep : free, neu = n + k;
    EXPECT_EQ(W.rho[neu], W.rho[old]) << k;
    EXPECT_EQ(W.m[neu], W.m[old]) << k;
    EXPECT_EQ(W.scalar("density_previous")[neu], W.rho[neu]) << k;
    EXPECT_EQ(W.id[neu], next + static_cast<std::int64_t>(k));
  }
  EXPECT_LT(W.rho[n], 0.5 * W.rho[n + 1]);  // pore water: n rho_w
}

TEST(ParticleChanges, RestartInTheMiddleContinuesBitForBit) {
  const fs::path dir = fs::path(testing::TempDir()) / "geosph_particle_changes";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string checkpoint = (dir / "mid.h5").string();

  auto a = build_submerged();
  const std::size_t water = a->sim.world.layer_index("water");
  a->sim.components.push_back(std::make_unique<Exchanger>(water));
  a->sim.initialize();
  const std::size_t start = a->sim.world.layers[water].size();
  for (int k = 0; k < 20; ++k) a->sim.step();
  StateMap state;
  for (const auto& c : a->sim.components) c->save_state(state);
  write_checkpoint<2>(checkpoint, a->sim.world, state, "");
  for (int k = 0; k < 20; ++k) a->sim.step();

  auto b = build_submerged();
  b->sim.components.push_back(std::make_unique<Exchanger>(water));
  StateMap loaded;
  read_checkpoint<2>(checkpoint, b->sim.world, loaded);
  for (auto& c : b->sim.components) c->load_state(loaded);
  b->sim.world.rebuild_neighbours();
  for (int k = 0; k < 20; ++k) b->sim.step();
  expect_same(a->sim.world, b->sim.world);

  // Ten exchanges (steps 4, 8, ..., 40): as many in as out, every id once, none reused.
  const auto& W = a->sim.world.layers[water];
  EXPECT_EQ(W.size(), start);
  const std::set<std::int64_t> ids(W.id.begin(), W.id.end());
  EXPECT_EQ(ids.size(), W.size());
  EXPECT_EQ(W.next_id(), static_cast<std::int64_t>(start) + 10);
  EXPECT_EQ(*ids.rbegin(), W.next_id() - 1);  // the last one in is still there
}
