// The seepage drag solved implicitly for both layers at once, so that it conserves momentum
// exactly (to the solver's tolerance) at any step: for every soil and water particle
//   m_i v_i + s sum_j K_ij (v_i - v_j) + s E_i (v_i - p_i) = m_i (v_base,i + s a_i),
// K_ij = K_ji the drag of the pair (kg/s; the same per-pair terms the frozen-partner update sums),
// E_i the one-sided part a wall passes to the water beside it (toward the frozen partner p_i).
// The matrix is symmetric positive definite; Jacobi-preconditioned conjugate gradients, one per
// axis, with sums in fixed chunks (the same answer on any thread count). The water rows come
// from the water <- soil loop; the soil rows are their transpose.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "core/simulation.hpp"

namespace geosph {

template <int D>
class PairDragSolve {
 public:
  static constexpr double kTolerance = 1e-12;  // relative, in the preconditioned norm
  static constexpr double kAcceptable = 1e-8;  // below it a solve out of iterations still stands
  static constexpr int kMaxIterations = 1000;

  // Water rows: the number of soil partners of each water particle, set by the counting loop.
  std::vector<std::uint32_t> partners;

  // Row starts from `partners`, and room for the pairs the fill loop writes.
  void layout() {
    const std::size_t n = partners.size();
    water_start_.resize(n + 1);
    water_start_[0] = 0;
    for (std::size_t i = 0; i < n; ++i) water_start_[i + 1] = water_start_[i] + partners[i];
    soil_of_.resize(water_start_[n]);
    coupling_.resize(water_start_[n]);
    extension_.assign(n, 0.0);
    extension_partner_.assign(n, Vec<D>::Zero());
  }
  std::size_t row_start(std::size_t water) const { return water_start_[water]; }
  // Written by the fill loop, each water row by its own particle.
  std::uint32_t* soil_of() { return soil_of_.data(); }
  double* coupling() { return coupling_.data(); }
  void set_extension(std::size_t water, double e, const Vec<D>& partner) {
    extension_[water] = e;
    extension_partner_[water] = partner;
  }

  // The soil rows: the water rows transposed, each row in water order (serial, deterministic).
  void transpose(std::size_t soil_rows) {
    soil_start_.assign(soil_rows + 1, 0);
    for (std::uint32_t j : soil_of_) ++soil_start_[j + 1];
    for (std::size_t j = 0; j < soil_rows; ++j) soil_start_[j + 1] += soil_start_[j];
    cursor_.assign(soil_start_.begin(), soil_start_.end() - 1);
    water_of_.resize(soil_of_.size());
    soil_coupling_.resize(soil_of_.size());
    const std::size_t n = partners.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = water_start_[i]; k < water_start_[i + 1]; ++k) {
        const std::size_t at = cursor_[soil_of_[k]]++;
        water_of_[at] = static_cast<std::uint32_t>(i);
        soil_coupling_[at] = coupling_[k];
      }
  }

  // Solves the coming velocity update v = base + s a of both layers with the drag implicit and
  // writes it back as their accelerations; returns the iterations taken.
  int solve(ParticleSet<D>& soil, ParticleSet<D>& water, const std::vector<Vec<D>>& soil_base,
            const std::vector<Vec<D>>& water_base, double s) {
    const std::size_t ns = soil_start_.size() - 1, nw = partners.size(), n = ns + nw;
    diagonal_.resize(n);
    x_.resize(n);
    r_.resize(n);
    z_.resize(n);
    p_.resize(n);
    q_.resize(n);
    const long rows = static_cast<long>(n);
    // Right-hand side in r, diagonal, and the frozen-partner update as the first guess.
#pragma omp parallel for schedule(static)
    for (long row = 0; row < rows; ++row) {
      const auto i = static_cast<std::size_t>(row);
      const bool is_soil = i < ns;
      const std::size_t k = is_soil ? i : i - ns;
      const ParticleSet<D>& L = is_soil ? soil : water;
      const Vec<D>& base = is_soil ? soil_base[k] : water_base[k];
      Vec<D> b = L.m[k] * (base + s * L.a[k]);
      double sum = 0.0;
      Vec<D> partner_sum = Vec<D>::Zero();
      if (is_soil) {
        for (std::size_t e = soil_start_[k]; e < soil_start_[k + 1]; ++e) {
          sum += soil_coupling_[e];
          partner_sum += soil_coupling_[e] * water.v[water_of_[e]];
        }
      } else {
        for (std::size_t e = water_start_[k]; e < water_start_[k + 1]; ++e) {
          sum += coupling_[e];
          partner_sum += coupling_[e] * soil.v[soil_of_[e]];
        }
        sum += extension_[k];
        b += s * extension_[k] * extension_partner_[k];
      }
      diagonal_[i] = L.m[k] + s * sum;
      r_[i] = b;
      x_[i] = (b + s * partner_sum) / diagonal_[i];
    }
    const auto b_norm = sums_of(n, [&](std::size_t i) { return weighted(r_[i], r_[i], i); });
    // r = b - A x, z = r / d, p = z.
    multiply(x_, q_, ns, s);
#pragma omp parallel for schedule(static)
    for (long row = 0; row < rows; ++row) {
      const auto i = static_cast<std::size_t>(row);
      r_[i] -= q_[i];
      z_[i] = r_[i] / diagonal_[i];
      p_[i] = z_[i];
    }
    auto rz = sums_of(n, [&](std::size_t i) { return r_[i].cwiseProduct(z_[i]); });
    int it = 0;
    while (!converged(rz, b_norm, kTolerance)) {
      if (it == kMaxIterations) {
        if (converged(rz, b_norm, kAcceptable)) break;
        std::ostringstream os;
        os << "seepage: the momentum-conserving drag solve did not converge in " << it
           << " iterations (relative residual " << relative_residual(rz, b_norm)
           << "); use implicit_drag: frozen_partner or a smaller time step";
        throw SimulationError(os.str());
      }
      ++it;
      multiply(p_, q_, ns, s);
      const auto pq = sums_of(n, [&](std::size_t i) { return p_[i].cwiseProduct(q_[i]); });
      Vec<D> alpha;
      for (int d = 0; d < D; ++d) alpha[d] = pq[d] > 0.0 ? rz[d] / pq[d] : 0.0;
#pragma omp parallel for schedule(static)
      for (long row = 0; row < rows; ++row) {
        const auto i = static_cast<std::size_t>(row);
        x_[i] += alpha.cwiseProduct(p_[i]);
        r_[i] -= alpha.cwiseProduct(q_[i]);
        z_[i] = r_[i] / diagonal_[i];
      }
      const auto rz_new = sums_of(n, [&](std::size_t i) { return r_[i].cwiseProduct(z_[i]); });
      Vec<D> beta;
      for (int d = 0; d < D; ++d) beta[d] = rz[d] > 0.0 ? rz_new[d] / rz[d] : 0.0;
      rz = rz_new;
#pragma omp parallel for schedule(static)
      for (long row = 0; row < rows; ++row) {
        const auto i = static_cast<std::size_t>(row);
        p_[i] = z_[i] + beta.cwiseProduct(p_[i]);
      }
    }
    // Back as the accelerations the explicit update v = base + s a lands on x with.
#pragma omp parallel for schedule(static)
    for (long row = 0; row < rows; ++row) {
      const auto i = static_cast<std::size_t>(row);
      if (i < ns)
        soil.a[i] = (x_[i] - soil_base[i]) / s;
      else
        water.a[i - ns] = (x_[i] - water_base[i - ns]) / s;
    }
    return it;
  }

 private:
  // Per axis: b . D^-1 b of the preconditioned norm.
  Vec<D> weighted(const Vec<D>& a, const Vec<D>& b, std::size_t i) const {
    return a.cwiseProduct(b) / diagonal_[i];
  }

  template <class Term>
  static Vec<D> sums_of(std::size_t n, Term term) {
    const auto total = chunked_sums<D>(n, [&](std::size_t i, std::array<double, D>& s) {
      const Vec<D> t = term(i);
      for (int d = 0; d < D; ++d) s[d] += t[d];
    });
    Vec<D> out;
    for (int d = 0; d < D; ++d) out[d] = total[d];
    return out;
  }

  static bool converged(const Vec<D>& rz, const Vec<D>& b_norm, double tol) {
    for (int d = 0; d < D; ++d)
      if (rz[d] > tol * tol * b_norm[d]) return false;
    return true;
  }
  static double relative_residual(const Vec<D>& rz, const Vec<D>& b_norm) {
    double worst = 0.0;
    for (int d = 0; d < D; ++d)
      if (b_norm[d] > 0.0) worst = std::max(worst, std::sqrt(rz[d] / b_norm[d]));
    return worst;
  }

  // out = A in: (m_i + s sum K + s E_i) in_i - s sum_j K_ij in_j, soil rows then water rows.
  void multiply(const std::vector<Vec<D>>& in, std::vector<Vec<D>>& out, std::size_t ns,
                double s) const {
    const long rows = static_cast<long>(in.size());
#pragma omp parallel for schedule(static)
    for (long row = 0; row < rows; ++row) {
      const auto i = static_cast<std::size_t>(row);
      Vec<D> off = Vec<D>::Zero();
      if (i < ns) {
        for (std::size_t e = soil_start_[i]; e < soil_start_[i + 1]; ++e)
          off += soil_coupling_[e] * in[ns + water_of_[e]];
      } else {
        const std::size_t k = i - ns;
        for (std::size_t e = water_start_[k]; e < water_start_[k + 1]; ++e)
          off += coupling_[e] * in[soil_of_[e]];
      }
      out[i] = diagonal_[i] * in[i] - s * off;
    }
  }

  std::vector<std::size_t> water_start_, soil_start_, cursor_;
  std::vector<std::uint32_t> soil_of_, water_of_;
  std::vector<double> coupling_, soil_coupling_, extension_;
  std::vector<Vec<D>> extension_partner_;
  std::vector<double> diagonal_;
  std::vector<Vec<D>> x_, r_, z_, p_, q_;
};

}  // namespace geosph
