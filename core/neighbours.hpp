// Cell-linked list on one grid shared by all layers (cells at least the kernel support wide),
// rebuilt each step by a counting sort; queries within a layer and between two layers walk the
// same cells. On a periodic axis the grid spans the period and wraps, and x_ij crosses the seam.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/particles.hpp"
#include "core/periodic.hpp"

namespace geosph {

// Per-layer view of the grid: particles of cell c are order[start[c] .. start[c+1]).
struct CellList {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> order;
};

template <int D>
class NeighbourSearch {
 public:
  double cell_size() const { return support_; }
  std::size_t cell_count() const { return total_; }
  const CellList& cells(std::size_t layer) const { return lists_[layer]; }

  // Grid over the bounding box of every layer, or over [*lo, *hi] where given (a distributed
  // run's whole domain; over the period on a periodic axis, whose particles must lie in
  // [min, min + length)), then one cell list per layer.
  void rebuild(const std::vector<ParticleSet<D>>& layers, double support,
               const Periodicity<D>& periodic = {}, const Vec<D>* given_lo = nullptr,
               const Vec<D>* given_hi = nullptr) {
    support_ = support;
    periodic_ = periodic;
    periodic_any_ = periodic.any();
    std::array<double, D> lo_a, hi_a;
    lo_a.fill(std::numeric_limits<double>::max());
    hi_a.fill(std::numeric_limits<double>::lowest());
    for (int d = 0; given_lo && given_hi && d < D; ++d) {
      lo_a[d] = (*given_lo)[d];
      hi_a[d] = (*given_hi)[d];
    }
    for (const auto& l : layers) {
      if (given_lo && given_hi) break;
      const long n = static_cast<long>(l.x.size());
      for (int d = 0; d < D; ++d) {
        double a = lo_a[d], b = hi_a[d];
#pragma omp parallel for schedule(static) reduction(min : a) reduction(max : b)
        for (long i = 0; i < n; ++i) {
          a = std::min(a, l.x[i][d]);
          b = std::max(b, l.x[i][d]);
        }
        lo_a[d] = a;
        hi_a[d] = b;
      }
    }
    Vec<D> lo, hi;
    for (int d = 0; d < D; ++d) {
      lo[d] = lo_a[d];
      hi[d] = hi_a[d];
    }
    if (lo[0] > hi[0]) lo = hi = Vec<D>::Zero();
    total_ = 1;
    for (int d = 0; d < D; ++d) {
      if (periodic.axis[d]) {
        // A whole number of cells over the period, each at least the support: three at least,
        // so that the cells around any cell are three distinct ones.
        dims_[d] = static_cast<int>(std::floor(periodic.length[d] / support));
        if (dims_[d] < 3)
          throw std::invalid_argument(
              "a periodic axis must be at least three kernel supports long");
        origin_[d] = periodic.min[d];
        inv_cell_[d] = dims_[d] / periodic.length[d];
      } else {
        origin_[d] = lo[d] - support;
        inv_cell_[d] = 1.0 / support;
        dims_[d] = static_cast<int>(std::floor((hi[d] - origin_[d]) * inv_cell_[d])) + 2;
      }
      total_ *= static_cast<std::size_t>(dims_[d]);
    }
    lists_.resize(layers.size());
    for (std::size_t l = 0; l < layers.size(); ++l) fill(layers[l], lists_[l]);
  }

  std::size_t cell_index(const Vec<D>& x) const {
    std::size_t c = 0;
    for (int d = D - 1; d >= 0; --d) {
      int k = static_cast<int>((x[d] - origin_[d]) * inv_cell_[d]);
      k = std::clamp(k, 0, dims_[d] - 1);
      c = c * static_cast<std::size_t>(dims_[d]) + static_cast<std::size_t>(k);
    }
    return c;
  }

  // Calls f(j, x_i - x_j, r^2) for every particle j of `layer` with r < the support.
  template <class F>
  void visit(const Vec<D>& xi, std::size_t layer, const std::vector<Vec<D>>& xs, F&& f) const {
    const CellList& cl = lists_[layer];
    const double r2max = support_ * support_;
    if (periodic_any_) {
      visit_periodic(cl, xi, xs, r2max, f);
      return;
    }
    std::array<int, D> c;
    for (int d = 0; d < D; ++d)
      c[d] = std::clamp(static_cast<int>((xi[d] - origin_[d]) * inv_cell_[d]), 1, dims_[d] - 2);
    // Neighbour cells are visited row by row, so that each row is one contiguous range.
    if constexpr (D == 2) {
      for (int dy = -1; dy <= 1; ++dy) {
        const std::size_t row = static_cast<std::size_t>(c[1] + dy) * dims_[0];
        scan(cl, row + c[0] - 1, row + c[0] + 2, xi, xs, r2max, f);
      }
    } else if constexpr (D == 3) {
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy) {
          const std::size_t row =
              (static_cast<std::size_t>(c[2] + dz) * dims_[1] + (c[1] + dy)) * dims_[0];
          scan(cl, row + c[0] - 1, row + c[0] + 2, xi, xs, r2max, f);
        }
    } else {
      scan(cl, c[0] - 1, c[0] + 2, xi, xs, r2max, f);
    }
  }

  // Order that sorts a layer by cell; applying it keeps neighbours close in memory.
  const std::vector<std::uint32_t>& cell_order(std::size_t layer) const {
    return lists_[layer].order;
  }

 private:
  // Cell by cell: a neighbour cell across the seam is taken with x_i moved by the period, so
  // that x_ij is the pair's distance through the seam.
  template <class F>
  void visit_periodic(const CellList& cl, Vec<D> xi, const std::vector<Vec<D>>& xs, double r2max,
                      F& f) const {
    periodic_.wrap(xi);  // a point given outside the period (a wall's image) is taken inside it
    std::array<int, D> c;
    for (int d = 0; d < D; ++d) {
      const int lo = periodic_.axis[d] ? 0 : 1, hi = dims_[d] - (periodic_.axis[d] ? 1 : 2);
      c[d] = std::clamp(static_cast<int>(std::floor((xi[d] - origin_[d]) * inv_cell_[d])), lo, hi);
    }
    constexpr int kCells = D == 1 ? 3 : D == 2 ? 9 : 27;
    for (int m = 0; m < kCells; ++m) {
      std::size_t cell = 0;
      Vec<D> at = xi;
      int rest = m;
      std::array<int, D> k;
      for (int d = 0; d < D; ++d) {
        k[d] = c[d] + rest % 3 - 1;
        rest /= 3;
        if (k[d] < 0) {
          k[d] += dims_[d];
          at[d] += periodic_.length[d];
        } else if (k[d] >= dims_[d]) {
          k[d] -= dims_[d];
          at[d] -= periodic_.length[d];
        }
      }
      for (int d = D - 1; d >= 0; --d) cell = cell * static_cast<std::size_t>(dims_[d]) + k[d];
      scan(cl, cell, cell + 1, at, xs, r2max, f);
    }
  }

  template <class F>
  static void scan(const CellList& cl, std::size_t c0, std::size_t c1, const Vec<D>& xi,
                   const std::vector<Vec<D>>& xs, double r2max, F& f) {
    for (std::uint32_t k = cl.start[c0], end = cl.start[c1]; k < end; ++k) {
      const std::uint32_t j = cl.order[k];
      const Vec<D> xij = xi - xs[j];
      const double r2 = xij.squaredNorm();
      if (r2 < r2max) f(j, xij, r2);
    }
  }

  // Counting sort by cell: the cell indices in parallel, the counts and placement in one pass each;
  // then each cell's particles by id, so that a particle's neighbours come in an order that
  // neither the storage order nor the ranks of a distributed run change.
  void fill(const ParticleSet<D>& layer, CellList& cl) {
    const std::size_t n = layer.size();
    cl.start.assign(total_ + 1, 0);
    cell_of_.resize(n);
    cl.order.resize(n);
    const long count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < count; ++i)
      cell_of_[i] = static_cast<std::uint32_t>(cell_index(layer.x[i]));
    for (std::size_t i = 0; i < n; ++i) ++cl.start[cell_of_[i] + 1];
    for (std::size_t c = 0; c < total_; ++c) cl.start[c + 1] += cl.start[c];
    fill_position_.assign(cl.start.begin(), cl.start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      cl.order[fill_position_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    const long cells = static_cast<long>(total_);
    const std::int64_t* id = layer.id.data();
    std::uint32_t* order = cl.order.data();
    // Insertion sort: a handful of particles a cell, nearly in order after a sort by cell.
#pragma omp parallel for schedule(static)
    for (long c = 0; c < cells; ++c)
      for (std::uint32_t k = cl.start[c] + 1; k < cl.start[c + 1]; ++k) {
        const std::uint32_t j = order[k];
        std::uint32_t m = k;
        for (; m > cl.start[c] && id[order[m - 1]] > id[j]; --m) order[m] = order[m - 1];
        order[m] = j;
      }
  }

  double support_ = 1.0;
  Vec<D> inv_cell_ = Vec<D>::Ones();
  Vec<D> origin_ = Vec<D>::Zero();
  Periodicity<D> periodic_;
  bool periodic_any_ = false;
  std::array<int, D> dims_{};
  std::size_t total_ = 0;
  std::vector<CellList> lists_;
  // Scratch of fill(), shared by the layers and kept, so that a step allocates nothing.
  std::vector<std::uint32_t> cell_of_, fill_position_;
};

}  // namespace geosph
