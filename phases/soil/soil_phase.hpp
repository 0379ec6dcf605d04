// The soil skeleton as a layer of its own (Bui et al. 2008): continuity, momentum with the full
// stress tensor, velocity gradient -> strain rate and spin, stress from a law of the registry
// (Jaumann rate), Monaghan artificial viscosity, artificial stress against tensile instability,
// and an optional damping phase for the geostatic state. Stress is 3x3 (plane strain in 2D).
// The velocity gradient and the artificial stress live only within one rate evaluation, so they
// are layer scratch, D x D, not particle fields; the stress rate is a field the integrator steps.
#pragma once

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "constitutive/soil/soil_model.hpp"
#include "core/artificial_viscosity.hpp"
#include "core/pair_loop.hpp"
#include "core/parallel.hpp"
#include "core/phase.hpp"
#include "core/simulation.hpp"
#include "core/solid_layer.hpp"
#include "core/stability.hpp"
#include "core/world.hpp"

namespace geosph {

struct SoilParameters {
  double alpha = 0.1, beta = 0.0;            // artificial viscosity (granular flow: 0.1, 0)
  double artificial_stress = 0.5;            // epsilon; 0 = off
  double artificial_stress_exponent = 2.55;  // n
  double damping = 0.0;                      // xi of -xi sqrt(E / (rho h^2)) v; 0 = off
  double damping_until = 0.0;                // s
  double density = 2000.0;                   // kg/m^3
  double young_modulus = 1e7;                // for the sound speed of the viscosity and damping
  bool rigid = false;  // a fixed porous skeleton: no motion, no stress change, no time step
  int stress_regularisation = 0;  // every N steps the flowing soil's stress its linear fit; 0: off
};

// The soil's start: its particles' density and the geostatic stress.
struct SoilSetup {
  double density = 2000.0;     // the particles' density: dry bulk = (1 - n) rho_s
  double grain_density = 0.0;  // rho_s, where the case gives a porosity (else 0)
  bool k0_initial = false;
  double k0 = 0.5;
  double water_table = -1e300;         // m; below it the initial effective stress takes buoyancy
  double pore_fluid_density = 1000.0;  // of the water that buoys it (a coupling sets it)
};

// A particle's acceleration by the pair forces, all of them and the parts of viscosity between
// soil particles, artificial stress and wall particles (the rest is the soil's own stress).
template <int D>
struct SoilPairForces {
  Vec<D> pairs, viscous, artificial, wall;
};

template <int D>
struct SoilRates;
template <int D>
struct StressFit;

template <int D>
class SoilPhase final : public Phase<D>, public SolidLayer {
 public:
  using MatD = Eigen::Matrix<double, D, D>;

  SoilPhase(std::size_t layer, std::unique_ptr<SoilModel> law, SoilParameters p, SoilSetup setup)
      : layer_(layer),
        law_(std::move(law)),
        p_(p),
        setup_(setup),
        state_names_(law_->state_variables()) {
    if (state_names_.size() > kMaxState)
      throw std::invalid_argument("a soil law may declare at most " + std::to_string(kMaxState) +
                                  " state variables; this one declares " +
                                  std::to_string(state_names_.size()));
  }

  std::string name() const override { return "soil"; }
  std::size_t layer() const override { return layer_; }
  void add_stress_wall(std::size_t layer, WallContact contact) override {
    walls_.push_back({layer, contact});
  }
  double friction_angle() const override {
    for (const auto& [key, value] : law_->strength())
      if (key == "friction_angle") return value;
    return NAN;
  }
  const SoilModel& law() const { return *law_; }
  // Another law of the same state variables, before the run starts (strength reduction).
  void set_law(std::unique_ptr<SoilModel> law) {
    if (law->state_variables() != state_names_)
      throw std::invalid_argument("a replacement soil law must keep the state variables");
    law_ = std::move(law);
  }
  SolidLayer* solid() override { return this; }
  double wall_density() const override { return setup_.density; }
  double grain_density() const override { return setup_.grain_density; }
  bool rigid() const override { return p_.rigid; }
  void set_pore_pressure_field(const std::string& field) override { pore_field_ = field; }
  void set_pore_fluid_density(double rho) override { setup_.pore_fluid_density = rho; }
  double initial_k0() const override { return setup_.k0_initial ? setup_.k0 : NAN; }

  // At the block's velocity and the dry bulk (or partial) density; geostatic when asked:
  // sigma_v = -rho g (H - z), sigma_h = K0 sigma_v (plane strain: zz too), the effective stress
  // below a water table lighter by the buoyancy (1 - n) rho_w g. With gravity tilted off the
  // last axis (an infinite slope in its own frame) g is its normal part, and the layer carries
  // the shear of its downslope part, sigma_xz = rho g_x (H - z).
  void place(World<D>& w, const std::vector<PlacedParticle<D>>& particles) override {
    auto& L = w.layers[layer_];
    L.reserve(L.size() + particles.size());
    const double g_normal = -w.gravity[D - 1];
    for (const auto& pt : particles) {
      L.push_back(pt.x, pt.v, setup_.density * std::pow(w.dx, D), setup_.density);
      if (!setup_.k0_initial) continue;
      const double z = pt.x[D - 1], top = pt.top;
      double sv = -setup_.density * g_normal * (top - z);
      if (setup_.grain_density > 0.0)
        sv += setup_.density / setup_.grain_density * setup_.pore_fluid_density * g_normal *
              std::max(0.0, std::min(top, setup_.water_table) - z);
      Mat3 s = Mat3::Identity() * setup_.k0 * sv;
      s(D - 1, D - 1) = sv;
      for (int d = 0; d < D - 1; ++d)
        if (w.gravity[d] != 0.0)
          s(d, D - 1) = s(D - 1, d) = setup_.density * w.gravity[d] * (top - z);
      L.tensor("stress").back() = s;
    }
  }

  // Declares the fields this layer carries: stress and its rate, displacement, the law's state
  // variables and their rates. (The integrator adds the previous time levels it keeps.)
  void declare_fields(ParticleSet<D>& L) const {
    L.add_tensor("stress");
    L.add_tensor(rate_name("stress"));
    L.add_vector("displacement");
    for (const auto& s : state_names_) {
      L.add_scalar(s);
      L.add_scalar(rate_name(s));
    }
  }

  std::vector<Stage<D>> stages(const World<D>& w) override {
    const std::string me = w.layers[layer_].name();
    std::vector<Stage<D>> out;
    out.push_back({"soil mean pressure and artificial stress",
                   me,
                   {},
                   {},
                   fields_of(me, {"stress", "rho"}),
                   fields_of(me, {"p", "artificial_stress"}),
                   [this](World<D>& world) { pressure(world); }});
    Stage<D> rates_stage{"soil rates: continuity, momentum, velocity gradient",
                         me,
                         {},
                         {},
                         fields_of(me, {"stress", "artificial_stress"}),
                         fields_of(me, {"a", "drho", "velocity_gradient"}),
                         [this](World<D>& world) { rates(world); }};
    std::vector<std::string> at_soil{"x", "v", "m", "rho", "stress", "artificial_stress"};
    if (!pore_field_.empty()) at_soil.push_back(pore_field_);
    rates_stage.from(me, at_soil);
    for (const auto& wall : walls_) {
      std::vector<std::string> at_wall{"x", "v", "m", "rho", "stress"};
      if (wall.contact.slip != WallContact::Slip::no_slip) at_wall.push_back(kSlipVelocity);
      if (!pore_field_.empty() && w.layers[wall.layer].has_scalar(pore_field_))
        at_wall.push_back(pore_field_);
      rates_stage.from(w.layers[wall.layer].name(), at_wall);
    }
    out.push_back(std::move(rates_stage));
    std::vector<std::string> law_reads{"velocity_gradient", "stress"},
        law_writes{rate_name("stress")};
    for (const auto& s : state_names_) {
      law_reads.push_back(s);
      law_writes.push_back(rate_name(s));
    }
    out.push_back({"soil stress rate from the law",
                   me,
                   {},
                   {},
                   fields_of(me, law_reads),
                   fields_of(me, law_writes),
                   [this](World<D>& world) { stress_rates(world); }});
    return out;
  }

  void pressure(World<D>& w) {
    auto& L = w.layers[layer_];
    auto& sigma = L.tensor("stress");
    const long n = static_cast<long>(L.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) L.p[i] = -sigma[i].trace() / 3.0;
    if (p_.artificial_stress > 0.0) artificial_stress(L);
  }

  void rates(World<D>& w);
  template <bool WithPore>
  void gather_soil(World<D>& w, const SoilRates<D>& dest);

  // The stress rate from the law (Jaumann), and the rates of its state variables, at the
  // velocity gradient of this evaluation.
  void stress_rates(World<D>& w) {
    auto& L = w.layers[layer_];
    const std::size_t n = L.owned(), n_state = state_names_.size();
    stress_power_.assign(n, 0.0);
    if (p_.rigid) return;  // its rates stay zero
    std::vector<double>* state[kMaxState];
    std::vector<double>* state_rate[kMaxState];
    for (std::size_t k = 0; k < n_state; ++k) {
      state[k] = &L.scalar(state_names_[k]);
      state_rate[k] = &L.scalar(rate_name(state_names_[k]));
    }
    auto& sigma = L.tensor("stress");
    auto& sigma_rate = L.tensor(rate_name("stress"));
    in_batches(n, [&](Batch& b, std::size_t i0, std::size_t count) {
      for (std::size_t k = 0; k < count; ++k) {
        Mat3 grad = Mat3::Zero();
        grad.template topLeftCorner<D, D>() = velocity_gradient_[i0 + k];
        stress_power_[i0 + k] = (sigma[i0 + k].array() * grad.array()).sum();
        b.strain_rate[k] = 0.5 * (grad + grad.transpose());
        b.spin[k] = 0.5 * (grad - grad.transpose());
      }
      for (std::size_t k = 0; k < n_state; ++k) {
        b.state[k] = state[k]->data() + i0;
        b.state_rate[k] = state_rate[k]->data() + i0;
      }
      const SoilPoints pts{{sigma.data() + i0, count},
                           {b.strain_rate.data(), count},
                           {b.spin.data(), count},
                           {b.state.data(), n_state}};
      law_->rates(pts, {{sigma_rate.data() + i0, count}, {b.state_rate.data(), n_state}});
    });
  }

  // Elastic energy per unit volume: s:s / 4G + (tr sigma)^2 / 18K, s:s = sigma:sigma - tr^2 / 3.
  static double elastic_density(const Mat3& sigma, double shear, double bulk) {
    const double tr = sigma.trace(), ss = (sigma.array() * sigma.array()).sum() - tr * tr / 3.0;
    return ss / (4.0 * shear) + tr * tr / (18.0 * bulk);
  }

  // The soil's elastic energy on every rank (the serial sum on one process).
  double elastic_energy(const World<D>& w, const ParticleSet<D>& L) const {
    if (!w.distribution) return elastic_energy(L);
    const auto& sigma = L.tensor("stress");
    const double g = law_->shear_modulus(), k = law_->bulk_modulus();
    return sums_over_ranks<1>(w, L.owned(), [&](std::size_t i, std::array<double, 1>& s) {
      s[0] += L.m[i] / L.rho[i] * elastic_density(sigma[i], g, k);
    })[0];
  }
  double elastic_energy(const ParticleSet<D>& L) const {
    const auto& sigma = L.tensor("stress");
    double e = 0.0;
    const double g = law_->shear_modulus(), k = law_->bulk_modulus();
    for (std::size_t i = 0; i < L.owned(); ++i)
      e += L.m[i] / L.rho[i] * elastic_density(sigma[i], g, k);
    return e;
  }

  // The stress leaps like the density, in the scheme's sequence (a forward-Euler stress beside
  // Verlet velocities grows an oscillation); state variables only grow (plastic strain): a
  // forward step is enough.
  std::vector<TimeLevel> time_levels(const World<D>&) const override {
    std::vector<TimeLevel> out{{layer_, "stress", rate_name("stress"), Advance::leap}};
    for (const auto& s : state_names_) out.push_back({layer_, s, rate_name(s), Advance::forward});
    return out;
  }

  // The law's correction (return to the yield surface) after each update of the stress.
  void after_advance(World<D>& w) override {
    auto& L = w.layers[layer_];
    const std::size_t n = L.owned(), n_state = state_names_.size();
    std::vector<double>* state[kMaxState];
    for (std::size_t k = 0; k < n_state; ++k) state[k] = &L.scalar(state_names_[k]);
    auto& sigma = L.tensor("stress");
    in_batches(n, [&](Batch& b, std::size_t i0, std::size_t count) {
      for (std::size_t k = 0; k < n_state; ++k) b.state[k] = state[k]->data() + i0;
      law_->correct({{sigma.data() + i0, count},
                     {b.strain_rate.data(), 0},
                     {b.spin.data(), 0},
                     {b.state.data(), n_state}});
    });
  }

  void implicit_velocity(World<D>&, const VelocityUpdate<D>& up) override {
    velocity_step_ = up.step;
  }

  void before_step(World<D>& w) override {
    shift_displacement(w.layers[layer_], -1.0);
  }
  void after_step(World<D>& w) override {
    auto& L = w.layers[layer_];
    shift_displacement(L, 1.0);
    record_energy(w.energy_of(layer_), w, L, w.dt);
    const int every = p_.stress_regularisation;
    if (every > 0 && !p_.rigid && (w.step + 1) % static_cast<std::size_t>(every) == 0)
      regularise_stress(w);
  }

  // Stress regularisation (Nguyen et al. 2017): the stress of each flowing particle (its law's
  // plastic strain grows, or a tension cut left it at zero) becomes the linear moving-least-squares
  // fit of the soil's stresses in its kernel, evaluated at the particle (a Shepard mean where the
  // kernel's neighbours cannot fix a plane). In the flow the rate form integrates the noise of the
  // SPH velocity divergence into the mean stress, and a particle it takes into tension is cut to
  // zero stress and carries no weight; the fit is exact for a linear stress field, and the soil
  // inside its yield surface keeps its own stress (its elastic memory). What the change takes out
  // of the stored elastic energy is counted as dissipated.
  void regularise_stress(World<D>& w) {
    auto& L = w.layers[layer_];
    w.rebuild_neighbours();  // at the positions the step ended at
    auto& sigma = L.tensor("stress");
    const std::size_t n = L.owned();
    const std::string flow_name = rate_name("plastic_strain");
    const std::vector<double>* flow = L.has_scalar(flow_name) ? &L.scalar(flow_name) : nullptr;
    flowing_.clear();
    for (std::size_t i = 0; i < n; ++i)
      if ((flow && (*flow)[i] > 0.0) || sigma[i].norm() <= kStressFree)
        flowing_.push_back(static_cast<std::uint32_t>(i));
    smoothed_.resize(flowing_.size());
    const StressFit<D> fit{L, sigma, kernel_w<D>(w.kernel, 0.0), 1.0 / kernel_h(w.kernel)};
    const long count = static_cast<long>(flowing_.size());
    std::visit(
        [&](const auto& kernel) {
#pragma omp parallel for schedule(dynamic, 256)
          for (long k = 0; k < count; ++k) {
            const std::size_t i = flowing_[static_cast<std::size_t>(k)];
            typename StressFit<D>::Acc acc;
            fit.add(acc, Vec<D>::Zero(), fit.w0, i);  // itself
            w.neighbours.visit(L.x[i], layer_, L.x,
                               [&](std::uint32_t j, const Vec<D>& xij, double r2) {
                                 if (j != i) fit.add(acc, xij, kernel.w(std::sqrt(r2)), j);
                               });
            smoothed_[static_cast<std::size_t>(k)] = fit.value(acc);
          }
        },
        w.kernel);
    const double before = elastic_energy(w, L);
    for (std::size_t k = 0; k < flowing_.size(); ++k) sigma[flowing_[k]] = smoothed_[k];
    after_advance(w);  // a fit of states inside the yield surface may still leave it
    const double after = elastic_energy(w, L);
    EnergyRecord& e = w.energy_of(layer_);
    e.plastic += before - after;
    e.elastic = after;
  }

  void start(World<D>& w) override {
    const auto& L = w.layers[layer_];
    EnergyRecord& e = w.energy_of(layer_);
    e = EnergyRecord{};
    e.kept = true;
    e.elastic = e.elastic_start = elastic_energy(w, L);
    if (!w.distribution) {
      e.kinetic_start = kinetic_energy(L);
      e.potential_start = potential_energy(L, w.gravity);
      return;
    }
    const auto start =
        sums_over_ranks<2>(w, L.owned(), [&](std::size_t i, std::array<double, 2>& s) {
          s[0] += 0.5 * L.m[i] * L.v[i].squaredNorm();
          s[1] -= L.m[i] * w.gravity.dot(L.x[i]);
        });
    e.kinetic_start = start[0];
    e.potential_start = start[1];
  }

  // A start the law cannot hold: particles whose stress its correction (the return to the yield
  // surface, the tension cut) would change, e.g. a K0 whose Mohr circle reaches into tension in
  // a soil without cohesion (on a saturated steep slope: docs/VALIDATION.md).
  std::vector<std::string> start_notes(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    const std::size_t n = L.owned(), n_state = state_names_.size();
    if (n == 0 || p_.rigid) return {};
    const auto& start = L.tensor("stress");
    std::vector<Mat3> sigma(start.begin(), start.begin() + static_cast<long>(n));
    std::vector<std::vector<double>> state(n_state);
    std::array<double*, kMaxState> columns{};
    for (std::size_t k = 0; k < n_state; ++k) {
      const auto& f = L.scalar(state_names_[k]);
      state[k].assign(f.begin(), f.begin() + static_cast<long>(n));
      columns[k] = state[k].data();
    }
    law_->correct({{sigma.data(), n}, {}, {}, {columns.data(), n_state}});
    std::size_t outside = 0;
    double largest = 0.0;  // the largest change, Pa
    for (std::size_t i = 0; i < n; ++i) {
      const double change = (sigma[i] - start[i]).norm();
      if (change > 1e-9 * (1.0 + start[i].norm())) ++outside;
      largest = std::max(largest, change);
    }
    if (outside == 0) return {};
    std::ostringstream os;
    os.precision(3);
    os << "layer '" << L.name() << "': " << outside << " of " << n
       << " particles start outside their law's yield surface: the first step returns their "
          "stress to it (by up to "
       << largest << " Pa)";
    return {os.str()};
  }

  double max_dt(const World<D>& w) const override {
    if (p_.rigid) return std::numeric_limits<double>::infinity();
    const auto& L = w.layers[layer_];
    const auto [v_max, a_max] = max_speed_and_acceleration(L);
    const double h = kernel_h(w.kernel);
    const double c_p = std::sqrt(law_->p_wave_modulus() / p_.density);
    const double dt_cfl = h / (c_p + v_max);
    const double dt_force = a_max > 0.0 ? std::sqrt(h / a_max) : dt_cfl;
    return std::min(dt_cfl, dt_force);
  }

 private:
  // u -= x before the drift and u += x after it: u gains exactly the step's motion.
  void shift_displacement(ParticleSet<D>& L, double sign) const {
    auto& u = L.vector("displacement");
    const long n = static_cast<long>(L.owned());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) u[i] += sign * L.x[i];
  }

  // One step's work (in fixed chunks: the record does not depend on the thread count). The forces
  // of its last rate evaluation (a scheme's midpoint) act at the velocity vbar = v - s a / 2 of the
  // update v = base + s a, so that dt m vbar . a is the step's share of the kinetic energy's change
  // (Verlet's leap over two steps included). The plastic work is what the step's strain increment
  // dt d put in at the stress those forces used (the evaluation's, the discrete dual of their work)
  // that the elastic energy did not store, particle by particle at its volume now: V (dt
  // sigma_eval : d - (E_n+1 - E_n)), the return to the yield surface and the tension cut-off
  // included; E_n is of the stress's previous level, which every scheme leaves at the step's start
  // value. (The step's mean stress instead missed what a stress jump between steps, a
  // regularisation, changed: docs/VALIDATION.md. The elastic energy's change with the particle's
  // volume, second order in the strain, is left to the residual.)
  void record_energy(EnergyRecord& e, const World<D>& w, const ParticleSet<D>& L, double dt) {
    // A world restored without its rates evaluated again (Simulation::resume) has none to use.
    if (forces_.size() != L.owned() || velocity_gradient_.size() != L.owned() ||
        stress_power_.size() != L.owned())
      return;
    const auto& sigma = L.tensor("stress");
    const auto& sigma_start = L.tensor(previous_name("stress"));
    const double shear = law_->shear_modulus(), bulk = law_->bulk_modulus();
    enum { viscous, artificial, wall, stress, other, elastic, plastic };
    const auto sum = sums_over_ranks<7>(w, L.owned(), [&](std::size_t i, std::array<double, 7>& s) {
      const Vec<D> mv = L.m[i] * (L.v[i] - 0.5 * velocity_step_ * L.a[i]);
      const SoilPairForces<D>& f = forces_[i];
      s[viscous] += mv.dot(f.viscous);
      s[artificial] += mv.dot(f.artificial);
      s[wall] += mv.dot(f.wall);
      s[stress] += mv.dot(f.pairs - f.viscous - f.artificial - f.wall);
      s[other] += mv.dot(L.a[i] - w.gravity - f.pairs);
      const double volume = L.m[i] / L.rho[i];
      const double stored = elastic_density(sigma[i], shear, bulk);
      s[elastic] += volume * stored;
      s[plastic] +=
          volume * (dt * stress_power_[i] - stored + elastic_density(sigma_start[i], shear, bulk));
    });
    e.viscous -= dt * sum[viscous];
    e.wall += dt * sum[wall];
    e.artificial_stress += dt * sum[artificial];
    e.stress_work += dt * sum[stress];
    e.other += dt * sum[other];
    e.plastic += sum[plastic];
    e.elastic = sum[elastic];
  }

  static std::string rate_name(const std::string& field) {
    return field + "_rate";
  }

  struct Wall {
    std::size_t layer;
    WallContact contact;
  };

  // A thread's batch of material points for the law: a few dozen, so the scratch stays in cache
  // and costs nothing per particle.
  static constexpr std::size_t kBatch = 64, kMaxState = 8;
  static constexpr double kStressFree = 1e-3;  // Pa: a stress cut to the apex
  struct Batch {
    std::array<Mat3, kBatch> strain_rate, spin;
    std::array<double*, kMaxState> state, state_rate;
  };

  // Runs f(batch scratch, first, count) over [0, n) in batches of kBatch, spread over the threads.
  template <class F>
  void in_batches(std::size_t n, F&& f) {
    const long batches = static_cast<long>((n + kBatch - 1) / kBatch);
    batch_.resize(static_cast<std::size_t>(thread_count()));
#pragma omp parallel
    {
      Batch& b = batch_[static_cast<std::size_t>(thread_index())];
#pragma omp for schedule(static)
      for (long c = 0; c < batches; ++c) {
        const std::size_t i0 = static_cast<std::size_t>(c) * kBatch;
        f(b, i0, std::min(kBatch, n - i0));
      }
    }
  }

  // R = -eps sigma_a / rho^2 along principal directions with tensile sigma_a only (Gray et al.).
  void artificial_stress(ParticleSet<D>& L) {
    const auto& sigma = L.tensor("stress");
    auto& R = artificial_stress_;
    R.resize(L.size());
    tensile_.resize(L.size());
    const long n = static_cast<long>(L.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      tensile_[i] = 0;
      R[i].setZero();
      if (surely_compressive(sigma[i])) continue;  // most soil: no eigen-solve, R = 0
      Eigen::SelfAdjointEigenSolver<Mat3> es(sigma[i]);
      const Eigen::Vector3d& s = es.eigenvalues();
      Eigen::Vector3d r = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k)
        if (s[k] > 0.0) r[k] = -p_.artificial_stress * s[k] / (L.rho[i] * L.rho[i]);
      if (r.isZero(0.0)) continue;
      const Mat3 full = es.eigenvectors() * r.asDiagonal() * es.eigenvectors().transpose();
      R[i] = full.template topLeftCorner<D, D>();  // only the in-plane part enters the pairs
      tensile_[i] = 1;
    }
  }

  // Gershgorin: every principal stress is below zero (with a margin far above rounding) when
  // each row's diagonal plus its off-diagonal magnitudes is.
  static bool surely_compressive(const Mat3& sigma) {
    const double margin = 1e-12 * sigma.cwiseAbs().maxCoeff();
    for (int k = 0; k < 3; ++k) {
      double bound = sigma(k, k);
      for (int l = 0; l < 3; ++l)
        if (l != k) bound += std::fabs(sigma(k, l));
      if (!(bound < -margin)) return false;
    }
    return true;
  }

  std::size_t layer_;
  std::unique_ptr<SoilModel> law_;
  SoilParameters p_;
  SoilSetup setup_;
  std::vector<std::string> state_names_;
  std::vector<Wall> walls_;
  std::string pore_field_;  // the total stress is the stress minus it (set by a coupling)
  // Scratch of one rate evaluation, reused: the velocity gradient (rates -> stress rates), the
  // artificial stress (pressure -> rates), one law batch per thread.
  std::vector<MatD> velocity_gradient_, artificial_stress_;
  std::vector<MatD> specific_stress_;   // sigma / rho^2 of each particle, for the pair loop
  std::vector<double> volume_;          // m / rho of each particle, for the pair loop
  std::vector<std::uint32_t> flowing_;  // the particles the regularisation fits
  std::vector<Mat3> smoothed_;          // their fitted stress, before it replaces theirs
  // sigma : L at the last rate evaluation, the stress the pair forces used (energy record).
  std::vector<double> stress_power_;
  std::vector<std::uint8_t> tensile_;  // 1 where the artificial stress is not zero
  std::vector<Batch> batch_;
  // The pair forces of the last rate evaluation by kind, for the energy record.
  std::vector<SoilPairForces<D>> forces_;
  double velocity_step_ = 0.0;  // s of the last velocity update v = base + s a
};

// The linear moving-least-squares fit of the soil's stress at a particle (basis 1, (x_j - x_i) / h
// over the kernel, itself included); a Shepard mean where the moment matrix is near singular.
template <int D>
struct StressFit {
  using Basis = Eigen::Matrix<double, D + 1, 1>;
  using Moment = Eigen::Matrix<double, D + 1, D + 1>;
  using Row = Eigen::Matrix<double, 1, 6>;  // xx, yy, zz, xy, xz, yz
  struct Acc {
    Moment moment = Moment::Zero();
    Eigen::Matrix<double, D + 1, 6> sums = Eigen::Matrix<double, D + 1, 6>::Zero();
  };
  const ParticleSet<D>& L;
  const std::vector<Mat3>& sigma;
  double w0, inv_h;

  static Row components(const Mat3& s) {
    Row r;
    r << s(0, 0), s(1, 1), s(2, 2), s(0, 1), s(0, 2), s(1, 2);
    return r;
  }
  // Particle j at x_ij = x_i - x_j with kernel value w (the particle itself at x_ij = 0, W(0)).
  void add(Acc& a, const Vec<D>& xij, double w, std::size_t j) const {
    Basis b;
    b[0] = 1.0;
    b.template tail<D>() = -inv_h * xij;
    const double vw = L.m[j] / L.rho[j] * w;
    a.moment.noalias() += vw * b * b.transpose();
    a.sums.noalias() += vw * b * components(sigma[j]);
  }
  Mat3 value(const Acc& a) const {
    Row r = a.sums.row(0) / a.moment(0, 0);
    const Eigen::FullPivLU<Moment> lu(a.moment);
    if (lu.rcond() > 1e-4) r = lu.solve(Basis::Unit(0)).transpose() * a.sums;
    Mat3 s;
    s << r[0], r[3], r[4], r[3], r[1], r[5], r[4], r[5], r[2];
    return s;
  }
};

// The soil rates at one particle: the sums every source kind adds to, and the update.
template <int D>
struct SoilRates {
  using MatD = Eigen::Matrix<double, D, D>;
  struct Acc {
    Vec<D> a = Vec<D>::Zero();
    double drho = 0.0;
    MatD grad_v = MatD::Zero();
    // The parts of a by kind, for the energy record: viscosity between soil particles, the
    // artificial stress, the wall particles' stress and viscosity (the rest is the soil's stress).
    Vec<D> a_viscous = Vec<D>::Zero(), a_artificial = Vec<D>::Zero(), a_wall = Vec<D>::Zero();
  };
  ParticleSet<D>& self;
  const std::vector<Mat3>& sigma;
  std::vector<MatD>& velocity_gradient;
  const std::vector<MatD>* art;  // null when artificial stress is off
  const std::uint8_t* tensile;   // where art is not zero: the pair term (a pow) only there
  const SoilParameters& prm;
  const std::vector<double>* pore;  // p_bar, subtracted from the stress; null when none
  Vec<D> gravity;
  double h, c, w_dx, damping;  // damping: xi sqrt(E / (rho h^2)), 0 when off
  SoilPairForces<D>* forces;   // per particle, for the energy record
  // Per soil particle, formed once a rate evaluation rather than once a pair: sigma / rho^2 (of
  // the in-plane stress) and the volume m / rho.
  const MatD* specific_stress;
  const double* volume;

  Acc initialize(std::size_t) const { return {}; }
  void update(std::size_t i, const Acc& acc) const {
    self.a[i] += acc.a + gravity - damping * self.v[i];
    self.drho[i] += acc.drho;
    velocity_gradient[i] = acc.grad_v;
    forces[i] = {acc.a, acc.a_viscous, acc.a_artificial, acc.a_wall};
  }
};

// The soil's sources by kind: the soil itself (artificial stress between soil particles), a
// no-slip stress wall, a free-slip or frictional one (a mirror: its stress and velocity are the
// soil's reflected in its plane, with the friction traction in its shear where it slides,
// boundaries/stress_wall.hpp; a wall that copied the soil's shear and moved with each particle did
// work on the sliding soil and grew a zero-stress column into a blow-up).
enum class SoilSource { soil, no_slip_wall, mirror_wall };

// WithPore: the total stress, the stress less a coupling's p_bar (a type of its own, so that a
// dry soil's pair loop carries none of it).
template <int D, SoilSource Kind, bool WithPore>
struct SoilPairs {
  using MatD = Eigen::Matrix<double, D, D>;
  const SoilRates<D>* r;
  const std::vector<Mat3>* stress;                     // the source's stress
  const std::vector<Vec<D>>* slip_velocity = nullptr;  // a mirror wall's; else null
  const std::vector<double>* pore = nullptr;           // the source's p_bar, where it has one

  // Flattened: left to itself GCC kept the pair's 2x2 products as calls (a quarter of the soil's
  // time), and this body as a call of its own per pair (docs/PERFORMANCE.md).
  GEOSPH_FLATTEN void interact(typename SoilRates<D>::Acc& acc, std::size_t i, const Source<D>& s,
                               std::uint32_t j, const Pair<D>& pr) const {
    const ParticleSet<D>& self = r->self;
    const ParticleSet<D>& o = *s.set;
    const MatD stress_j = (*stress)[j].template topLeftCorner<D, D>();
    Vec<D> vj = o.v[j];
    if constexpr (Kind == SoilSource::mirror_wall) vj = (*slip_velocity)[j];
    const double rho_i = self.rho[i], rho_j = o.rho[j], mj = o.m[j];
    const Vec<D> vij = self.v[i] - vj;
    constexpr bool soil = Kind == SoilSource::soil;
    const double volume_j = soil ? r->volume[j] : mj / rho_j;
    acc.grad_v -= volume_j * vij * pr.grad_w.transpose();  // sum V_j (v_j - v_i) (x) grad W
    acc.drho += mj * vij.dot(pr.grad_w);
    MatD stress_term = r->specific_stress[i];
    if constexpr (soil)
      stress_term += r->specific_stress[j];
    else
      stress_term += stress_j / (rho_j * rho_j);
    double pore_j_term = 0.0;  // p_bar_j / rho_j^2 where the total stress is asked for
    if constexpr (WithPore) {  // a wall without p_bar takes the soil particle's
      const double pore_i = (*r->pore)[i], pore_j = pore ? (*pore)[j] : pore_i;
      pore_j_term = pore_j / (rho_j * rho_j);
      stress_term -= MatD::Identity() * (pore_i / (rho_i * rho_i) + pore_j_term);
    }
    const double vx = vij.dot(pr.xij);
    double viscous = 0.0;
    if (vx < 0.0) {
      viscous = monaghan_rho_pi(vx, pr.r, r->h, r->c, r->prm.alpha, r->prm.beta) /
                (0.5 * (rho_i + rho_j));
      stress_term -= MatD::Identity() * viscous;
      if constexpr (Kind == SoilSource::soil) acc.a_viscous -= (mj * viscous) * pr.grad_w;
    }
    if constexpr (Kind == SoilSource::soil) {
      if (r->art && (r->tensile[i] | r->tensile[j])) {
        const double f = std::pow(pr.w / r->w_dx, r->prm.artificial_stress_exponent);
        const MatD art = f * ((*r->art)[i] + (*r->art)[j]);
        stress_term += art;
        acc.a_artificial += mj * art * pr.grad_w;
      }
    } else {
      acc.a_wall += mj * (stress_j / (rho_j * rho_j) - MatD::Identity() * (viscous + pore_j_term)) *
                    pr.grad_w;
    }
    acc.a += mj * stress_term * pr.grad_w;
  }
};

template <int D>
void SoilPhase<D>::rates(World<D>& w) {
  auto& L = w.layers[layer_];
  if (p_.rigid) {
    // Held where it was placed: neither its stress nor gravity moves it, no strain rate.
    for (auto& a : L.a) a.setZero();
    velocity_gradient_.assign(L.owned(), MatD::Zero());
    const Vec<D> zero = Vec<D>::Zero();
    forces_.assign(L.owned(), SoilPairForces<D>{zero, zero, zero, zero});
    return;
  }
  const double h = kernel_h(w.kernel);
  const double c = std::sqrt(p_.young_modulus / p_.density);  // as the seed paper's viscosity
  const double damping = (p_.damping > 0.0 && w.t < p_.damping_until)
                             ? p_.damping * std::sqrt(p_.young_modulus / (p_.density * h * h))
                             : 0.0;
  velocity_gradient_.resize(L.owned());
  forces_.resize(L.owned());
  specific_stress_.resize(L.size());
  volume_.resize(L.size());
  {
    const auto& sigma = L.tensor("stress");
    const long n = static_cast<long>(L.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      specific_stress_[i] = sigma[i].template topLeftCorner<D, D>() / (L.rho[i] * L.rho[i]);
      volume_[i] = L.m[i] / L.rho[i];
    }
  }
  const SoilRates<D> dest{L,
                          L.tensor("stress"),
                          velocity_gradient_,
                          p_.artificial_stress > 0.0 ? &artificial_stress_ : nullptr,
                          tensile_.data(),
                          p_,
                          pore_field_.empty() ? nullptr : &L.scalar(pore_field_),
                          w.gravity,
                          h,
                          c,
                          kernel_w<D>(w.kernel, w.dx),
                          damping,
                          forces_.data(),
                          specific_stress_.data(),
                          volume_.data()};
  if (pore_field_.empty())
    gather_soil<false>(w, dest);
  else
    gather_soil<true>(w, dest);
}

template <int D>
template <bool WithPore>
void SoilPhase<D>::gather_soil(World<D>& w, const SoilRates<D>& dest) {
  auto& L = w.layers[layer_];
  using Soil = SoilPairs<D, SoilSource::soil, WithPore>;
  using NoSlip = SoilPairs<D, SoilSource::no_slip_wall, WithPore>;
  using Mirror = SoilPairs<D, SoilSource::mirror_wall, WithPore>;
  const std::vector<double>* pore = WithPore ? &L.scalar(pore_field_) : nullptr;
  SourcesOf<D, Soil> soil{{{layer_, &L}, {&dest, &L.tensor("stress"), nullptr, pore}}};
  // In the case's order: it orders the sums.
  SourcesOf<D, std::variant<NoSlip, Mirror>> walls;
  for (const auto& wall : walls_) {
    auto& W = w.layers[wall.layer];
    const std::vector<double>* wall_pore =
        pore && W.has_scalar(pore_field_) ? &W.scalar(pore_field_) : nullptr;
    if (wall.contact.slip == WallContact::Slip::no_slip)
      walls.push_back({{wall.layer, &W}, NoSlip{&dest, &W.tensor("stress"), nullptr, wall_pore}});
    else
      walls.push_back({{wall.layer, &W},
                       Mirror{&dest, &W.tensor("stress"), &W.vector(kSlipVelocity), wall_pore}});
  }
  gather<D>(w.neighbours, layer_, L, w.kernel, dest, soil, walls);
}

}  // namespace geosph
