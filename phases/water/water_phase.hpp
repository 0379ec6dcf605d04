// A weakly compressible fluid layer, water or air by its equation of state (seed paper):
// continuity, momentum with pressure, Monaghan artificial viscosity and gravity, XSPH, optional
// delta-SPH density diffusion less the part a linear density field carries: the hydrostatic one
// (Molteni & Colagrossi) or the renormalised gradient (Antuono). Where two fluids meet, a
// coupling adds the pairs across their interface (phases/couplings/immiscible.hpp).
// Pore water (a seepage coupling with a soil layer): particles carry the partial density
// n rho_w, the equation of state takes the intrinsic rho_w = rho / n with the porosity n that the
// coupling interpolates from the soil, and the pressure term is -(1/rho_w,i) sum_j V_j (p_i + p_j)
// grad W with the mixture volumes V_j = m_j / rho_j: one 1/rho_w,i for every neighbour, so no jump
// at a mudline, and unlike the difference form of REFERENCES 4 it holds a free surface above
// (docs/VALIDATION.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

#include "constitutive/eos/equation_of_state.hpp"
#include "core/artificial_viscosity.hpp"
#include "core/fluid_layer.hpp"
#include "core/pair_loop.hpp"
#include "core/parallel.hpp"
#include "core/phase.hpp"
#include "core/simulation.hpp"
#include "core/stability.hpp"
#include "core/world.hpp"
#include "phases/water/density_gradient.hpp"

namespace geosph {

struct WaterParameters {
  double alpha = 0.02;             // artificial viscosity, linear term
  double beta = 0.0;               // artificial viscosity, quadratic term
  double xsph = 0.001;             // XSPH epsilon (seed paper)
  double density_diffusion = 0.0;  // delta-SPH coefficient; 0 = off
  // What the diffusion leaves alone: the hydrostatic density gradient, or the local renormalised
  // one (no numerical seepage down a pore-pressure gradient; one more water-water loop).
  bool renormalised_diffusion = false;
  bool wall_no_slip = true;       // artificial viscosity acts against dummy walls too
  bool hydrostatic_start = true;  // initial density from the hydrostatic pressure below the top
  // Pore water: the pressure force divided by the kernel's first moment where it exceeds 1
  // (1.0105 on a full lattice at h = 1.3 dx), so a linear pressure has its own gradient. Plain,
  // water at rest carries 1/1.0105 of the hydrostatic gradient, and a seepage gradient reads
  // about 0.01 too high against the flux it drives (opt-in: docs/VALIDATION.md, Darcy plug).
  bool normalised_pressure_gradient = false;
  // Pore water's continuity: volume, rho_i sum_j V_j v_ij . grad W; mass, sum_j m_j v_ij . grad W
  // (the time derivative of the kernel sum of the water's mass, itself a kernel sum like the
  // porosity the coupling interpolates); mixture_flux, the intrinsic density from the
  // divergence of the mixture's volume flux n v_w + (1 - n) v_s, drho_i = -(rho_i / n_i)
  // (sum_j V_j (F_j - F_i) . grad W + dn/dt) with F = n v_w, while the coupling carries the
  // partial density along each change of the porosity it interpolates: the flux is smooth
  // through a soil body's face and the ripple of its lattice, where v_w is not.
  enum class PoreContinuity { volume, mass, mixture_flux };
  PoreContinuity pore_continuity = PoreContinuity::volume;
  // Pore water under suction: the difference form where p_i < 0 (FluidLayer::hold_suction).
  bool suction_difference = false;
};

template <int D>
class FluidPhase final : public Phase<D>, public FluidLayer {
 public:
  FluidPhase(std::string model, std::size_t layer, std::unique_ptr<EquationOfState> eos,
             WaterParameters params)
      : model_(std::move(model)), layer_(layer), eos_(std::move(eos)), params_(params) {}

  std::string name() const override { return model_; }
  const EquationOfState& eos() const { return *eos_; }
  std::size_t layer() const override { return layer_; }
  double density_for_pressure(double p) const override { return eos_->density(p); }
  double pressure_for_density(double rho) const override { return eos_->pressure(rho); }
  void add_dummy_wall(std::size_t layer) override { dummy_walls_.push_back(layer); }
  const std::vector<std::size_t>& dummy_walls() const override { return dummy_walls_; }
  double reference_density() const override { return eos_->reference_density(); }
  double reference_sound_speed() const override { return eos_->reference_sound_speed(); }
  void add_repulsive_wall(const RepulsiveWall& w) override { repulsive_.push_back(w); }
  FluidLayer* fluid() override { return this; }
  double wall_density() const override { return eos_->reference_density(); }

  // At rest or at the block's velocity; the density of the block's pressure plus, when asked,
  // the hydrostatic one below the block's top; the mass of a lattice cell at that density.
  void place(World<D>& w, const std::vector<PlacedParticle<D>>& particles) override {
    auto& L = w.layers[layer_];
    L.reserve(L.size() + particles.size());
    const double rho0 = eos_->reference_density();
    const double mass = rho0 * std::pow(w.dx, D);
    const double g_abs = w.gravity.norm();
    for (const auto& pt : particles) {
      double p = pt.pressure;
      if (params_.hydrostatic_start) p += rho0 * g_abs * (pt.top - pt.x[D - 1]);
      const double rho = p == 0.0 ? rho0 : eos_->density(p);
      L.push_back(pt.x, pt.v, mass * rho / rho0, rho);
    }
  }

  // The water layer carries the XSPH velocity correction (the drift adds it).
  void declare_fields(ParticleSet<D>& L) const {
    L.add_vector(kXsphVelocity);
    if (mixture_flux()) {
      L.add_vector(kWaterFlux);
      L.add_scalar(kPorosityRate);
    }
  }

  // Pore water: the layer carries the porosity (1 in free water), set by a coupling each step.
  void make_porous() override { porous_ = true; }
  void hold_suction() override { params_.suction_difference = true; }

  std::vector<Stage<D>> stages(const World<D>& w) override {
    const std::string me = w.layers[layer_].name();
    std::vector<std::string> own{"rho"};
    if (porous_) own.push_back(kPorosity);
    if (params_.suction_difference) own.push_back(kCapillaryPressure);
    std::vector<Stage<D>> out;
    out.push_back({model_ + " pressure from the equation of state",
                   me,
                   {},
                   {},
                   fields_of(me, own),
                   fields_of(me, {"p"}),
                   [this](World<D>& world) { pressure(world); }});
    if (renormalised()) {
      Stage<D> gradient{model_ + " density gradient, renormalised (delta-SPH)",
                        me,
                        {},
                        {},
                        fields_of(me, own),
                        {me + "." + kDensityGradient},  // kept by the phase, a step's scratch
                        [this](World<D>& world) { density_gradient(world); }};
      std::vector<std::string> at_water{"x", "m", "rho"};
      if (porous_) at_water.push_back(kPorosity);
      gradient.from(me, at_water);
      out.push_back(std::move(gradient));
      own.push_back(kDensityGradient);
    }
    Stage<D> rates_stage{model_ + " rates: continuity, momentum, XSPH",
                         me,
                         {},
                         {},
                         fields_of(me, own),
                         fields_of(me, {"a", "drho", kXsphVelocity}),
                         [this](World<D>& world) { rates(world); }};
    std::vector<std::string> at_water{"x", "v", "m", "rho", "p"};
    if (porous_) at_water.push_back(kPorosity);
    if (porous_ && mixture_flux()) at_water.push_back(kWaterFlux);
    if (renormalised()) at_water.push_back(kDensityGradient);
    rates_stage.from(me, at_water);
    for (std::size_t k : dummy_walls_)
      rates_stage.from(w.layers[k].name(), {"x", "v", "m", "rho", "p"});
    for (const auto& r : repulsive_) rates_stage.from(w.layers[r.layer].name(), {"x"});
    out.push_back(std::move(rates_stage));
    return out;
  }

  void pressure(World<D>& w) {
    auto& L = w.layers[layer_];
    const std::vector<double>* rho = &L.rho;
    if (porous_) {
      const auto& n = L.scalar(kPorosity);
      intrinsic_.resize(L.size());
      const long count = static_cast<long>(L.size());
#pragma omp parallel for schedule(static)
      for (long i = 0; i < count; ++i) intrinsic_[i] = L.rho[i] / n[i];
      rho = &intrinsic_;
    }
    c_max_ = eos_->update_pressure(*rho, L.p, L.size());
    if (params_.suction_difference) {
      const auto& capillary = L.scalar(kCapillaryPressure);
      const long count = static_cast<long>(L.size());
#pragma omp parallel for schedule(static)
      for (long i = 0; i < count; ++i) L.p[i] += capillary[i];
    }
    check_density(w, L, *rho);
  }

  void rates(World<D>& w);

  void density_gradient(World<D>& w) {
    auto& L = w.layers[layer_];
    density_gradient_.resize(L.size());
    renormalised_density_gradient<D>(w, layer_, porous_ ? L.scalar(kPorosity).data() : nullptr,
                                     density_gradient_, hydrostatic_gradient(w));
  }

  double max_dt(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    const auto [v_here, a_here] = max_speed_and_acceleration(L);
    // Every rank's largest, so that each takes the step a serial run would.
    const double v_max = w.max_over_ranks(v_here), a_max = w.max_over_ranks(a_here);
    const double c_max = w.max_over_ranks(c_max_);
    const double h = kernel_h(w.kernel);
    const double dt_cfl = h / (c_max + v_max);
    const double dt_force = a_max > 0.0 ? std::sqrt(h / a_max) : dt_cfl;
    // Artificial viscosity acts as nu = alpha c h / (2 (D + 2)); explicit diffusion needs
    // dt < h^2 / (2 D nu) with a margin.
    const double nu = params_.alpha * c_max * h / (2.0 * (D + 2));
    const double dt_visc = nu > 0.0 ? 0.25 * h * h / (D * nu) : dt_cfl;
    return std::min({dt_cfl, dt_force, dt_visc});
  }

 private:
  bool mixture_flux() const {
    return params_.pore_continuity == WaterParameters::PoreContinuity::mixture_flux;
  }
  bool renormalised() const {
    return params_.density_diffusion > 0.0 && params_.renormalised_diffusion;
  }
  // grad rho of water at rest: rho0 g / c0^2.
  Vec<D> hydrostatic_gradient(const World<D>& w) const {
    const double c0 = eos_->reference_sound_speed();
    return eos_->reference_density() * w.gravity / (c0 * c0);
  }
  // Weakly compressible water stays within a few per cent of rho0; far outside, the run has
  // blown up and the message says where.
  void check_density(const World<D>& w, const ParticleSet<D>& L,
                     const std::vector<double>& rho) const {
    const double rho0 = eos_->reference_density();
    const std::size_t i = first_index_where(L.owned(), [&](std::size_t k) {
      const double ratio = rho[k] / rho0;
      return !(ratio > 0.5 && ratio < 1.5);
    });
    if (i < L.owned()) {
      std::ostringstream os;
      os << "step " << w.step << ", t = " << w.t << " s: layer '" << L.name() << "' particle id "
         << L.id[i] << " at (" << L.x[i].transpose() << "): density " << rho[i]
         << " kg/m^3 is outside [0.5, 1.5] x rho0"
         << " (|v| = " << L.v[i].norm() << " m/s; raise the sound speed or lower time.cfl)";
      throw SimulationError(os.str());
    }
  }

  std::string model_;  // water or air
  std::size_t layer_;
  std::unique_ptr<EquationOfState> eos_;
  WaterParameters params_;
  std::vector<std::size_t> dummy_walls_;
  std::vector<RepulsiveWall> repulsive_;
  double c_max_ = 0.0;
  bool porous_ = false;
  std::vector<double> intrinsic_;         // rho / n of pore water, step scratch
  std::vector<Vec<D>> density_gradient_;  // renormalised delta-SPH, step scratch
};

// The water rates at one particle: what each source kind adds up, and the update.
template <int D>
struct WaterAcc {
  Vec<D> a = Vec<D>::Zero();
  Vec<D> shift = Vec<D>::Zero();
  double drho = 0.0;
  // Pore water: the pressure force and the kernel's first moment -sum V_j x_ij . grad W / D.
  Vec<D> pressure = Vec<D>::Zero();
  double moment = 0.0;
  // Pore water under suction: the whole first moment -sum V_j grad W x_ij^T, whose inverse
  // makes the difference form exact for a linear pressure where the kernel is cut (the soil's
  // surface), so that a hydrostatic suction holds there.
  Eigen::Matrix<double, D, D> gradient_moment = Eigen::Matrix<double, D, D>::Zero();
};

// A first moment of at least a quarter of a full kernel's (1 in each axis).
inline constexpr double kLeastMomentDeterminant = 0.25;

template <int D>
struct WaterRates {
  ParticleSet<D>& self;
  std::vector<Vec<D>>& xsph;  // the layer's XSPH velocity correction
  Vec<D> gravity;
  bool normalise;               // the pore pressure force by the kernel's first moment above 1
  const double* porosity;       // pore water with the mixture_flux continuity; else null
  const double* porosity_rate;  // dn/dt at a fixed point, with it
  bool suction;                 // pore water under suction: its difference form corrected
  WaterAcc<D> initialize(std::size_t) const { return {}; }
  void update(std::size_t i, const WaterAcc<D>& acc) const {
    const double moment = normalise ? std::max(1.0, acc.moment / D) : 1.0;
    Vec<D> pressure = acc.pressure / moment;
    if (suction && self.p[i] < 0.0) {
      // Only where the moment is a kernel's, not a stray particle's few neighbours.
      const double det = acc.gradient_moment.determinant();
      if (det > kLeastMomentDeterminant) pressure = acc.gradient_moment.inverse() * acc.pressure;
    }
    self.a[i] += acc.a + pressure + gravity;
    self.drho[i] += acc.drho;
    if (porosity_rate) self.drho[i] -= self.rho[i] / porosity[i] * porosity_rate[i];
    xsph[i] += acc.shift;
  }
};

// What every water pair form reads.
template <int D>
struct WaterPairContext {
  const ParticleSet<D>* self;
  const WaterParameters* prm;
  const double* porosity;          // pore water: the layer's porosity; else null
  const Vec<D>* water_flux;        // pore water, mixture_flux continuity: n v_w; else null
  const Vec<D>* density_gradient;  // renormalised delta-SPH: the layer's; else null
  Vec<D> gravity;
  double h, c0, rho0;
  // Formed once, not a division in every pair (the hydrostatic density gradient is it times g).
  double rho0_over_c0_squared = rho0 / (c0 * c0);
};

// 2 (rho_j - rho_i) less what a linear field of the gradient left alone gives over x_ji.
template <int D>
inline double diffused_difference(const WaterPairContext<D>& c, std::size_t i, std::uint32_t j,
                                  double rho_i, double rho_j, const Pair<D>& pr) {
  if (c.density_gradient)
    return 2.0 * (rho_j - rho_i) + (c.density_gradient[i] + c.density_gradient[j]).dot(pr.xij);
  // rho^H_ji = -rho0 g.x_ij / c0^2
  const double hydro = -c.rho0_over_c0_squared * c.gravity.dot(pr.xij);
  return 2.0 * (rho_j - rho_i - hydro);
}

// Free water from water (Fluid: XSPH and density diffusion too) or from a dummy wall.
template <int D, bool Fluid>
struct FreeWaterPairs {
  WaterPairContext<D> c;
  void interact(WaterAcc<D>& acc, std::size_t i, const Source<D>& s, std::uint32_t j,
                const Pair<D>& pr) const {
    const ParticleSet<D>& self = *c.self;
    const ParticleSet<D>& o = *s.set;
    const WaterParameters& prm = *c.prm;
    const double rho_i = self.rho[i], rho_j = o.rho[j];
    const Vec<D> vij = self.v[i] - o.v[j];
    const double mj = o.m[j];
    double coeff = self.p[i] / (rho_i * rho_i) + o.p[j] / (rho_j * rho_j);
    const double vx = vij.dot(pr.xij);
    const double inverse_rho_bar = 2.0 / (rho_i + rho_j);  // one division for both terms
    if (vx < 0.0 && (Fluid || prm.wall_no_slip))
      coeff += monaghan_rho_pi(vx, pr.r, c.h, c.c0, prm.alpha, prm.beta) * inverse_rho_bar;
    acc.a -= mj * coeff * pr.grad_w;
    acc.drho += mj * vij.dot(pr.grad_w);
    if constexpr (Fluid) {
      acc.shift -= prm.xsph * mj * inverse_rho_bar * pr.w * vij;
      if (prm.density_diffusion > 0.0) {
        // psi_ij = (2 (rho_j - rho_i) - (G_i + G_j).x_ji) / r^2, G the gradient left alone;
        // psi_ij x_ji . grad W = -psi_ij r^2 dW/dr / r, so no division by r^2.
        const double psi_r2 = diffused_difference(c, i, j, rho_i, rho_j, pr);
        acc.drho -= prm.density_diffusion * c.h * c.c0 * psi_r2 * pr.dw_over_r * mj / rho_j;
      }
    }
  }
};

// Pore water (partial densities) from pore water (Fluid) or from a dummy wall: V_j = m_j / rho_j
// is the mixture volume of particle j, rho / n the intrinsic density (walls carry it, n = 1).
template <int D, bool Fluid>
struct PoreWaterPairs {
  WaterPairContext<D> c;
  GEOSPH_FLATTEN void interact(WaterAcc<D>& acc, std::size_t i, const Source<D>& s, std::uint32_t j,
                               const Pair<D>& pr) const {
    const ParticleSet<D>& self = *c.self;
    const ParticleSet<D>& o = *s.set;
    const WaterParameters& prm = *c.prm;
    const double n_i = c.porosity[i], n_j = Fluid ? c.porosity[j] : 1.0;
    const double rho_i = self.rho[i], rho_j = o.rho[j];
    const double vol_j = o.m[j] / rho_j;
    const double rho_wi = rho_i / n_i, rho_wj = rho_j / n_j;
    const Vec<D> vij = self.v[i] - o.v[j];
    // p_j + p_i, or under suction p_j - p_i: equal at p_i = 0.
    const double p_i = prm.suction_difference && self.p[i] < 0.0 ? -self.p[i] : self.p[i];
    acc.pressure -= vol_j * (o.p[j] + p_i) / rho_wi * pr.grad_w;
    if (prm.suction_difference) acc.gradient_moment -= vol_j * pr.grad_w * pr.xij.transpose();
    if (prm.normalised_pressure_gradient) acc.moment -= vol_j * pr.xij.dot(pr.grad_w);
    const double vx = vij.dot(pr.xij);
    if (vx < 0.0 && (Fluid || prm.wall_no_slip))
      acc.a -= vol_j * monaghan_rho_pi(vx, pr.r, c.h, c.c0, prm.alpha, prm.beta) * pr.grad_w;
    if (c.water_flux) {
      const Vec<D> flux_j = Fluid ? c.water_flux[j] : o.v[j];  // a wall: n = 1
      acc.drho += rho_i / n_i * vol_j * (c.water_flux[i] - flux_j).dot(pr.grad_w);
    } else {
      acc.drho +=
          (prm.pore_continuity == WaterParameters::PoreContinuity::mass ? o.m[j] : rho_i * vol_j) *
          vij.dot(pr.grad_w);
    }
    if constexpr (Fluid) {
      acc.shift -= prm.xsph * vol_j * pr.w * vij;
      // Not under suction: there the intrinsic density stays rho0 (the capillary pressure
      // carries the head), and the hydrostatic part would drive a density flux at rest.
      const bool suction = prm.suction_difference && (self.p[i] < 0.0 || o.p[j] < 0.0);
      if (prm.density_diffusion > 0.0 && !suction) {
        // On the intrinsic density, so that the step in n at a mudline is not diffused.
        const double psi_r2 = diffused_difference(c, i, j, rho_wi, rho_wj, pr);
        acc.drho -= n_i * prm.density_diffusion * c.h * c.c0 * psi_r2 * pr.dw_over_r * vol_j;
      }
    }
  }
};

// Monaghan (1994) repulsive wall: f = D [(r0/r)^12 - (r0/r)^4] x / r^2 inside r0.
template <int D>
struct RepulsivePairs {
  RepulsiveWall wall;
  void interact(WaterAcc<D>& acc, std::size_t, const Source<D>&, std::uint32_t,
                const Pair<D>& pr) const {
    if (pr.r < wall.cutoff && pr.r > 0.0) {
      const double q = wall.cutoff / pr.r;
      const double q4 = q * q * q * q;
      acc.a += wall.strength * (q4 * q4 * q4 - q4) / (pr.r * pr.r) * pr.xij;
    }
  }
};

template <int D>
void FluidPhase<D>::rates(World<D>& w) {
  auto& L = w.layers[layer_];
  const bool flux = porous_ && mixture_flux();
  const WaterRates<D> dest{L,
                           L.vector(kXsphVelocity),
                           w.gravity,
                           porous_ && params_.normalised_pressure_gradient,
                           flux ? L.scalar(kPorosity).data() : nullptr,
                           flux ? L.scalar(kPorosityRate).data() : nullptr,
                           porous_ && params_.suction_difference};
  const WaterPairContext<D> c{&L,
                              &params_,
                              porous_ ? L.scalar(kPorosity).data() : nullptr,
                              flux ? L.vector(kWaterFlux).data() : nullptr,
                              renormalised() ? density_gradient_.data() : nullptr,
                              w.gravity,
                              kernel_h(w.kernel),
                              eos_->reference_sound_speed(),
                              eos_->reference_density()};
  SourcesOf<D, RepulsivePairs<D>> repulsive;
  for (const auto& r : repulsive_) repulsive.push_back({{r.layer, &w.layers[r.layer]}, {r}});
  // The pair forms are picked here, once: free or pore water, each with its dummy-wall form.
  auto run = [&](auto fluid_pairs, auto wall_pairs) {
    SourcesOf<D, decltype(fluid_pairs)> fluid{{{layer_, &L}, fluid_pairs}};
    SourcesOf<D, decltype(wall_pairs)> walls;
    for (std::size_t k : dummy_walls_) walls.push_back({{k, &w.layers[k]}, wall_pairs});
    gather<D>(w.neighbours, layer_, L, w.kernel, dest, fluid, walls, repulsive);
  };
  if (porous_)
    run(PoreWaterPairs<D, true>{c}, PoreWaterPairs<D, false>{c});
  else
    run(FreeWaterPairs<D, true>{c}, FreeWaterPairs<D, false>{c});
}

}  // namespace geosph
