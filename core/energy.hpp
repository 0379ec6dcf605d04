// A layer's energy record (J, per metre of depth in 2D): what its law stores now and what each
// kind of force has done to it since the start. The phase that owns the layer keeps it; the
// energy probe reads it beside the kinetic and potential energy it sums itself. Balance:
// kinetic + potential + stored + dissipated - work done on the layer stays what it was at the
// start.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/particles.hpp"

namespace geosph {

struct EnergyRecord {
  bool kept = false;   // a phase keeps this layer's record
  double elastic = 0;  // stored by the law now
  // Dissipated so far (>= 0 for a dissipative scheme): plastic flow (the law's rate, its return
  // to the yield surface, its tension cut-off) and artificial viscosity between the layer's
  // particles.
  double plastic = 0, viscous = 0;
  // Work done on the layer so far: by wall particles (their stress and viscosity), by the
  // artificial stress, and by the layer's other explicit forces (a damping phase, the explicit
  // part of a coupling; an implicit drag's work is left in the residual).
  double wall = 0, artificial_stress = 0, other = 0;
  // What the pair forces of the layer's own stress did; minus the law's stress power (stored +
  // plastic) but for the discretisation, which the residual shows.
  double stress_work = 0;
  double kinetic_start = 0, potential_start = 0, elastic_start = 0;

  double dissipated() const { return plastic + viscous; }
  double done_on() const { return wall + artificial_stress + other; }
};

// The record as numbers for a checkpoint, and back (false when the numbers do not fit).
inline std::vector<double> to_numbers(const EnergyRecord& r) {
  return {r.elastic,           r.plastic,     r.viscous,       r.other,           r.wall,
          r.artificial_stress, r.stress_work, r.kinetic_start, r.potential_start, r.elastic_start};
}

inline bool from_numbers(const std::vector<double>& v, EnergyRecord& r) {
  if (v.size() != 10) return false;
  r.elastic = v[0], r.plastic = v[1], r.viscous = v[2], r.other = v[3], r.wall = v[4];
  r.artificial_stress = v[5], r.stress_work = v[6];
  r.kinetic_start = v[7], r.potential_start = v[8], r.elastic_start = v[9];
  return true;
}

// Kinetic and potential energy of a layer's owned particles (potential from the origin).
template <int D>
double kinetic_energy(const ParticleSet<D>& L) {
  double e = 0.0;
  for (std::size_t i = 0; i < L.owned(); ++i) e += 0.5 * L.m[i] * L.v[i].squaredNorm();
  return e;
}

template <int D>
double potential_energy(const ParticleSet<D>& L, const Vec<D>& gravity) {
  double e = 0.0;
  for (std::size_t i = 0; i < L.owned(); ++i) e -= L.m[i] * gravity.dot(L.x[i]);
  return e;
}

// The energy terms a probe may ask for, in the order of the record.
inline const std::vector<std::string>& energy_terms() {
  static const std::vector<std::string> terms{
      "kinetic", "potential_drop",    "elastic", "plastic",     "viscous",
      "wall",    "artificial_stress", "other",   "stress_work", "residual"};
  return terms;
}

// One term now; residual: the balance's error, (kinetic + potential + elastic + dissipated -
// done on) now minus the same at the start.
template <int D>
double energy_term(const EnergyRecord& r, const ParticleSet<D>& L, const Vec<D>& gravity,
                   const std::string& term) {
  if (term == "kinetic") return kinetic_energy(L);
  if (term == "potential_drop") return r.potential_start - potential_energy(L, gravity);
  if (term == "elastic") return r.elastic;
  if (term == "plastic") return r.plastic;
  if (term == "viscous") return r.viscous;
  if (term == "other") return r.other;
  if (term == "wall") return r.wall;
  if (term == "artificial_stress") return r.artificial_stress;
  if (term == "stress_work") return r.stress_work;
  const double now =
      kinetic_energy(L) + potential_energy(L, gravity) + r.elastic + r.dissipated() - r.done_on();
  return now - (r.kinetic_start + r.potential_start + r.elastic_start);
}

}  // namespace geosph
