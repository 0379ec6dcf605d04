// The classical reference for seepage through an embankment: steady unconfined flow through a 2D
// section on an impermeable base, solved by finite volumes on a uniform grid, independently of the
// SPH run. The free surface (the phreatic line) is where the pore pressure is zero; it is found on
// the fixed grid by a pressure-dependent conductivity (1 where the head is above the cell, falling
// exponentially, e-fold in a quarter of a cell, above it, so that the unsaturated zone carries
// next to no flow) and
// Picard iterations. The upstream face below the reservoir holds its level, the downstream face
// below the tailwater holds that, and above the tailwater the downstream face is a seepage face:
// held at the pressure zero (head = height) where water leaves, shut where it would enter.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace geosph {

struct EmbankmentSection {
  // The ground profile [x, z] over the base, x increasing; its ends bound the grid (a vertical
  // face where an end stands above the base). Water stands on the left up to upstream_level and
  // on the right up to downstream_level (at or below the base: none).
  std::vector<std::array<double, 2>> surface;
  double base = 0.0;
  double upstream_level = 0.0, downstream_level = 0.0;
  double top() const;    // the highest point of the ground (at least the base)
  double crest() const;  // the middle of the ground's highest points: the sides part here
};

struct PhreaticLine {
  EmbankmentSection section;
  double spacing = 0.0;
  std::size_t columns = 0, rows = 0;
  std::vector<double> head;  // per cell (cell (i, j) at j * columns + i), NaN outside the soil
  // Per column: the height of the phreatic line at its centre (the water's level above a column
  // saturated to the top under it, else the soil's surface: a seepage face; the base where dry).
  std::vector<double> line;
  double discharge = 0.0;  // q / k (m): the flow in through the upstream face per unit conductivity
  double outflow = 0.0;    // q / k out through the downstream face (equal to it when converged)
  double exit_height = 0.0;  // the highest point of the seepage face on the downstream side
  int iterations = 0;        // Picard iterations
  double change = 0.0;       // largest head change (m) in the last of them

  double x_of(std::size_t column) const {
    return section.surface.front()[0] + (static_cast<double>(column) + 0.5) * spacing;
  }
  // The phreatic line's height at x, linear between the columns' centres.
  double height_at(double x) const;
  // x, y, head, pressure head per soil cell, with a header line.
  std::string csv() const;
};

// Throws std::invalid_argument where the section is not made of whole cells of the spacing
// (its width and the highest point's height above the base) or its profile is not increasing.
PhreaticLine solve_phreatic_line(const EmbankmentSection& section, double spacing);
// The same checks without the solve (a case's check).
void check_phreatic_section(const EmbankmentSection& section, double spacing);

}  // namespace geosph
