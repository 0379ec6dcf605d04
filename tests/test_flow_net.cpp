// The flow-net solver against REFERENCES.md section 4: the heave flume (2 mm grid) gives
// h_a = 0.240 dH on Terzaghi's prism and an exit gradient of 0.209 dH/D; a deep layer (depth 9D,
// half-width 8D, surfaces level) 0.341 and 0.31, its tip head H/2 by symmetry, and converges on
// the infinitely deep layer's 0.354 and 1/pi.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "apps/seepage_failure/flow_net.hpp"

using geosph::FlumeSection;
using geosph::solve_flow_net;

namespace {
FlumeSection heave_flume() {
  FlumeSection f;
  f.left = -0.25, f.right = 0.25, f.base = 0.0;
  f.pile_x = 0.0, f.pile_tip = 0.03;
  f.upstream_surface = 0.22, f.downstream_surface = 0.07;
  return f;
}

// Embedment D = 1 in a layer 9 deep and 16 wide, both surfaces at the same level.
FlumeSection deep_layer() {
  FlumeSection f;
  f.left = -8.0, f.right = 8.0, f.base = 0.0;
  f.pile_x = 0.0, f.pile_tip = 8.0;
  f.upstream_surface = f.downstream_surface = 9.0;
  return f;
}
}  // namespace

TEST(FlowNet, HeaveFlumeAtTwoMillimetres) {
  const auto net = solve_flow_net(heave_flume(), 0.002);
  EXPECT_LT(net.residual, 1e-10);
  EXPECT_NEAR(net.prism_head, 0.240, 0.02 * 0.240);
  EXPECT_NEAR(net.exit_gradient, 0.209, 0.02 * 0.209);
  // H_c = gamma' D / (gamma_w h_a) = 0.179 m for gamma'/gamma_w = 1.0725; FS 0.81 at 0.22 m.
  EXPECT_NEAR(net.critical_head_by_prism(1.0725), 0.179, 0.02 * 0.179);
  EXPECT_NEAR(net.prism_factor_of_safety(0.22, 1.0725), 0.81, 0.02 * 0.81);
  // Each head lies between the two held ones.
  for (double h : net.head) {
    if (!std::isnan(h)) {
      ASSERT_TRUE(h >= -1e-12 && h <= 1.0 + 1e-12) << h;
    }
  }
}

TEST(FlowNet, DeepLayerAgainstTheReferenceAndTheInfinitelyDeepLayer) {
  const auto coarse = solve_flow_net(deep_layer(), 1.0 / 20);
  EXPECT_NEAR(coarse.prism_head, 0.341, 0.02 * 0.341);
  EXPECT_NEAR(coarse.exit_gradient, 0.31, 0.02 * 0.31);
  EXPECT_NEAR(coarse.tip_head, 0.5, 1e-9);  // the two sides mirror each other
  // First order in the spacing (the pile tip is a singular point): extrapolated from D/10 and
  // D/20, the infinitely deep layer's figures within 1.5 %.
  const auto coarser = solve_flow_net(deep_layer(), 1.0 / 10);
  const double prism = 2.0 * coarse.prism_head - coarser.prism_head;
  const double exit = 2.0 * coarse.exit_gradient - coarser.exit_gradient;
  EXPECT_NEAR(prism, 0.354, 0.015 * 0.354);
  EXPECT_NEAR(exit, 1.0 / std::numbers::pi, 0.015 / std::numbers::pi);
  EXPECT_GT(coarse.prism_head, coarser.prism_head);
}

TEST(FlowNet, UpstreamOnTheLeftIsTheMirrorImage) {
  auto left = heave_flume();
  left.upstream_on_right = false;
  left.pile_x = 0.1;  // the mirror of a pile at -0.1 with the upstream side on the right
  left.pile_thickness = 0.01;
  auto right = heave_flume();
  right.pile_x = -0.1;
  right.pile_thickness = 0.01;
  const auto a = solve_flow_net(left, 0.005), b = solve_flow_net(right, 0.005);
  EXPECT_NEAR(a.prism_head, b.prism_head, 1e-9);
  EXPECT_NEAR(a.exit_gradient, b.exit_gradient, 1e-9);
  ASSERT_EQ(a.head.size(), b.head.size());
  for (std::size_t j = 0; j < a.rows; ++j)
    for (std::size_t i = 0; i < a.columns; ++i) {
      const double ha = a.head[j * a.columns + i], hb = b.head[j * a.columns + a.columns - 1 - i];
      ASSERT_EQ(std::isnan(ha), std::isnan(hb));
      if (!std::isnan(ha)) {
        ASSERT_NEAR(ha, hb, 1e-9);
      }
    }
}

// A pile 10 mm thick (an SPH pile of two particle rows at dx = 5 mm): the water's path round it
// is longer, so less head reaches the prism (0.209 against 0.240 dH) and the critical head
// rises to 0.204 m; without the tip of a thin sheet, the solve converges faster.
TEST(FlowNet, AThickPileLengthensThePath) {
  auto thick = heave_flume();
  thick.pile_thickness = 0.01;
  const auto a = solve_flow_net(thick, 0.0025), b = solve_flow_net(thick, 0.00125);
  EXPECT_NEAR(b.prism_head, 0.2100, 0.002);
  EXPECT_NEAR(b.critical_head_by_prism(1.0725), 0.204, 0.002);
  EXPECT_LT(std::fabs(a.prism_head - b.prism_head), 0.01 * b.prism_head);
  EXPECT_LT(b.prism_head, solve_flow_net(heave_flume(), 0.00125).prism_head - 0.02);
  // The cells under the pile carry the flow; none above its tip.
  const double x_mid = 0.0, y_above = 0.05;
  const auto i = static_cast<std::size_t>((x_mid - thick.left) / b.spacing);
  const auto j = static_cast<std::size_t>(y_above / b.spacing);
  EXPECT_TRUE(std::isnan(b.head[j * b.columns + i]));
  EXPECT_FALSE(std::isnan(b.head[5 * b.columns + i]));
}

TEST(FlowNet, CsvListsTheSoilCells) {
  const auto net = solve_flow_net(heave_flume(), 0.01);
  const std::string csv = net.csv();
  EXPECT_EQ(csv.rfind("x,y,head_per_head_difference\n", 0), 0u);
  std::size_t lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 1u + 25u * 22u + 25u * 7u);
}

TEST(FlowNet, RefusesASectionThatIsNotWholeCells) {
  auto f = heave_flume();
  try {
    solve_flow_net(f, 0.004);  // 0.25 m is 62.5 cells
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pile's distance"), std::string::npos) << e.what();
  }
  f.pile_tip = 0.07;
  EXPECT_THROW(solve_flow_net(f, 0.01), std::invalid_argument);  // the tip at the surface
  EXPECT_THROW(solve_flow_net(heave_flume(), 0.0), std::invalid_argument);
}
