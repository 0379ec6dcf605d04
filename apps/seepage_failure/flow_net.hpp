// The classical reference for seepage under a sheet pile: steady confined flow through a 2D flume
// section (Laplace's equation for the head), solved by finite volumes on a uniform grid,
// independently of the SPH run. Impermeable base, side walls and pile; each soil surface holds
// the level of the water above it. From the head field: Terzaghi's prism (width D/2 beside the
// pile on the downstream side, from the surface down to the tip level) and the exit gradient at
// the pile's foot, each per unit head difference.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace geosph {

struct FlumeSection {
  double left = 0.0, right = 0.0;  // side walls
  double base = 0.0;               // impermeable base
  double pile_x = 0.0;             // the pile's centre line, impermeable from its tip up
  double pile_tip = 0.0;
  double pile_thickness = 0.0;                              // a thin sheet by default
  double upstream_surface = 0.0, downstream_surface = 0.0;  // soil surfaces, held heads
  bool upstream_on_right = true;                            // the upstream side is x > pile_x
  double embedment() const { return downstream_surface - pile_tip; }  // D
};

struct FlowNet {
  FlumeSection section;
  double spacing = 0.0;
  std::size_t columns = 0, rows = 0;  // the grid over the whole section
  // Per cell (column-major rows: cell (i, j) at j * columns + i), the head above the downstream
  // level per unit head difference; NaN where the cell is not soil.
  std::vector<double> head;
  double prism_head = 0.0;     // h_a / dH: mean head on the prism's base
  double exit_gradient = 0.0;  // i D / dH at the downstream surface against the pile
  double tip_head = 0.0;       // h / dH under the middle of the pile's tip
  int iterations = 0;
  double residual = 0.0;  // of the linear solve, relative to the right-hand side

  // Terzaghi: the prism's buoyant weight over the uplift on its base, gamma' D / (gamma_w h_a).
  double prism_factor_of_safety(double head_difference, double buoyant_ratio) const {
    return buoyant_ratio * section.embedment() / (prism_head * head_difference);
  }
  // The head differences at which the prism's factor of safety, and the exit gradient over
  // i_c = gamma' / gamma_w, reach one.
  double critical_head_by_prism(double buoyant_ratio) const {
    return buoyant_ratio * section.embedment() / prism_head;
  }
  double critical_head_by_exit_gradient(double buoyant_ratio) const {
    return buoyant_ratio * section.embedment() / exit_gradient;
  }
  // x, y, head per soil cell, with a header line.
  std::string csv() const;
};

// Throws std::invalid_argument, naming the dimension, where the section is not made of whole
// cells of the spacing or is not a flume with the pile inside it.
FlowNet solve_flow_net(const FlumeSection& section, double spacing);

}  // namespace geosph
