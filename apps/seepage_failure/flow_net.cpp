#include "apps/seepage_failure/flow_net.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace geosph {
namespace {

// A length as a whole number of cells, or an error naming it.
std::size_t cells(double length, double spacing, const char* what) {
  const double n = length / spacing;
  const double whole = std::round(n);
  if (!(length > 0.0) || whole < 1.0 || std::fabs(n - whole) > 1e-6 * std::max(1.0, n)) {
    std::ostringstream m;
    m << "flow net: " << what << " (" << length << " m) is not a whole number of " << spacing
      << " m cells";
    throw std::invalid_argument(m.str());
  }
  return static_cast<std::size_t>(whole);
}

// The section with the upstream side on the right: a mirror image where it is on the left.
FlumeSection upstream_right(FlumeSection s) {
  if (s.upstream_on_right) return s;
  const double left = s.left;
  s.left = -s.right, s.right = -left, s.pile_x = -s.pile_x;
  s.upstream_on_right = true;
  return s;
}

// The grid's soil cells and their faces: five-point finite volumes, unit conductance between
// neighbours, twice that (half a cell) to a held surface head. The pile takes columns
// [pile, pile_end) above its tip (none for a thin sheet, which shuts the faces at `pile`).
struct Grid {
  std::size_t nx = 0, ny = 0, pile = 0, pile_end = 0, tip = 0, top_down = 0, top_up = 0;
  double upstream_head = 1.0;

  std::size_t top(std::size_t i) const {
    return i < pile ? top_down : (i < pile_end ? tip : top_up);
  }
  bool soil(std::size_t i, std::size_t j) const { return j < top(i); }
  std::size_t at(std::size_t i, std::size_t j) const { return j * nx + i; }
  // The face between columns i - 1 and i in row j: between soil cells, not through the pile.
  bool open_left(std::size_t i, std::size_t j) const {
    return i > 0 && soil(i - 1, j) && soil(i, j) && !(i == pile && j >= tip);
  }

  // y = A h over the soil cells (zero elsewhere); the held surfaces' heads go to the right side.
  void apply(const std::vector<double>& h, std::vector<double>& y) const {
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        if (!soil(i, j)) continue;
        const double hc = h[at(i, j)];
        double sum = 0.0;
        if (open_left(i, j)) sum += hc - h[at(i - 1, j)];
        if (i + 1 < nx && open_left(i + 1, j)) sum += hc - h[at(i + 1, j)];
        if (j > 0) sum += hc - h[at(i, j - 1)];
        if (j + 1 < top(i)) sum += hc - h[at(i, j + 1)];
        if (held(i, j)) sum += 2.0 * hc;
        y[at(i, j)] = sum;
      }
  }
  double diagonal(std::size_t i, std::size_t j) const {
    double d = (j > 0 ? 1.0 : 0.0) + (j + 1 < top(i) ? 1.0 : 0.0) + (held(i, j) ? 2.0 : 0.0);
    if (open_left(i, j)) d += 1.0;
    if (i + 1 < nx && open_left(i + 1, j)) d += 1.0;
    return d;
  }
  // The cell under a held soil surface (not under the pile's tip).
  bool held(std::size_t i, std::size_t j) const {
    return j + 1 == top(i) && (i < pile || i >= pile_end);
  }
  double surface_head(std::size_t i) const { return i >= pile_end ? upstream_head : 0.0; }
};

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

// Jacobi-preconditioned conjugate gradients (the operator is symmetric positive definite: every
// soil region touches a held surface).
int conjugate_gradients(const Grid& g, std::vector<double>& h, double& relative_residual) {
  const std::size_t n = g.nx * g.ny;
  std::vector<double> b(n, 0.0), inv_d(n, 0.0), r(n), z(n), p(n), q(n, 0.0);
  for (std::size_t j = 0; j < g.ny; ++j)
    for (std::size_t i = 0; i < g.nx; ++i) {
      if (!g.soil(i, j)) continue;
      if (g.held(i, j)) b[g.at(i, j)] = 2.0 * g.surface_head(i);
      inv_d[g.at(i, j)] = 1.0 / g.diagonal(i, j);
    }
  g.apply(h, q);
  for (std::size_t k = 0; k < n; ++k) r[k] = b[k] - q[k], z[k] = inv_d[k] * r[k];
  p = z;
  double rz = dot(r, z);
  const double norm_b = std::sqrt(dot(b, b));
  const int limit = static_cast<int>(10 * (g.nx + g.ny)) + 1000;
  int it = 0;
  for (; it < limit; ++it) {
    relative_residual = std::sqrt(dot(r, r)) / norm_b;
    if (relative_residual < 1e-12) break;
    g.apply(p, q);
    const double alpha = rz / dot(p, q);
    for (std::size_t k = 0; k < n; ++k) h[k] += alpha * p[k], r[k] -= alpha * q[k];
    for (std::size_t k = 0; k < n; ++k) z[k] = inv_d[k] * r[k];
    const double rz_next = dot(r, z);
    for (std::size_t k = 0; k < n; ++k) p[k] = z[k] + (rz_next / rz) * p[k];
    rz = rz_next;
  }
  return it;
}

}  // namespace

FlowNet solve_flow_net(const FlumeSection& given, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument("flow net: the grid spacing must be positive");
  const FlumeSection s = upstream_right(given);
  Grid g;
  g.nx = cells(s.right - s.left, spacing, "the flume's width");
  const double face = s.pile_x - 0.5 * s.pile_thickness;  // the pile's downstream face
  g.pile = cells(face - s.left, spacing, "the pile's distance from the downstream wall");
  g.pile_end = g.pile;
  if (s.pile_thickness > 0.0)
    g.pile_end += cells(s.pile_thickness, spacing, "the pile's thickness");
  if (g.pile_end >= g.nx) throw std::invalid_argument("flow net: the pile is not inside the flume");
  g.tip = cells(s.pile_tip - s.base, spacing, "the pile tip's height above the base");
  g.top_down = cells(s.downstream_surface - s.base, spacing, "the downstream soil's depth");
  g.top_up = cells(s.upstream_surface - s.base, spacing, "the upstream soil's depth");
  if (g.tip + 2 > g.top_down || g.tip + 1 > g.top_up)
    throw std::invalid_argument(
        "flow net: the pile's tip must lie in the soil, at least two cells below the downstream "
        "surface");
  g.ny = std::max(g.top_down, g.top_up);

  FlowNet net;
  net.section = given;
  net.spacing = spacing;
  net.columns = g.nx, net.rows = g.ny;
  std::vector<double> h(g.nx * g.ny, 0.0);
  net.iterations = conjugate_gradients(g, h, net.residual);

  const double D = s.embedment();
  // Prism base at the tip level, from the pile D/2 into the downstream side: the face heads
  // weighted by each cell's overlap with it.
  double sum = 0.0, width = 0.0;
  for (std::size_t i = 0; i < g.pile; ++i) {
    const double x0 = s.left + static_cast<double>(i) * spacing, x1 = x0 + spacing;
    const double overlap = std::min(x1, face) - std::max(x0, face - 0.5 * D);
    if (overlap <= 0.0) continue;
    sum += overlap * 0.5 * (h[g.at(i, g.tip - 1)] + h[g.at(i, g.tip)]);
    width += overlap;
  }
  net.prism_head = sum / width;
  // Exit gradient: a parabola through the held surface and the two cells below it, against the
  // pile (half a cell from it, where the head's slope along the surface is zero to second order).
  const double d1 = 0.5 * spacing, d2 = 1.5 * spacing;
  const double h1 = h[g.at(g.pile - 1, g.top_down - 1)], h2 = h[g.at(g.pile - 1, g.top_down - 2)];
  net.exit_gradient = D * (h1 * d2 * d2 - h2 * d1 * d1) / (d1 * d2 * (d2 - d1));
  if (g.pile_end == g.pile) {
    net.tip_head = 0.25 * (h[g.at(g.pile - 1, g.tip - 1)] + h[g.at(g.pile, g.tip - 1)] +
                           h[g.at(g.pile - 1, g.tip)] + h[g.at(g.pile, g.tip)]);
  } else {  // the row under the pile, at its middle (one cell, or the mean of two)
    const std::size_t a = (g.pile + g.pile_end - 1) / 2, b = (g.pile + g.pile_end) / 2;
    net.tip_head = 0.5 * (h[g.at(a, g.tip - 1)] + h[g.at(b, g.tip - 1)]);
  }

  net.head.assign(g.nx * g.ny, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t j = 0; j < g.ny; ++j)
    for (std::size_t i = 0; i < g.nx; ++i) {
      if (!g.soil(i, j)) continue;
      const std::size_t column = given.upstream_on_right ? i : g.nx - 1 - i;
      net.head[g.at(column, j)] = h[g.at(i, j)];
    }
  return net;
}

std::string FlowNet::csv() const {
  std::ostringstream out;
  out.precision(9);
  out << "x,y,head_per_head_difference\n";
  for (std::size_t j = 0; j < rows; ++j)
    for (std::size_t i = 0; i < columns; ++i) {
      const double v = head[j * columns + i];
      if (std::isnan(v)) continue;
      out << section.left + (static_cast<double>(i) + 0.5) * spacing << ','
          << section.base + (static_cast<double>(j) + 0.5) * spacing << ',' << v << '\n';
    }
  return out.str();
}

}  // namespace geosph
