#include "apps/seepage_failure/phreatic_line.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/piecewise_linear.hpp"

namespace geosph {

double EmbankmentSection::top() const {
  double t = base;
  for (const auto& p : surface) t = std::max(t, p[1]);
  return t;
}

double EmbankmentSection::crest() const {
  const double t = top();
  double from = 1e300, to = -1e300;
  for (const auto& p : surface)
    if (p[1] >= t - 1e-12) from = std::min(from, p[0]), to = std::max(to, p[0]);
  return 0.5 * (from + to);
}

namespace {

// A face of a soil cell open to the water or the air outside: where it is (its centre's height),
// and on which side of the crest.
struct OpenFace {
  std::size_t cell = 0;
  double height = 0.0;
  bool upstream = true;
};

struct Grid {
  std::size_t nx = 0, ny = 0;
  double x0 = 0.0, base = 0.0, spacing = 0.0;
  std::vector<char> soil;           // per cell
  std::vector<OpenFace> faces;      // the open faces
  std::vector<double> conductance;  // per cell, relative, from the last iterate's pressure head

  std::size_t at(std::size_t i, std::size_t j) const { return j * nx + i; }
  double z(std::size_t j) const { return base + (static_cast<double>(j) + 0.5) * spacing; }
  bool is_soil(long i, long j) const {
    return i >= 0 && j >= 0 && i < static_cast<long>(nx) && j < static_cast<long>(ny) &&
           soil[at(static_cast<std::size_t>(i), static_cast<std::size_t>(j))];
  }
  // Between two soil cells: the mean of their conductivities.
  double between(std::size_t a, std::size_t b) const {
    return 0.5 * (conductance[a] + conductance[b]);
  }
  // f(neighbour) for each soil cell beside soil cell (i, j).
  template <class F>
  void each_neighbour(std::size_t i, std::size_t j, F f) const {
    const long li = static_cast<long>(i), lj = static_cast<long>(j);
    const std::size_t c = at(i, j);
    if (is_soil(li - 1, lj)) f(c - 1);
    if (is_soil(li + 1, lj)) f(c + 1);
    if (is_soil(li, lj - 1)) f(c - nx);
    if (is_soil(li, lj + 1)) f(c + nx);
  }
};

// y = A h over the soil cells: the conductances between neighbours, two to a held face (half a
// cell, saturated). `held`: per open face, the head it holds this iteration, or NaN.
void apply(const Grid& g, const std::vector<double>& held, const std::vector<double>& h,
           std::vector<double>& y) {
  std::fill(y.begin(), y.end(), 0.0);
  for (std::size_t j = 0; j < g.ny; ++j)
    for (std::size_t i = 0; i < g.nx; ++i) {
      const std::size_t c = g.at(i, j);
      if (!g.soil[c]) continue;
      double sum = 0.0;
      g.each_neighbour(i, j, [&](std::size_t n) { sum += g.between(c, n) * (h[c] - h[n]); });
      y[c] = sum;
    }
  for (std::size_t f = 0; f < g.faces.size(); ++f)
    if (!std::isnan(held[f])) y[g.faces[f].cell] += 2.0 * h[g.faces[f].cell];
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

// Jacobi-preconditioned conjugate gradients from h (the operator is symmetric positive definite
// while a face is held: the reservoir's always is).
void solve(const Grid& g, const std::vector<double>& held, std::vector<double>& h) {
  const std::size_t n = g.nx * g.ny;
  std::vector<double> b(n, 0.0), diag(n, 0.0), r(n), z(n), p(n), q(n, 0.0);
  for (std::size_t j = 0; j < g.ny; ++j)
    for (std::size_t i = 0; i < g.nx; ++i) {
      const std::size_t c = g.at(i, j);
      if (g.soil[c]) g.each_neighbour(i, j, [&](std::size_t m) { diag[c] += g.between(c, m); });
    }
  for (std::size_t f = 0; f < g.faces.size(); ++f)
    if (!std::isnan(held[f])) {
      b[g.faces[f].cell] += 2.0 * held[f];
      diag[g.faces[f].cell] += 2.0;
    }
  apply(g, held, h, q);
  for (std::size_t k = 0; k < n; ++k) {
    r[k] = g.soil[k] ? b[k] - q[k] : 0.0;
    z[k] = g.soil[k] ? r[k] / diag[k] : 0.0;
  }
  p = z;
  double rz = dot(r, z);
  const double norm_b = std::sqrt(dot(b, b));
  const int limit = static_cast<int>(20 * (g.nx + g.ny)) + 2000;
  for (int it = 0; it < limit && std::sqrt(dot(r, r)) > 1e-11 * norm_b; ++it) {
    apply(g, held, p, q);
    const double alpha = rz / dot(p, q);
    for (std::size_t k = 0; k < n; ++k) h[k] += alpha * p[k], r[k] -= alpha * q[k];
    for (std::size_t k = 0; k < n; ++k) z[k] = g.soil[k] ? r[k] / diag[k] : 0.0;
    const double rz_next = dot(r, z);
    for (std::size_t k = 0; k < n; ++k) p[k] = z[k] + (rz_next / rz) * p[k];
    rz = rz_next;
  }
}

}  // namespace

void check_phreatic_section(const EmbankmentSection& s, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument("phreatic line: the spacing must be positive");
  if (s.surface.size() < 2)
    throw std::invalid_argument("phreatic line: the profile needs at least two points");
  for (std::size_t k = 1; k < s.surface.size(); ++k)
    if (!(s.surface[k][0] > s.surface[k - 1][0]))
      throw std::invalid_argument("phreatic line: the profile's x must increase");
  const double width = s.surface.back()[0] - s.surface.front()[0];
  const double cells = std::round(width / spacing);
  if (cells < 2.0 || std::fabs(width / spacing - cells) > 1e-6 * cells) {
    std::ostringstream m;
    m << "phreatic line: the section's width (" << width << " m) is not a whole number of "
      << spacing << " m cells";
    throw std::invalid_argument(m.str());
  }
  if (!(s.top() > s.base))
    throw std::invalid_argument("phreatic line: the ground is not above the base");
  if (!(s.upstream_level > s.base))
    throw std::invalid_argument("phreatic line: the reservoir's level is not above the base");
}

PhreaticLine solve_phreatic_line(const EmbankmentSection& s, double spacing) {
  check_phreatic_section(s, spacing);
  const double cells = std::round((s.surface.back()[0] - s.surface.front()[0]) / spacing);
  const double top = s.top(), crest = s.crest();  // the up- and downstream sides part at crest
  const PiecewiseLinear ground(s.surface);

  Grid g;
  g.nx = static_cast<std::size_t>(cells);
  g.ny = static_cast<std::size_t>(std::ceil((top - s.base) / spacing - 1e-9));
  g.x0 = s.surface.front()[0], g.base = s.base, g.spacing = spacing;
  g.soil.assign(g.nx * g.ny, 0);
  for (std::size_t j = 0; j < g.ny; ++j)
    for (std::size_t i = 0; i < g.nx; ++i)
      g.soil[g.at(i, j)] = g.z(j) < ground.at(g.x0 + (static_cast<double>(i) + 0.5) * spacing);
  for (std::size_t j = 0; j < g.ny; ++j)
    for (std::size_t i = 0; i < g.nx; ++i) {
      if (!g.soil[g.at(i, j)]) continue;
      const long li = static_cast<long>(i), lj = static_cast<long>(j);
      const double x = g.x0 + (static_cast<double>(i) + 0.5) * spacing, z = g.z(j);
      if (!g.is_soil(li, lj + 1)) g.faces.push_back({g.at(i, j), z + 0.5 * spacing, x < crest});
      if (!g.is_soil(li - 1, lj)) g.faces.push_back({g.at(i, j), z, x - 0.5 * spacing < crest});
      if (!g.is_soil(li + 1, lj)) g.faces.push_back({g.at(i, j), z, x + 0.5 * spacing < crest});
    }

  PhreaticLine out;
  out.section = s;
  out.spacing = spacing;
  out.columns = g.nx, out.rows = g.ny;
  const std::size_t n = g.nx * g.ny;
  std::vector<double> h(n, s.upstream_level), next;
  g.conductance.assign(n, 1.0);
  std::vector<double> held(g.faces.size());  // per open face: the head it holds, or NaN
  const double fringe = 0.25 * spacing;      // the unsaturated conductivity's fall, e-fold
  auto hold = [&](const std::vector<double>& head) {
    for (std::size_t f = 0; f < g.faces.size(); ++f) {
      const OpenFace& o = g.faces[f];
      double v = std::numeric_limits<double>::quiet_NaN();
      if (o.upstream) {
        if (o.height < s.upstream_level) v = s.upstream_level;
      } else if (o.height < s.downstream_level) {
        v = s.downstream_level;
      } else if (head[o.cell] > o.height) {
        v = o.height;  // a seepage face where water leaves
      }
      held[f] = v;
    }
  };
  const int limit = 400;
  for (out.iterations = 1; out.iterations <= limit; ++out.iterations) {
    for (std::size_t j = 0; j < g.ny; ++j)
      for (std::size_t i = 0; i < g.nx; ++i) {
        const std::size_t c = g.at(i, j);
        const double p = h[c] - g.z(j);
        g.conductance[c] = p >= 0.0 ? 1.0 : std::max(1e-9, std::exp(p / fringe));
      }
    hold(h);
    next = h;
    solve(g, held, next);
    out.change = 0.0;
    // Half steps: the conductivity's switch from one iterate to the next would otherwise swing.
    for (std::size_t c = 0; c < n; ++c)
      if (g.soil[c]) {
        const double step = 0.5 * (next[c] - h[c]);
        out.change = std::max(out.change, std::fabs(step));
        h[c] += step;
      }
    if (out.change < 1e-9 * (s.upstream_level - s.base)) break;
  }

  out.head.assign(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t c = 0; c < n; ++c)
    if (g.soil[c]) out.head[c] = h[c];
  hold(h);
  out.exit_height = s.base;
  for (std::size_t f = 0; f < g.faces.size(); ++f) {
    if (std::isnan(held[f])) continue;
    const double q = 2.0 * (held[f] - h[g.faces[f].cell]);
    if (g.faces[f].upstream) {
      out.discharge += q;
    } else {
      out.outflow -= q;
      if (held[f] == g.faces[f].height)
        out.exit_height = std::max(out.exit_height, g.faces[f].height);
    }
  }
  // The line up each column: where the pressure head crosses zero between cell centres.
  out.line.assign(g.nx, s.base);
  for (std::size_t i = 0; i < g.nx; ++i) {
    double line = s.base;
    std::size_t j = 0;
    for (; j < g.ny && g.soil[g.at(i, j)]; ++j) {
      const double p = h[g.at(i, j)] - g.z(j);
      if (p >= 0.0) {
        line = g.z(j) + std::min(p, 0.5 * spacing);
        continue;
      }
      if (j > 0) {
        const double below = h[g.at(i, j - 1)] - g.z(j - 1);
        line = g.z(j - 1) + spacing * below / (below - p);
      }
      break;
    }
    const double water = out.x_of(i) < crest ? s.upstream_level : s.downstream_level;
    if (j == 0 && !g.soil[g.at(i, 0)]) line = std::max(s.base, water);  // no soil: the water's
    if (j > 0 && (j == g.ny || !g.soil[g.at(i, j)]) && h[g.at(i, j - 1)] - g.z(j - 1) >= 0.0) {
      // Saturated to the top: the water above it, or the ground (a seepage face).
      const double surface = std::min(ground.at(out.x_of(i)), g.z(j - 1) + 0.5 * spacing);
      line = std::max(surface, water);
    }
    out.line[i] = line;
  }
  return out;
}

double PhreaticLine::height_at(double x) const {
  if (line.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double u = (x - section.surface.front()[0]) / spacing - 0.5;
  if (u <= 0.0) return line.front();
  if (u >= static_cast<double>(line.size() - 1)) return line.back();
  const std::size_t i = static_cast<std::size_t>(u);
  const double f = u - static_cast<double>(i);
  return (1.0 - f) * line[i] + f * line[i + 1];
}

std::string PhreaticLine::csv() const {
  std::ostringstream out;
  out.precision(9);
  out << "x,y,head,pressure_head\n";
  for (std::size_t j = 0; j < rows; ++j)
    for (std::size_t i = 0; i < columns; ++i) {
      const double v = head[j * columns + i];
      if (std::isnan(v)) continue;
      const double y = section.base + (static_cast<double>(j) + 0.5) * spacing;
      out << x_of(i) << ',' << y << ',' << v << ',' << v - y << '\n';
    }
  return out.str();
}

}  // namespace geosph
