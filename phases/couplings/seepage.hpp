// Saturated soil-water coupling (Bui & Nguyen 2017; REFERENCES 4): the pore water moves through
// the soil skeleton. It gives each water particle the porosity interpolated from the soil
// (n = 1 - sum_soil V_j (1 - n_j) W_ij, so it fades to 1 where there is no soil), gives each soil
// particle the Shepard-interpolated pore pressure and the buoyancy -grad p_w / rho_s in difference
// form, and couples the two velocities by the drag R = n^2 gamma_w (1 / k + b n |v_w - v_s|)
// (v_w - v_s) per unit mixture volume (+R on the soil, -R on the water), a kernel sum over
// pairs with k and b from the seepage law at the soil particle (Darcy: b = 0) and n the soil
// particle's porosity, or (drag_porosity: water) the porosity interpolated at the water particle:
// the water then loses g q / k times the soil's kernel cover of head per metre, whose integral
// through a soil body is its length, so a plug's kernel-smeared faces resist as the rest of it
// (with the soil's n the faces fall short by (n / n_w)^2 where the water's n_w rises to 1).
// The drag is stiff (explicit steps need (beta_w + beta_s) dt < 2), so it is applied implicitly
// over the time scheme's coming velocity update, either toward the partner's current velocity
// (frozen partner: stable at any dt, exact in the steady state, momentum conserved to O(dt^2)),
// or for both layers at once pair by pair (implicit_drag: momentum_conserving,
// pair_drag_solve.hpp).
// Unsaturated (a retention law in the case): the water fills the pores in part. A water
// particle's saturation is S = rho / (n rho_w) of its partial density; where S < 1 its pressure
// is the suction of the law, p_w = -gamma_w h(S_e) (the air at p_a = 0), its volume fraction
// n S takes the porosity's place in its intrinsic density, and its drag is
// (n S)^2 gamma_w / (k k_r(S_e)); the soil feels Bishop's share of the water,
// -(1 - n) chi grad p_w - p_w grad chi + n (S - chi) grad p_w per unit mixture volume (the
// saturated -(1 - n) grad p_w at S = chi = 1).
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "constitutive/retention/retention_law.hpp"
#include "core/fluid_layer.hpp"
#include "core/pair_loop.hpp"
#include "core/time_level.hpp"
#include "core/world.hpp"
#include "phases/couplings/pair_drag_solve.hpp"
#include "phases/couplings/seepage_law.hpp"
#include "phases/couplings/seepage_laws.hpp"

namespace geosph {

struct SeepageParameters {
  double grain_density = 2650.0;     // rho_s, kg/m^3
  double water_density = 1000.0;     // rho_w, kg/m^3
  bool water_porosity = false;       // the drag's n from the water particle, not the soil's
  bool momentum_conserving = false;  // the drag solved for both layers at once
  bool rigid_soil = false;           // a fixed skeleton: the water's forces on it are not applied
};

// The soil's pore-pressure field: Shepard-interpolated from the water at each soil particle.
inline const std::string kPorePressure = "pore_pressure";
// The seepage law's k and b at each soil particle.
inline const std::string kHydraulicConductivity = "hydraulic_conductivity";
inline const std::string kInertialCoefficient = "inertial_coefficient";

template <int D>
class SeepageCoupling final : public Component<D> {
 public:
  // soil_walls: wall layers that hold the soil and are impermeable (they continue the soil's
  // porosity into themselves, so that the porosity does not rise at a base); water_walls: the
  // dummy walls of the water, whose pressures complete the pore pressure at soil beside a wall.
  SeepageCoupling(std::size_t soil, std::size_t water, std::vector<std::size_t> soil_walls,
                  std::vector<std::size_t> water_walls, SeepageParameters p,
                  std::unique_ptr<SeepageLaw> law,
                  std::unique_ptr<RetentionLaw> retention = nullptr,
                  const FluidLayer* fluid = nullptr)
      : soil_(soil),
        water_(water),
        walls_(std::move(soil_walls)),
        water_walls_(std::move(water_walls)),
        p_(p),
        law_(std::move(law)),
        inertial_(law_->inertial()),
        retention_(std::move(retention)),
        fluid_(fluid) {}

  bool unsaturated() const { return retention_ != nullptr; }

  std::string name() const override { return "seepage"; }

  void declare_fields(ParticleSet<D>& soil) const {
    soil.add_scalar(kPorePressure);
    soil.add_scalar(kHydraulicConductivity);
    if (inertial_) soil.add_scalar(kInertialCoefficient);
  }

  // The drag on particle i of the soil or the water layer at the last rate evaluation: its
  // volume times the coefficient times (partner velocity - own velocity); N (N/m in 2D).
  Vec<D> drag_force(const World<D>& w, std::size_t layer, std::size_t i) const {
    const auto& drag = layer == soil_ ? soil_drag_ : water_drag_;
    const auto& L = w.layers[layer];
    return L.m[i] / L.rho[i] * drag[i].coefficient * (drag[i].partner - L.v[i]);
  }

  std::vector<Stage<D>> stages(const World<D>& w) override {
    const std::string soil = w.layers[soil_].name(), water = w.layers[water_].name();
    std::vector<std::string> law_writes{soil + "." + kHydraulicConductivity};
    if (inertial_) law_writes.push_back(soil + "." + kInertialCoefficient);
    Stage<D> law{"seepage: conductivity from the law at the soil",
                 soil,
                 {},
                 {},
                 fields_of(soil, {"rho"}),
                 law_writes,
                 [this](World<D>& world) { resistance(world); }};
    // Where the water's continuity takes the mixture's flux, this stage also carries the
    // water's partial density along the porosity's change and sets the flux.
    const bool flux = w.layers[water_].has_vector(kWaterFlux);
    std::vector<std::string> at_water_writes{water + "." + kPorosity, "seepage.water_drag"};
    if (unsaturated())
      for (const std::string& f : {kSaturation, kCapillaryPressure})
        at_water_writes.push_back(water + "." + f);
    if (flux)
      for (const std::string& f :
           {std::string("rho"), previous_name("rho"), kWaterFlux, kPorosityRate})
        at_water_writes.push_back(water + "." + f);
    Stage<D> at_water{
        "seepage: porosity and drag at the water",
        water,
        {},
        {},
        fields_of(water, flux || unsaturated() ? std::vector<std::string>{"x", "v", "rho"}
                                               : std::vector<std::string>{"x"}),
        at_water_writes,
        [this](World<D>& world) { water_side(world); }};
    std::vector<std::string> at_soil_particles{"x", "v", "m", "rho", kHydraulicConductivity};
    if (inertial_) at_soil_particles.push_back(kInertialCoefficient);
    at_water.from(soil, at_soil_particles);
    for (std::size_t k : walls_) at_water.from(w.layers[k].name(), {"x", "m", "rho"});
    Stage<D> at_soil{"seepage: pore pressure, buoyancy and drag at the soil",
                     soil,
                     {},
                     {},
                     fields_of(soil, {"x", "rho"}),
                     {soil + "." + kPorePressure, soil + ".a", "seepage.soil_drag"},
                     [this](World<D>& world) { soil_side(world); }};
    std::vector<std::string> at_water_particles{"x", "v", "m", "rho", "p", kPorosity};
    if (unsaturated()) at_water_particles.push_back(kSaturation);
    at_soil.from(water, at_water_particles);
    for (std::size_t k : water_walls_) at_soil.from(w.layers[k].name(), {"x", "m", "rho", "p"});
    return {std::move(law), std::move(at_water), std::move(at_soil)};
  }

  // The water, placed at its intrinsic density, takes its partial density n rho_w from the
  // porosity where it is: at the start, and where water particles enter during a run.
  void start(World<D>& w) override {
    resistance(w);
    partial_density(w, 0);
  }
  void added(World<D>& w, std::size_t layer, std::size_t first) override {
    if (layer != water_) return;  // new soil takes its k in the next rate evaluation
    resistance(w);
    partial_density(w, first);
  }

  // The law's k (and b) at every soil particle from its porosity, and gamma_w / k for the loops.
  void resistance(World<D>& w) {
    auto& S = w.layers[soil_];
    const std::size_t n = S.size();
    porosity_.resize(n);
    darcy_factor_.resize(n);
    auto& k = S.scalar(kHydraulicConductivity);
    double* b = inertial_ ? S.scalar(kInertialCoefficient).data() : nullptr;
    const double gamma_w = p_.water_density * kStandardGravity;
    constexpr std::size_t batch = 256;
    const long batches = static_cast<long>((n + batch - 1) / batch);
#pragma omp parallel for schedule(static)
    for (long c = 0; c < batches; ++c) {
      const std::size_t i0 = static_cast<std::size_t>(c) * batch, i1 = std::min(i0 + batch, n);
      for (std::size_t i = i0; i < i1; ++i) porosity_[i] = 1.0 - S.rho[i] / p_.grain_density;
      law_->resistance({{porosity_.data() + i0, i1 - i0}, p_.water_density},
                       {{k.data() + i0, i1 - i0}, {b ? b + i0 : nullptr, b ? i1 - i0 : 0}});
      for (std::size_t i = i0; i < i1; ++i) darcy_factor_[i] = gamma_w / k[i];
    }
  }

  // The porosity of the water particles, before the water's pressure is computed from it, and
  // in the same water <- soil loop the water's drag.
  void water_side(World<D>& w) {
    if (inertial_)
      water_side_with<true>(w);
    else
      water_side_with<false>(w);
  }
  template <bool Inertial>
  void water_side_with(World<D>& w) {
    auto& Wt = w.layers[water_];
    auto& S = w.layers[soil_];
    water_drag_.resize(Wt.owned());
    const bool pairs = p_.momentum_conserving;
    if (pairs && w.distribution)
      throw std::runtime_error(
          "the momentum-conserving drag solves over every particle at once, which a distributed "
          "run does not do yet: use implicit_drag: frozen_partner or run on one rank");
    if (pairs) {
      pairs_.partners.resize(Wt.owned());
      extend_.resize(Wt.owned());
    }
    const bool flux = Wt.has_vector(kWaterFlux);
    const std::string previous = previous_name("rho");
    const MixtureFluxOut flux_out{
        flux ? Wt.vector(kWaterFlux).data() : nullptr,
        flux ? Wt.scalar(kPorosityRate).data() : nullptr,
        Wt.rho.data(),
        flux && Wt.has_scalar(previous) ? Wt.scalar(previous).data() : nullptr,
        Wt.v.data(),
        std::min(rescale_below_, Wt.owned())};
    const WaterSide in{Wt.scalar(kPorosity),
                       water_drag_,
                       p_.water_porosity,
                       pairs ? pairs_.partners.data() : nullptr,
                       pairs ? extend_.data() : nullptr,
                       flux_out,
                       unsaturated()};
    using FromSoil = typename WaterSide::template FromSoil<Inertial>;
    const FromSoil from_soil{&Wt,
                             darcy_factor_.data(),
                             Inertial ? S.scalar(kInertialCoefficient).data() : nullptr,
                             p_.grain_density,
                             p_.water_density * kStandardGravity,
                             p_.water_porosity,
                             flux};
    SourcesOf<D, FromSoil> soil{{{soil_, &S}, from_soil}};
    SourcesOf<D, typename WaterSide::FromWall> walls;
    for (std::size_t k : walls_) walls.push_back({{k, &w.layers[k]}, {}});
    gather<D>(w.neighbours, water_, Wt, w.kernel, in, soil, walls);
    if (unsaturated()) saturation(w);
    if (pairs) fill_pairs<Inertial>(w);
  }

  // Each water particle's saturation from its partial density and the porosity just
  // interpolated; where it is below 1 in the soil, its volume fraction n S takes the porosity's
  // place (its equation of state's pressure is then 0), its capillary pressure is the law's
  // -gamma_w h(S_e), its drag takes S^2 / k_r and Bishop's chi is kept for the soil.
  void saturation(World<D>& w) {
    if (w.distribution)
      throw std::runtime_error(
          "an unsaturated pore water's saturation, drag factor and chi are kept for the owned "
          "particles only, which a distributed run does not refresh yet: run on one rank");
    auto& Wt = w.layers[water_];
    auto& porosity = Wt.scalar(kPorosity);
    auto& sat = Wt.scalar(kSaturation);
    auto& capillary = Wt.scalar(kCapillaryPressure);
    const double gamma_w = p_.water_density * kStandardGravity;
    const std::size_t n = Wt.owned();
    drag_factor_.assign(Wt.size(), 1.0);
    chi_.assign(Wt.size(), 1.0);
    const double rho_w = p_.water_density, residual = retention_->residual_saturation();
    const long count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
    for (long c = 0; c < count; ++c) {
      const std::size_t i = static_cast<std::size_t>(c);
      const double por = porosity[i];
      const double S = por < kFreeWater ? Wt.rho[i] / (por * rho_w) : 1.0;
      if (!(S < 1.0)) {
        sat[i] = 1.0;
        capillary[i] = 0.0;
        continue;
      }
      sat[i] = S;
      porosity[i] = por * S;
      const double se = effective_saturation(S, residual);
      capillary[i] = -gamma_w * retention_->suction_head(se);
      const double kr = std::max(retention_->relative_permeability(se), kLeastRelativePermeability);
      // The water's own drag was summed with n^2 whichever n the pairs take; the soil's sums
      // and the pair solve read the porosity field, n S where the drag's n is the water's.
      drag_factor_[i] = (p_.water_porosity ? 1.0 : S * S) / kr;
      chi_[i] = retention_->bishop_chi(se);
      water_drag_[i].coefficient *= S * S / kr;
    }
  }

  // The momentum-conserving solve's pairs: K_ij of each water <- soil pair (the frozen update's
  // terms of that pair, times the water particle's volume), then the soil's rows by transpose.
  template <bool Inertial>
  void fill_pairs(World<D>& w) {
    auto& Wt = w.layers[water_];
    auto& S = w.layers[soil_];
    pairs_.layout();
    using Fill = PairFill<Inertial>;
    const double* factor = unsaturated() ? drag_factor_.data() : nullptr;
    const Fill fill{&pairs_, extend_.data(), factor};
    const typename Fill::FromSoil from_soil{
        &Wt,
        Wt.scalar(kPorosity).data(),
        darcy_factor_.data(),
        Inertial ? S.scalar(kInertialCoefficient).data() : nullptr,
        factor,
        p_.grain_density,
        p_.water_density * kStandardGravity,
        p_.water_porosity,
        pairs_.soil_of(),
        pairs_.coupling()};
    SourcesOf<D, typename Fill::FromSoil> soil{{{soil_, &S}, from_soil}};
    gather<D>(w.neighbours, water_, Wt, w.kernel, fill, soil);
    pairs_.transpose(S.owned());
  }

  // Iterations of the last momentum-conserving solve (0 with the frozen partner).
  int drag_iterations() const {
    return iterations_;
  }

  // Buoyancy on the soil, and the soil's drag (after the water's pressure: it needs p_w).
  void soil_side(World<D>& w) {
    if (inertial_)
      soil_side_with<true>(w);
    else
      soil_side_with<false>(w);
  }
  template <bool Inertial>
  void soil_side_with(World<D>& w) {
    auto& S = w.layers[soil_];
    auto& Wt = w.layers[water_];
    soil_drag_.resize(S.owned());
    using Side = SoilSide<Inertial>;
    const Side ss{S,
                  S.scalar(kPorePressure),
                  soil_drag_,
                  darcy_factor_.data(),
                  Inertial ? S.scalar(kInertialCoefficient).data() : nullptr,
                  p_.grain_density,
                  p_.water_density * kStandardGravity,
                  p_.water_porosity,
                  p_.rigid_soil};
    const bool uns = unsaturated();
    SourcesOf<D, typename Side::FromWater> water{
        {{water_, &Wt},
         {p_.water_porosity ? Wt.scalar(kPorosity).data() : nullptr,
          uns ? Wt.scalar(kSaturation).data() : nullptr, uns ? chi_.data() : nullptr,
          uns ? drag_factor_.data() : nullptr}}};
    SourcesOf<D, typename Side::FromWall> walls;
    for (std::size_t k : water_walls_) walls.push_back({{k, &w.layers[k]}, {}});
    gather<D>(w.neighbours, soil_, S, w.kernel, ss, water, walls);
  }

  // v_new = (v_base + s a + s beta v_partner) / (1 + s beta) over the coming velocity update
  // v = v_base + s a of the time scheme, written back as the acceleration the update uses.
  void implicit_velocity(World<D>& w, const VelocityUpdate<D>& up) override {
    if (p_.momentum_conserving) {
      iterations_ = pairs_.solve(w.layers[soil_], w.layers[water_], *up.base[soil_],
                                 *up.base[water_], up.step);
      return;
    }
    if (!p_.rigid_soil) relax(w.layers[soil_], soil_drag_, *up.base[soil_], up.step);
    relax(w.layers[water_], water_drag_, *up.base[water_], up.step);
  }

  // The drag of the coming step (a rate like the acceleration: a restart continues from it).
  void save_state(StateMap& m) const override {
    m["seepage.soil_drag"] = flatten(soil_drag_);
    m["seepage.water_drag"] = flatten(water_drag_);
  }
  void load_state(const StateMap& m) override {
    soil_drag_ = unflatten(m, "seepage.soil_drag");
    water_drag_ = unflatten(m, "seepage.water_drag");
  }

 private:
  void partial_density(World<D>& w, std::size_t first) {
    rescale_below_ = first;  // the particles from `first` on are placed at the intrinsic density
    water_side(w);
    rescale_below_ = static_cast<std::size_t>(-1);
    auto& Wt = w.layers[water_];
    auto& n = Wt.scalar(kPorosity);
    for (std::size_t i = first; i < Wt.size(); ++i) {
      // Unsaturated: placed under suction (below the intrinsic density at zero pressure), a
      // particle takes the saturation of its suction, at that density.
      const double p = unsaturated() ? fluid_->pressure_for_density(Wt.rho[i]) : 0.0;
      if (p < 0.0 && n[i] < kFreeWater) {
        const double S = retention_->saturation(-p / (p_.water_density * kStandardGravity));
        const double r = n[i] * S * p_.water_density / Wt.rho[i];
        Wt.rho[i] *= r;
        Wt.m[i] *= r;
        continue;
      }
      Wt.rho[i] *= n[i];
      Wt.m[i] *= n[i];
    }
    if (unsaturated()) saturation(w);
  }

  // Water where the soil's porosity interpolates to 1 within this is free, never unsaturated.
  static constexpr double kFreeWater = 1.0 - 1e-6;
  // The drag's k_r is kept above this, so that water too dry to move is held, not divided by 0.
  static constexpr double kLeastRelativePermeability = 1e-9;
  static double effective_saturation(double S, double residual) {
    return std::clamp((S - residual) / (1.0 - residual), 1e-12, 1.0);
  }

  // Per unit mixture volume (kg/m^3/s); divided by the particle's own partial density it is the
  // drag rate, 1/s.
  struct Drag {
    double coefficient = 0.0;
    Vec<D> partner = Vec<D>::Zero();  // partner velocity the drag pulls toward
  };

  static std::vector<double> flatten(const std::vector<Drag>& drag) {
    std::vector<double> out;
    out.reserve(drag.size() * (D + 1));
    for (const Drag& d : drag) {
      out.push_back(d.coefficient);
      for (int k = 0; k < D; ++k) out.push_back(d.partner[k]);
    }
    return out;
  }
  static std::vector<Drag> unflatten(const StateMap& m, const std::string& key) {
    const auto it = m.find(key);
    if (it == m.end() || it->second.size() % (D + 1) != 0)
      throw std::runtime_error("the checkpoint has no seepage drag (" + key +
                               "): it was written by an older geosph; start the run again");
    std::vector<Drag> out(it->second.size() / (D + 1));
    for (std::size_t i = 0; i < out.size(); ++i) {
      const double* v = it->second.data() + i * (D + 1);
      out[i].coefficient = v[0];
      for (int k = 0; k < D; ++k) out[i].partner[k] = v[1 + k];
    }
    return out;
  }

  static void relax(ParticleSet<D>& L, const std::vector<Drag>& drag,
                    const std::vector<Vec<D>>& v_base, double s) {
    const long n = static_cast<long>(drag.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      const Drag& d = drag[i];
      if (d.coefficient == 0.0) continue;
      const double beta = d.coefficient / L.rho[i];
      const Vec<D>& base = v_base[i];
      const Vec<D> v_new = (base + s * L.a[i] + s * beta * d.partner) / (1.0 + s * beta);
      L.a[i] = (v_new - base) / s;
    }
  }

  // Soil i from water j: pore pressure (Shepard), buoyancy -(1/rho_s) sum V_j (p_j - p_i) grad W,
  // drag gamma_w (1 / k_i) sum n^2 V_j W (+ gamma_w b_i |v_w - v_i| sum n^3 V_j W) toward the
  // same-weighted water velocity v_w, n the pair's porosity: the soil particle's own (then a
  // factor outside the sum), or the water particle's (drag_porosity: water). (k is a hydraulic
  // conductivity: gamma_w takes standard gravity whatever the case's body force, so a test
  // without gravity still drains.)
  template <bool Inertial>
  struct SoilSide {
    struct Acc {
      double cover = 0.0, pw = 0.0, drag_cover = 0.0, inertial_cover = 0.0, wall_cover = 0.0;
      Vec<D> p_grad = Vec<D>::Zero(), grad = Vec<D>::Zero(), vw = Vec<D>::Zero();
      // Unsaturated: the water's own cover, saturation and chi sums and gradients.
      double water_cover = 0.0, saturation = 0.0, chi = 0.0;
      Vec<D> water_grad = Vec<D>::Zero(), chi_grad = Vec<D>::Zero();
    };
    ParticleSet<D>& soil;
    std::vector<double>& pore_pressure;
    std::vector<Drag>& drag;
    const double* darcy_factor;  // gamma_w / k
    const double* inertial;      // b; null unless Inertial
    double grain_density, gamma_w;
    bool water_porosity;
    bool rigid;  // the soil's pore pressure only
    Acc initialize(std::size_t) const { return {}; }
    // The pore pressure field from water and walls alike.
    static double pressure_sums(Acc& acc, const Source<D>& s, std::uint32_t j, const Pair<D>& pr) {
      const auto& o = *s.set;
      const double vol = o.m[j] / o.rho[j];
      acc.cover += vol * pr.w;
      acc.pw += vol * o.p[j] * pr.w;
      acc.p_grad += vol * o.p[j] * pr.grad_w;
      acc.grad += vol * pr.grad_w;
      return vol;
    }
    struct FromWater {
      const double* porosity;  // of the water particles; null: the pair's n is the soil's
      // Unsaturated, of the water particles; else null.
      const double* saturation;
      const double* chi;
      const double* drag_factor;
      void interact(Acc& acc, std::size_t, const Source<D>& s, std::uint32_t j,
                    const Pair<D>& pr) const {
        const double vol = pressure_sums(acc, s, j, pr);
        const double n = porosity ? porosity[j] : 1.0;
        double weight = n * n * vol * pr.w;
        if (saturation) {
          const double vw = vol * pr.w;
          acc.water_cover += vw;
          acc.saturation += vw * saturation[j];
          acc.chi += vw * chi[j];
          acc.water_grad += vol * pr.grad_w;
          acc.chi_grad += vol * chi[j] * pr.grad_w;
          weight *= drag_factor[j];
        }
        acc.drag_cover += weight;
        if constexpr (Inertial) acc.inertial_cover += n * weight;
        acc.vw += weight * s.set->v[j];
      }
    };
    // A wall's pressure; its cover continues the pore water into it.
    struct FromWall {
      void interact(Acc& acc, std::size_t, const Source<D>& s, std::uint32_t j,
                    const Pair<D>& pr) const {
        acc.wall_cover += pressure_sums(acc, s, j, pr) * pr.w;
      }
    };
    void update(std::size_t i, const Acc& acc) const {
      if (!(acc.cover > 0.0)) {
        pore_pressure[i] = 0.0;
        drag[i] = {};
        return;
      }
      const double p = acc.pw / acc.cover;
      pore_pressure[i] = p;
      if (rigid) {
        drag[i] = {};
        return;
      }
      const Vec<D> grad_p = acc.p_grad - p * acc.grad;
      if (acc.water_cover > 0.0) {
        // Bishop: -(chi grad p + (p grad chi - n (S - chi) grad p) / (1 - n)) / rho_s.
        const double chi = acc.chi / acc.water_cover, S = acc.saturation / acc.water_cover;
        const Vec<D> grad_chi = acc.chi_grad - chi * acc.water_grad;
        const double solid = soil.rho[i] / grain_density, n = 1.0 - solid;
        soil.a[i] -=
            (chi * grad_p + (p * grad_chi - n * (S - chi) * grad_p) / solid) / grain_density;
      } else {
        soil.a[i] -= grad_p / grain_density;
      }
      if (!(acc.drag_cover > 0.0)) {
        drag[i] = {};
        return;
      }
      const Vec<D> water_velocity = acc.vw / acc.drag_cover;
      // The soil particle's own n where the pair's n is not the water's.
      const double n = water_porosity ? 1.0 : 1.0 - soil.rho[i] / grain_density;
      double coefficient = n * n * darcy_factor[i] * acc.drag_cover;
      if constexpr (Inertial)
        coefficient += n * n * n * gamma_w * inertial[i] * (water_velocity - soil.v[i]).norm() *
                       acc.inertial_cover;
      drag[i] = Drag{coefficient, water_velocity};
    }
  };

  // Water i from soil j: the porosity n_i = 1 - sum V_j (1 - n_j) W, and the drag
  // gamma_w sum n^2 (1 / k_j + b_j n |v_i - v_j|) V_j W toward the same-weighted soil velocity,
  // n the pair's porosity on both sides of it: the soil particle's n_j, or the water's n_i
  // (drag_porosity: water; then a factor outside the sum). Walls that hold both layers
  // continue the soil into themselves (the solid sum over 1 - wall cover; the drag as though
  // the wall were soil): without it the porosity rises at a base, the drag there is a kernel's
  // deficit weaker and the water short-cuts along the wall.
  // The water's continuity on the mixture's flux: n v_w of each water particle and the rate of
  // its interpolated porosity at a fixed point, dn/dt = div((1 - n) v_s) = sum_j V_j (1 - n_j)
  // v_j . grad W (over 1 - wall cover, as n), and its partial density (and the time scheme's copy
  // of the step's start) carried along the porosity's change by n_new / n_old, for the particles
  // below `rescale_below` (those added since the last step take theirs from the phase).
  struct MixtureFluxOut {
    Vec<D>* flux;  // n v_w; null: the water's own continuity
    double* porosity_rate;
    double* rho;
    double* rho_previous;  // null where the scheme keeps none
    const Vec<D>* v;
    std::size_t rescale_below;
  };
  struct WaterSide {
    static constexpr double kLeastOpenCover = 0.25;  // a corner's: 3/4 of the kernel in walls
    struct Acc {
      double solid = 0.0, darcy = 0.0, inertial = 0.0, soil_cover = 0.0, wall_cover = 0.0;
      Vec<D> darcy_v = Vec<D>::Zero(), inertial_v = Vec<D>::Zero();
      double porosity_rate = 0.0;
      std::uint32_t partners = 0;
    };
    std::vector<double>& porosity;
    std::vector<Drag>& drag;
    bool water_porosity;
    std::uint32_t* partners;  // soil partners of each water particle; null unless pair solve
    double* extend;           // the wall's extension of the drag; null unless pair solve
    MixtureFluxOut mixture;
    bool shepard_porosity;  // unsaturated: the soil's porosity, not faded where the soil ends
    Acc initialize(std::size_t) const { return {}; }
    template <bool Inertial>
    struct FromSoil {
      const ParticleSet<D>* water;
      const double* darcy_factor;  // gamma_w / k of each soil particle
      const double* inertial;      // b of each soil particle; null unless Inertial
      double grain_density, gamma_w;
      bool water_porosity;
      bool porosity_rate;  // the mixture-flux continuity's dn/dt
      void interact(Acc& acc, std::size_t i, const Source<D>& s, std::uint32_t j,
                    const Pair<D>& pr) const {
        const auto& o = *s.set;
        const double vw = o.m[j] / o.rho[j] * pr.w;
        ++acc.partners;
        acc.soil_cover += vw;
        if (porosity_rate) acc.porosity_rate += o.m[j] / grain_density * o.v[j].dot(pr.grad_w);
        acc.solid += vw * o.rho[j] / grain_density;  // V_j (1 - n_j) W, 1 - n_j = rho_j / rho_s
        const double n = 1.0 - o.rho[j] / grain_density;
        const double weight = water_porosity ? vw : n * n * vw;
        const double c = darcy_factor[j] * weight;
        acc.darcy += c;
        acc.darcy_v += c * o.v[j];
        if constexpr (Inertial) {
          const double b = gamma_w * inertial[j] * (water->v[i] - o.v[j]).norm() *
                           (water_porosity ? 1.0 : n) * weight;
          acc.inertial += b;
          acc.inertial_v += b * o.v[j];
        }
      }
    };
    struct FromWall {
      void interact(Acc& acc, std::size_t, const Source<D>& s, std::uint32_t j,
                    const Pair<D>& pr) const {
        acc.wall_cover += s.set->m[j] / s.set->rho[j] * pr.w;
      }
    };
    void update(std::size_t i, const Acc& acc) const {
      // The wall continues the soil as far as the soil fills the kernel's part outside the wall:
      // continuous as the last soil particle leaves the kernel (a jump there, from the wall
      // counted as soil to not, took 24 % off n rho_w's intrinsic density at once).
      // Unsaturated, the soil's own porosity wherever soil is in the kernel (Shepard): a fading n
      // at the soil's open surface would dry a particle that moves out and wet one that moves
      // in, whatever the water does.
      const double solid = shepard_porosity
                               ? (acc.soil_cover > 0.0 ? acc.solid / acc.soil_cover : 0.0)
                               : acc.solid / std::max(1.0 - acc.wall_cover, kLeastOpenCover);
      const double n = std::clamp(1.0 - solid, 0.01, 1.0);
      if (mixture.flux) {
        if (i < mixture.rescale_below && porosity[i] > 0.0) {
          const double r = n / porosity[i];
          mixture.rho[i] *= r;
          if (mixture.rho_previous) mixture.rho_previous[i] *= r;
        }
        mixture.flux[i] = n * mixture.v[i];
        mixture.porosity_rate[i] =
            acc.porosity_rate / std::max(1.0 - acc.wall_cover, kLeastOpenCover);
      }
      porosity[i] = n;
      const double m = water_porosity ? n : 1.0;  // the pair's n, if not the soil particle's
      const double c = acc.darcy + m * acc.inertial;
      const double wall_extension =
          acc.soil_cover > 0.0 ? 1.0 + acc.wall_cover / acc.soil_cover : 1.0;
      if (partners) {
        partners[i] = acc.partners;
        extend[i] = wall_extension;
      }
      if (!(c > 0.0)) {
        drag[i] = {};
        return;
      }
      drag[i] = {wall_extension * m * m * c, (acc.darcy_v + m * acc.inertial_v) / c};
    }
  };

  // Water i from soil j again, with n_i known: K_ij = V_i n^2 gamma_w (1 / k_j + b_j n |v_i - v_j|)
  // V_j W in the pair's n (as WaterSide sums it), into the pair solve's row of i; the wall's
  // extension (extend - 1) sum K toward the K-weighted soil velocity stays one-sided.
  template <bool Inertial>
  struct PairFill {
    struct Acc {
      std::size_t at = 0;
      double sum = 0.0;
      Vec<D> sum_v = Vec<D>::Zero();
    };
    PairDragSolve<D>* pairs;
    const double* extend;
    const double* drag_factor;  // of the water particles, unsaturated; else null
    Acc initialize(std::size_t i) const { return {pairs->row_start(i), 0.0, Vec<D>::Zero()}; }
    struct FromSoil {
      const ParticleSet<D>* water;
      const double* water_porosity_field;
      const double* darcy_factor;
      const double* inertial;
      const double* drag_factor;
      double grain_density, gamma_w;
      bool water_porosity;
      std::uint32_t* soil_of;
      double* coupling;
      void interact(Acc& acc, std::size_t i, const Source<D>& s, std::uint32_t j,
                    const Pair<D>& pr) const {
        const auto& o = *s.set;
        const double n_soil = 1.0 - o.rho[j] / grain_density;
        const double n = water_porosity ? water_porosity_field[i] : n_soil;
        const double volume_pair = water->m[i] / water->rho[i] * o.m[j] / o.rho[j] * pr.w;
        double per_head = darcy_factor[j];
        if constexpr (Inertial)
          per_head += gamma_w * inertial[j] * n * (water->v[i] - o.v[j]).norm();
        const double pair_drag =
            n * n * per_head * volume_pair * (drag_factor ? drag_factor[i] : 1.0);
        soil_of[acc.at] = j;
        coupling[acc.at] = pair_drag;
        ++acc.at;
        acc.sum += pair_drag;
        acc.sum_v += pair_drag * o.v[j];
      }
    };
    void update(std::size_t i, const Acc& acc) const {
      if (!(acc.sum > 0.0)) return;
      pairs->set_extension(i, (extend[i] - 1.0) * acc.sum, acc.sum_v / acc.sum);
    }
  };

  std::size_t soil_, water_;
  std::vector<std::size_t> walls_, water_walls_;
  SeepageParameters p_;
  std::unique_ptr<SeepageLaw> law_;
  bool inertial_;
  std::vector<double> porosity_, darcy_factor_;  // of the soil particles, from the law stage
  std::vector<Drag> soil_drag_, water_drag_;     // rate evaluation -> implicit_velocity
  std::size_t rescale_below_ = static_cast<std::size_t>(-1);  // see MixtureFluxOut
  PairDragSolve<D> pairs_;      // momentum_conserving: K_ij -> implicit_velocity
  std::vector<double> extend_;  // of the water particles, for the pair solve
  int iterations_ = 0;
  std::unique_ptr<RetentionLaw> retention_;  // unsaturated; else null
  const FluidLayer* fluid_;                  // the water's equation of state, unsaturated
  std::vector<double> drag_factor_, chi_;    // of the water particles, unsaturated
};

}  // namespace geosph
