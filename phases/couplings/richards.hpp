// Unsaturated flow in a soil layer as a field on its own particles (mixed-form Richards, the
// single-layer alternative to pore water as particles): each soil particle carries its volumetric
// water content theta and the pressure head psi it sets through the retention law, theta =
// n S(-psi), or n + S_s (psi + h_e) where saturated (h_e a law's air-entry head). With the total
// head H = psi + z (z the height against gravity),
//   d theta_i / dt = sum_j V_j (K_i + K_j) (H_i - H_j) x_ij . grad W_ij / (r^2 + 0.01 h^2) + q_i,
// K = k_sat k_r(S_e): the SPH divergence of K grad H (Brookshaw 1985, Cleary & Monaghan 1999,
// with the arithmetic mean of K that Richards solvers take), conservative pair by pair. Walls
// that hold the soil are impermeable: each wall particle takes the head and conductivity of the
// soil particle at its mirror image in the wall's face (wall_heads), or the odd image of a
// pressure head held on the face (a drained face, a pond) with the face's conductivity. Held zones
// keep a head (the ground under a water table); inflow zones take a flux per unit area
// (infiltration, rain). Explicit in time: the step is at most h^2 C / (2 K) per particle, C = d
// theta / d psi.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "constitutive/retention/retention_law.hpp"
#include "core/kernel.hpp"
#include "core/pair_loop.hpp"
#include "core/piecewise_linear.hpp"
#include "core/vec.hpp"
#include "core/world.hpp"

namespace geosph {

inline const std::string kPonded = "ponded", kRunoff = "runoff", kRunoffRate = "runoff_rate";
inline const std::string kPressureHead = "pressure_head", kWaterContent = "water_content",
                         kWaterContentRate = "water_content_rate", kTotalHead = "total_head",
                         kMeanPorePressure = "mean_pore_pressure";

template <int D>
struct HeadZone {
  Vec<D> min, max;
  double total_head = 0.0;  // H held, m (when not by pressure head)
  // psi held, m, where given: a number or a profile against the initial profiles' height (a
  // water table in an infinite slope, psi = H cos b - height, is one)
  std::optional<PiecewiseLinear> pressure_head;
  bool contains(const Vec<D>& x) const { return inside_box<D>(x, min, max); }
};

template <int D>
struct InflowZone {
  Vec<D> min, max;
  PiecewiseLinear flux{{{0.0, 0.0}}};  // m/s into the soil per unit area, against time
  // Rain: a particle that saturates ponds (held at zero pressure head, what comes beyond the
  // soil's take running off) until the soil draws more than the rain brings.
  bool ponds = false;
  bool contains(const Vec<D>& x) const { return inside_box<D>(x, min, max); }
};

struct RichardsParameters {
  double porosity = 0.4;
  double saturated_conductivity = 1e-5;  // k_sat, m/s
  double specific_storage = 0.0;         // S_s, 1/m, where psi > 0
  bool unsaturated_storage = false;      // S_s on the water-filled pores where psi < 0 too
  double unit_weight = 9810.0;           // gamma_w, Pa per metre of head, for the pore pressure
  double water_density = 1000.0;         // rho_w, kg/m^3, the pore water's weight on the soil
  bool rigid_soil = true;   // a deforming soil takes Bishop's pore pressure and the water's weight
  double initial_k0 = NAN;  // the soil's K0 where it started geostatic from its dry weight
};

template <int D>
class RichardsCoupling final : public Component<D> {
 public:
  RichardsCoupling(std::size_t soil, std::vector<std::size_t> walls, RichardsParameters p,
                   std::unique_ptr<RetentionLaw> law, std::vector<HeadZone<D>> held,
                   std::vector<InflowZone<D>> inflow, PiecewiseLinear initial,
                   std::map<std::size_t, PiecewiseLinear> wall_flux = {},
                   std::map<std::size_t, PiecewiseLinear> wall_pressure = {},
                   std::set<std::size_t> seepage_faces = {})
      : soil_(soil),
        walls_(std::move(walls)),
        p_(p),
        law_(std::move(law)),
        held_(std::move(held)),
        inflow_(std::move(inflow)),
        initial_(std::move(initial)),
        wall_flux_(std::move(wall_flux)),
        wall_pressure_(std::move(wall_pressure)),
        seepage_faces_(std::move(seepage_faces)) {}

  std::string name() const override { return "richards"; }

  void declare_fields(ParticleSet<D>& soil, std::vector<ParticleSet<D>*> walls) const {
    for (const auto& f :
         {kPressureHead, kWaterContent, kWaterContentRate, kSaturation, kTotalHead,
          kMeanPorePressure, std::string("pore_pressure"), std::string("hydraulic_conductivity")})
      soil.add_scalar(f);
    if (ponding())
      for (const auto& f : {kPonded, kRunoff, kRunoffRate}) soil.add_scalar(f);
    if (!p_.rigid_soil) soil.add_scalar(kCarriedWaterDensity);
    for (auto* w : walls) {
      w->add_scalar(kTotalHead);
      w->add_scalar("hydraulic_conductivity");
      if (!p_.rigid_soil) w->add_scalar(kMeanPorePressure);
    }
  }

  // The initial pressure head, from the case's profile against height.
  void start(World<D>& w) override {
    auto& L = w.layers[soil_];
    auto& psi = L.scalar(kPressureHead);
    auto& theta = L.scalar(kWaterContent);
    for (std::size_t i = 0; i < L.size(); ++i) {
      psi[i] = initial_.at(height(w, L.x[i]));
      theta[i] = water_content(psi[i]);
    }
    hold(w);
    derived(w);
    if (!p_.rigid_soil) initial_stress(w);
  }

  std::vector<Stage<D>> stages(const World<D>& w) override {
    const std::string soil = w.layers[soil_].name();
    std::vector<Stage<D>> out;
    for (std::size_t wl : walls_) {
      const std::string wall = w.layers[wl].name();
      Stage<D> st{"wall total head from the soil (impermeable)",
                  wall,
                  {},
                  {},
                  fields_of(wall, {"x", "normal"}),
                  fields_of(wall, {kTotalHead, "hydraulic_conductivity"}),
                  [this, wl](World<D>& world) { wall_heads(world, wl); }};
      st.from(soil, {"x", kTotalHead, "hydraulic_conductivity", kPressureHead});
      out.push_back(std::move(st));
    }
    if (walls_.size() > 1) {
      // After every wall's own images: a wall particle whose image lies in another wall (a
      // corner, or a strip narrower than the kernel) takes that wall particle's values, the
      // image of an image.
      Stage<D> st{"wall total head at corners (an image in another wall)", soil, {}, {}, {}, {},
                  [this](World<D>& world) { corner_heads(world); }};
      for (std::size_t wl : walls_) {
        const std::string wall = w.layers[wl].name();
        st.from(wall, {"x", kTotalHead, "hydraulic_conductivity"});
        for (const auto& f : fields_of(wall, {kTotalHead, "hydraulic_conductivity"}))
          st.writes.push_back(f);
      }
      out.push_back(std::move(st));
    }
    if (!p_.rigid_soil) {
      // The soil's total stress takes p_bar off its stress (SolidLayer::set_pore_pressure_field),
      // its walls' p_bar from here; the water in its pores weighs on it.
      for (std::size_t wl : walls_) {
        const std::string wall = w.layers[wl].name();
        Stage<D> st{"wall mean pore pressure (Bishop)",
                    wall,
                    {},
                    {},
                    fields_of(wall, {"x", "normal", kTotalHead, "hydraulic_conductivity"}),
                    fields_of(wall, {kMeanPorePressure}),
                    [this, wl](World<D>& world) { wall_pore_pressure(world, wl); }};
        st.from(soil, {"x", kMeanPorePressure});
        out.push_back(std::move(st));
      }
      out.push_back({"soil: the pore water's weight (Richards)",
                     soil,
                     {},
                     {},
                     fields_of(soil, {"rho", kWaterContent}),
                     fields_of(soil, {"a"}),
                     [this](World<D>& world) { water_weight(world); }});
    }
    Stage<D> rate{"soil water content rate (Richards)",
                  soil,
                  {},
                  {},
                  fields_of(soil, {"x", kTotalHead, "hydraulic_conductivity"}),
                  fields_of(soil, {kWaterContentRate}),
                  [this](World<D>& world) { rates(world); }};
    rate.from(soil, {"x", "m", "rho", kTotalHead, "hydraulic_conductivity"});
    for (std::size_t wl : walls_)
      rate.from(w.layers[wl].name(), {"x", "m", "rho", kTotalHead, "hydraulic_conductivity"});
    out.push_back(std::move(rate));
    return out;
  }

  std::vector<TimeLevel> time_levels(const World<D>&) const override {
    std::vector<TimeLevel> out{{soil_, kWaterContent, kWaterContentRate, Advance::forward}};
    if (ponding()) out.push_back({soil_, kRunoff, kRunoffRate, Advance::forward});
    return out;
  }

  // The pressure head, saturation, conductivity and total head of the new water content.
  void after_advance(World<D>& w) override {
    auto& L = w.layers[soil_];
    auto& psi = L.scalar(kPressureHead);
    const auto& theta = L.scalar(kWaterContent);
    const long n = static_cast<long>(L.owned());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) psi[i] = pressure_head(theta[i]);
    hold(w);
    if (ponding()) pond(w);
    derived(w);
  }

  // Explicit diffusion: h^2 C / (2 K) at each free particle.
  double max_dt(const World<D>& w) const override {
    const auto& L = w.layers[soil_];
    const auto& psi = L.scalar(kPressureHead);
    const auto& k = L.scalar("hydraulic_conductivity");
    const double h = kernel_h(w.kernel);
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < L.owned(); ++i) {
      // Saturated without storage, a particle is held at zero pressure head (it stores what
      // comes in beyond its pores and gives it back): it sets no step.
      if (held(L.x[i]) || (psi[i] >= 0.0 && p_.specific_storage <= 0.0)) continue;
      const double c = capacity(psi[i]);
      if (k[i] > 0.0) dt = std::min(dt, 0.5 * h * h * c / k[i]);
    }
    return dt;
  }

 private:
  // The elevation head z against gravity: none without gravity.
  static double elevation(const World<D>& w, const Vec<D>& x) {
    const double g = w.gravity.norm();
    return g > 0.0 ? -w.gravity.dot(x) / g : 0.0;
  }
  // The height of an initial profile: the elevation, or the last axis without gravity. Along a
  // periodic axis the elevation does not count: on an infinite slope (a periodic strip under
  // tilted gravity) a profile runs normal to the slope, the same in every column.
  static double height(const World<D>& w, const Vec<D>& x) {
    const double g = w.gravity.norm();
    if (!(g > 0.0)) return x[D - 1];
    if (!w.periodic.any()) return elevation(w, x);
    double h = 0.0;
    for (int d = 0; d < D; ++d)
      if (!w.periodic.axis[d]) h -= w.gravity[d] * x[d];
    return h / g;
  }
  // Saturated above the air-entry head -h_e (0 but for a law with an air entry), where the
  // storage S_s sets the pressure head: theta = n + S_s (psi + h_e). Below it theta = n S, plus
  // S_s S_e (psi + h_e) where the storage acts on the water-filled pores too (unsaturated_storage:
  // a compressible soil or water, as in the generalised Richards equation).
  double water_content(double psi) const {
    const double entry = law_->air_entry_head();
    if (psi > -entry) return p_.porosity + p_.specific_storage * (psi + entry);
    const double of_law = p_.porosity * law_->saturation(-psi);
    if (!p_.unsaturated_storage) return of_law;
    return of_law + p_.specific_storage * law_->effective_saturation(-psi) * (psi + entry);
  }
  double pressure_head(double theta) const {
    const double entry = law_->air_entry_head();
    if (theta >= p_.porosity)
      return p_.specific_storage > 0.0 ? (theta - p_.porosity) / p_.specific_storage - entry : 0.0;
    const double sr = law_->residual_saturation();
    const double se = (theta / p_.porosity - sr) / (1.0 - sr);
    const double without = -law_->suction_head(se);
    if (!p_.unsaturated_storage) return without;
    // The storage only lowers the water content below n S: the head lies between the law's
    // own for theta and the air entry. Newton's steps, kept inside that bracket by bisection.
    double lo = without, hi = -entry, psi = without;
    for (int it = 0; it < 60; ++it) {
      const double r = water_content(psi) - theta;
      if (std::abs(r) <= 1e-14 * p_.porosity) break;
      (r < 0.0 ? lo : hi) = psi;
      const double c = capacity(psi);
      const double next = c > 0.0 ? psi - r / c : 0.5 * (lo + hi);
      psi = next > lo && next < hi ? next : 0.5 * (lo + hi);
    }
    return psi;
  }
  // C = d theta / d psi. Without unsaturated_storage, S_s still bounds it from below where
  // unsaturated (the water content itself has no storage there): the explicit step stays finite
  // where a law's C falls to zero at saturation, at the price of noise there (docs/VALIDATION.md,
  // the Liakopoulos column).
  double capacity(double psi) const {
    const double entry = law_->air_entry_head();
    if (psi > -entry) return p_.specific_storage;
    const double slope = law_->saturation_slope(-psi);
    const double of_law = p_.porosity * (1.0 - law_->residual_saturation()) * slope;
    if (!p_.unsaturated_storage) return of_law + p_.specific_storage;
    const double se = law_->effective_saturation(-psi);
    return of_law + p_.specific_storage * (se + (psi + entry) * slope);
  }
  double conductivity_at(double suction_head) const {
    return p_.saturated_conductivity *
           law_->relative_permeability(law_->effective_saturation(suction_head));
  }
  bool ponding() const {
    return std::any_of(inflow_.begin(), inflow_.end(), [](const auto& z) { return z.ponds; });
  }
  bool in_rain(const Vec<D>& x) const {
    for (const auto& z : inflow_)
      if (z.ponds && z.contains(x)) return true;
    return false;
  }
  // A rain particle that saturates ponds: held at zero pressure head, the water beyond it run
  // off; a ponded one whose water fell (the soil drew more than the rain) no longer ponds.
  void pond(World<D>& w) {
    auto& L = w.layers[soil_];
    auto& psi = L.scalar(kPressureHead);
    auto& theta = L.scalar(kWaterContent);
    auto& ponded = L.scalar(kPonded);
    auto& runoff = L.scalar(kRunoff);
    const double full = water_content(0.0);
    for (std::size_t i = 0; i < L.owned(); ++i) {
      if (!in_rain(L.x[i]) || held(L.x[i])) continue;
      if (ponded[i] > 0.0 && theta[i] < full) {
        ponded[i] = 0.0;
      } else if (ponded[i] > 0.0 || psi[i] >= 0.0) {
        ponded[i] = 1.0;
        runoff[i] += theta[i] - full;
        theta[i] = full;
        psi[i] = 0.0;
      }
    }
  }
  bool held(const Vec<D>& x) const {
    for (const auto& z : held_)
      if (z.contains(x)) return true;
    return false;
  }

  void hold(World<D>& w) {
    auto& L = w.layers[soil_];
    auto& psi = L.scalar(kPressureHead);
    auto& theta = L.scalar(kWaterContent);
    for (std::size_t i = 0; i < L.owned(); ++i)
      for (const auto& z : held_)
        if (z.contains(L.x[i])) {
          psi[i] = z.pressure_head ? z.pressure_head->at(height(w, L.x[i]))
                                   : z.total_head - elevation(w, L.x[i]);
          theta[i] = water_content(psi[i]);
          break;
        }
  }

  void derived(World<D>& w) {
    auto& L = w.layers[soil_];
    const auto& psi = L.scalar(kPressureHead);
    auto& s = L.scalar(kSaturation);
    auto& head = L.scalar(kTotalHead);
    auto& pore = L.scalar("pore_pressure");
    auto& mean_pore = L.scalar(kMeanPorePressure);
    auto& k = L.scalar("hydraulic_conductivity");
    for (std::size_t i = 0; i < L.size(); ++i) {
      const double suction = -psi[i];
      s[i] = law_->saturation(suction);
      k[i] = conductivity_at(suction);
      head[i] = psi[i] + elevation(w, L.x[i]);
      pore[i] = p_.unit_weight * psi[i];
      mean_pore[i] = mean_pore_pressure(psi[i]);
    }
    if (p_.rigid_soil) return;
    const auto& theta = L.scalar(kWaterContent);
    auto& carried = L.scalar(kCarriedWaterDensity);
    for (std::size_t i = 0; i < L.size(); ++i) carried[i] = p_.water_density * theta[i];
  }

  // A wall particle's head and conductivity: those of the soil particle at its mirror image in
  // the wall's face (the soil and the wall on one lattice, the face half a spacing past the
  // wall's last row), so that a pair and its image pass the same water and none crosses the
  // face; a head held on the face takes the odd image, 2 H_face - H; a flux q across it adds
  // the gradient -q / K. A wall particle whose image is no soil particle (past the soil's edge)
  // takes no part. (A fitted value is not enough: its O(h^2) error is O(1) in the Laplacian,
  // 20 % beside the wall in the first try.)
  void wall_heads(World<D>& w, std::size_t wall) {
    auto& W = w.layers[wall];
    const auto& S = w.layers[soil_];
    auto& behind = behind_[wall];
    if (behind.size() != W.size()) behind = face_distances(W, w.dx);
    auto& head = W.scalar(kTotalHead);
    auto& conductivity = W.scalar("hydraulic_conductivity");
    const auto& normal = W.vector("normal");
    const auto& soil_head = S.scalar(kTotalHead);
    const auto& soil_k = S.scalar("hydraulic_conductivity");
    const double flux = wall_flux_.count(wall) ? wall_flux_.at(wall).at(w.t) : 0.0;
    const double face_pressure = wall_pressure_.count(wall) ? wall_pressure_.at(wall).at(w.t) : NAN;
    // A seepage face is a face held at zero pressure head where it seeps, shut elsewhere.
    const double* soil_psi = seepage_faces_.count(wall) ? S.scalar(kPressureHead).data() : nullptr;
    // A held face passes water at the conductivity of its own pressure head (a pair takes the
    // mean of the soil's and the face's, as a finite-difference cell beside a held boundary): a
    // pond on dry soil enters at once, not at the pace of the dry soil's conductivity.
    const double face_conductivity = soil_psi                    ? conductivity_at(0.0)
                                     : std::isnan(face_pressure) ? NAN
                                                                 : conductivity_at(-face_pressure);
    const double tolerance = 0.25 * w.dx * 0.25 * w.dx, off_lattice = 0.75 * w.dx * 0.75 * w.dx;
    const double reach = p_.rigid_soil ? tolerance : off_lattice;  // squared, to a soil particle
    const long n = static_cast<long>(W.size());
    long misplaced = 0;  // images between lattice points: the wall is off the soil's lattice
#pragma omp parallel for schedule(static) reduction(+ : misplaced)
    for (long ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const Vec<D> image = W.x[i] + 2.0 * behind[i] * normal[i];
      auto [found, nearest] = nearest_particle(w, soil_, image, [](std::uint32_t) { return true; });
      if (nearest > reach) {
        if (p_.rigid_soil && nearest < off_lattice) ++misplaced;
        found = S.size();
      }
      if (found == S.size()) {
        head[i] = 0.0;
        conductivity[i] = -1.0;  // takes no part (a number: checkpoints compare bit for bit)
        continue;
      }
      conductivity[i] = soil_k[found];
      head[i] = soil_head[found];
      const Vec<D> face = W.x[i] + behind[i] * normal[i];
      const double held_psi = !soil_psi                                    ? face_pressure
                              : seeps(w, soil_psi, face, normal[i], reach) ? 0.0
                                                                           : NAN;
      if (!std::isnan(held_psi)) {
        head[i] = 2.0 * (held_psi + elevation(w, face)) - head[i];
        conductivity[i] = face_conductivity;
      } else if (flux != 0.0 && conductivity[i] > 0.0)
        head[i] += 2.0 * behind[i] * flux / conductivity[i];
    }
    if (misplaced > 0)
      throw std::invalid_argument(
          "richards: wall '" + W.name() + "' is not on the lattice of soil layer '" + S.name() +
          "' (" + std::to_string(misplaced) +
          " of its particles mirror to between soil particles): place its block whole spacings "
          "from the soil's, its face where the soil ends");
  }
  // A seepage face lets water out where the soil's row on it is saturated (held at zero pressure
  // head there, the odd image) and none in: where that row is unsaturated the face is shut.
  bool seeps(const World<D>& w, const double* psi, const Vec<D>& face, const Vec<D>& normal,
             double reach) const {
    const auto [beside, r2] =
        nearest_particle(w, soil_, face + 0.5 * w.dx * normal, [](std::uint32_t) { return true; });
    return beside < w.layers[soil_].size() && r2 <= reach && psi[beside] >= 0.0;
  }
  // The particle of a layer nearest to a point among those `accept` takes, and its squared
  // distance (the layer's size and infinity where none is within the neighbour search's reach).
  template <class Accept>
  static std::pair<std::size_t, double> nearest_particle(const World<D>& w, std::size_t layer,
                                                         const Vec<D>& x, Accept accept) {
    const auto& L = w.layers[layer];
    std::pair<std::size_t, double> best{L.size(), std::numeric_limits<double>::infinity()};
    w.neighbours.visit(x, layer, L.x, [&](std::uint32_t j, const Vec<D>&, double r2) {
      if (r2 < best.second && accept(j)) best = {j, r2};
    });
    return best;
  }
  // A wall particle with no soil at its image, where the image lies in another wall: the values
  // of the wall particle there (itself an image of the soil, or of the soil through a held
  // face). Up to D passes, for the edges and corners of a box.
  void corner_heads(World<D>& w) {
    const double tolerance = 0.25 * w.dx * 0.25 * w.dx;
    for (int pass = 0; pass < D; ++pass) {
      bool changed = false;
      for (std::size_t wl : walls_) {
        auto& W = w.layers[wl];
        const auto& behind = behind_[wl];
        const auto& normal = W.vector("normal");
        auto& head = W.scalar(kTotalHead);
        auto& conductivity = W.scalar("hydraulic_conductivity");
        for (std::size_t i = 0; i < W.size(); ++i) {
          if (conductivity[i] >= 0.0 || behind[i] <= 0.0) continue;
          const Vec<D> image = W.x[i] + 2.0 * behind[i] * normal[i];
          for (std::size_t other : walls_) {
            if (other == wl) continue;
            const auto& O = w.layers[other];
            const auto& other_k = O.scalar("hydraulic_conductivity");
            const auto [found, nearest] = nearest_particle(
                w, other, image, [&](std::uint32_t j) { return other_k[j] >= 0.0; });
            if (nearest > tolerance) continue;
            head[i] = O.scalar(kTotalHead)[found];
            conductivity[i] = other_k[found];
            changed = true;
            break;
          }
        }
      }
      if (!changed) break;
    }
  }
  // Each wall particle's distance behind its face: half a spacing past the particles furthest
  // along the normal, where the wall's particles share one normal (a block); else none.
  static std::vector<double> face_distances(const ParticleSet<D>& W, double dx) {
    const auto& n = W.vector("normal");
    std::vector<double> out(W.size(), 0.0);
    if (W.size() == 0) return out;
    for (const auto& v : n)
      if ((v - n[0]).norm() > 1e-9) return out;
    double face = -std::numeric_limits<double>::infinity();
    for (const auto& x : W.x) face = std::max(face, n[0].dot(x));
    face += 0.5 * dx;
    for (std::size_t i = 0; i < W.size(); ++i) out[i] = face - n[0].dot(W.x[i]);
    return out;
  }

  // Bishop's mean pore pressure chi p_w + (1 - chi) p_a with the air at p_a = 0; chi = 1 where
  // saturated.
  double mean_pore_pressure(double psi) const {
    if (psi >= 0.0) return p_.unit_weight * psi;
    const double se = law_->effective_saturation(-psi);
    return law_->bishop_chi(se) * p_.unit_weight * psi;
  }

  // A wall particle's p_bar: that of its own pressure head, its total head less its elevation
  // (the hydrostatic pressure continues into a base), or where it has no soil image (a wall
  // above the ground) the Shepard mean of the soil's beside it, as the stress wall takes the
  // soil's stress: the two then make no total stress there.
  void wall_pore_pressure(World<D>& w, std::size_t wall) {
    auto& W = w.layers[wall];
    const auto& L = w.layers[soil_];
    const auto& head = W.scalar(kTotalHead);
    const auto& k = W.scalar("hydraulic_conductivity");
    const auto& normal = W.vector("normal");
    const auto& soil_pore = L.scalar(kMeanPorePressure);
    auto& pore = W.scalar(kMeanPorePressure);
    const long n = static_cast<long>(W.size());
#pragma omp parallel for schedule(static)
    for (long ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (k[i] >= 0.0) {
        pore[i] = mean_pore_pressure(head[i] - elevation(w, W.x[i]));
        continue;
      }
      double sum = 0.0, weight = 0.0;
      w.neighbours.visit(W.x[i], soil_, L.x, [&](std::uint32_t j, const Vec<D>& xij, double r2) {
        if (normal[i].dot(xij) > 0.0) return;  // the soil behind a thin wall is not ours
        const double wk = kernel_w<D>(w.kernel, std::sqrt(r2));
        sum += wk * soil_pore[j];
        weight += wk;
      });
      pore[i] = weight > 0.0 ? sum / weight : 0.0;
    }
  }

  // The weight of the water in a soil particle's pores, theta rho_w g per unit volume, on its
  // dry mass (the soil's inertia stays its dry mass).
  void water_weight(World<D>& w) {
    auto& L = w.layers[soil_];
    const auto& theta = L.scalar(kWaterContent);
    const Vec<D> weight = p_.water_density * w.gravity;
    for (std::size_t i = 0; i < L.owned(); ++i) L.a[i] += theta[i] * weight / L.rho[i];
  }

  struct Rates {
    using Acc = double;
    const std::vector<double>& head;
    const std::vector<double>& conductivity;
    std::vector<double>& rate;
    const std::vector<double>& source;
    double eta2;
    // Where a pair meets across a periodic seam, its elevations differ by the period's rise:
    // the head difference takes the pair's own rise, up . x_ij, instead.
    const std::vector<Vec<D>>& x;
    Vec<D> up;
    bool seams;
    double head_difference(double hi, double hj, std::size_t i, const Vec<D>& xj,
                           const Pair<D>& pr) const {
      return seams ? hi - hj + up.dot(pr.xij - (x[i] - xj)) : hi - hj;
    }
    Acc initialize(std::size_t) const { return 0.0; }
    void update(std::size_t i, const Acc& acc) const { rate[i] = acc + source[i]; }
  };
  struct SoilPairs {
    const Rates* r;
    void interact(double& acc, std::size_t i, const Source<D>& s, std::uint32_t j,
                  const Pair<D>& pr) const {
      const ParticleSet<D>& o = *s.set;
      acc += o.m[j] / o.rho[j] * (r->conductivity[i] + r->conductivity[j]) *
             r->head_difference(r->head[i], r->head[j], i, o.x[j], pr) * pr.xij.dot(pr.grad_w) /
             (pr.r * pr.r + r->eta2);
    }
  };
  struct WallPairs {
    const Rates* r;
    const std::vector<double>* wall_head;
    const std::vector<double>* wall_conductivity;
    void interact(double& acc, std::size_t i, const Source<D>& s, std::uint32_t j,
                  const Pair<D>& pr) const {
      const ParticleSet<D>& o = *s.set;
      const double kj = (*wall_conductivity)[j];
      if (kj < 0.0) return;  // no soil particle at its image
      acc += o.m[j] / o.rho[j] * (r->conductivity[i] + kj) *
             r->head_difference(r->head[i], (*wall_head)[j], i, o.x[j], pr) *
             pr.xij.dot(pr.grad_w) / (pr.r * pr.r + r->eta2);
    }
  };

  void rates(World<D>& w) {
    auto& L = w.layers[soil_];
    source_.assign(L.owned(), 0.0);
    // Inflow: the zone's flux times the area its free particles cover seen from above (one
    // spacing square per column of particles), shared by their volume.
    const int up = vertical_axis(w);
    for (const auto& z : inflow_) {
      double volume = 0.0;
      columns_.clear();
      const Vec<D>* origin = nullptr;  // columns counted from a particle of the zone
      for (std::size_t i = 0; i < L.owned(); ++i) {
        if (!z.contains(L.x[i]) || held(L.x[i])) continue;
        volume += L.m[i] / L.rho[i];
        if (!origin) origin = &L.x[i];
        columns_.push_back(column_of(L.x[i], *origin, w.dx, up));
      }
      if (volume <= 0.0) continue;
      std::sort(columns_.begin(), columns_.end());
      const auto distinct = std::unique(columns_.begin(), columns_.end()) - columns_.begin();
      const double area = static_cast<double>(distinct) * std::pow(w.dx, D - 1);
      const double per_volume = z.flux.at(w.t) * area / volume;
      for (std::size_t i = 0; i < L.owned(); ++i)
        if (z.contains(L.x[i]) && !held(L.x[i])) source_[i] += per_volume;
    }
    auto& rate = L.scalar(kWaterContentRate);
    const double h = kernel_h(w.kernel);
    const double g = w.gravity.norm();
    const Rates dest{L.scalar(kTotalHead),
                     L.scalar("hydraulic_conductivity"),
                     rate,
                     source_,
                     0.01 * h * h,
                     L.x,
                     g > 0.0 ? Vec<D>(-w.gravity / g) : Vec<D>::Zero(),
                     w.periodic.any() && g > 0.0};
    SourcesOf<D, SoilPairs> soil{{{soil_, &L}, {&dest}}};
    SourcesOf<D, WallPairs> walls;
    for (std::size_t wl : walls_)
      walls.push_back({{wl, &w.layers[wl]},
                       {&dest, &w.layers[wl].scalar(kTotalHead),
                        &w.layers[wl].scalar("hydraulic_conductivity")}});
    gather<D>(w.neighbours, soil_, L, w.kernel, dest, soil, walls);
    for (std::size_t i = 0; i < L.owned(); ++i)
      if (held(L.x[i])) rate[i] = 0.0;
    if (!ponding()) return;
    // A pond keeps its particle full: what the rain brings beyond the soil's take runs off.
    const auto& ponded = L.scalar(kPonded);
    auto& runoff = L.scalar(kRunoffRate);
    for (std::size_t i = 0; i < L.owned(); ++i) {
      runoff[i] = 0.0;
      if (ponded[i] > 0.0 && rate[i] > 0.0) runoff[i] = rate[i], rate[i] = 0.0;
    }
  }

  // A deforming soil's start: its total stress stays what it was placed with, so its effective
  // stress takes p_bar I (Bishop); and where it started geostatic from its dry weight, the
  // water in its pores adds its own column's weight, sigma_zz by -w g_n, the horizontal stresses
  // K0 times that and the shear w g_x (w the water mass per area above the particle, summed
  // down its column of the lattice).
  void initial_stress(World<D>& w) {
    auto& L = w.layers[soil_];
    auto& stress = L.tensor("stress");
    const auto& mean_pore = L.scalar(kMeanPorePressure);
    for (std::size_t i = 0; i < L.owned(); ++i) stress[i] += mean_pore[i] * Mat3::Identity();
    if (!std::isfinite(p_.initial_k0) || L.owned() == 0) return;
    const auto& theta = L.scalar(kWaterContent);
    std::vector<std::pair<std::array<long, 2>, std::size_t>> column(L.owned());
    for (std::size_t i = 0; i < L.owned(); ++i)
      column[i] = {column_of(L.x[i], L.x[0], w.dx, D - 1), i};
    // By column, each from its top down.
    std::sort(column.begin(), column.end(), [&](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : L.x[a.second][D - 1] > L.x[b.second][D - 1];
    });
    const double g_normal = -w.gravity[D - 1];
    double above = 0.0;  // water mass per area above the particle
    for (std::size_t k = 0; k < column.size(); ++k) {
      if (k == 0 || column[k].first != column[k - 1].first) above = 0.0;
      const std::size_t i = column[k].second;
      const double half = 0.5 * p_.water_density * theta[i] * w.dx;
      above += half;
      Mat3 add = Mat3::Identity() * (-p_.initial_k0 * above * g_normal);
      add(D - 1, D - 1) = -above * g_normal;
      for (int d = 0; d < D - 1; ++d)
        if (w.gravity[d] != 0.0) add(d, D - 1) = add(D - 1, d) = above * w.gravity[d];
      stress[i] += add;
      above += half;
    }
  }

  // The lattice column of a point, counted in spacings from `origin` along the axes but `up`.
  static std::array<long, 2> column_of(const Vec<D>& x, const Vec<D>& origin, double dx, int up) {
    std::array<long, 2> cell{0, 0};
    for (int d = 0, k = 0; d < D; ++d)
      if (d != up) cell[static_cast<std::size_t>(k++)] = std::lround((x[d] - origin[d]) / dx);
    return cell;
  }

  // The axis nearest to gravity (the last where there is none): the vertical of an inflow zone.
  static int vertical_axis(const World<D>& w) {
    int up = D - 1;
    double best = 0.0;
    for (int d = 0; d < D; ++d)
      if (std::fabs(w.gravity[d]) > best) best = std::fabs(w.gravity[d]), up = d;
    return up;
  }

  std::size_t soil_;
  std::vector<std::size_t> walls_;
  RichardsParameters p_;
  std::unique_ptr<RetentionLaw> law_;
  std::vector<HeadZone<D>> held_;
  std::vector<InflowZone<D>> inflow_;
  PiecewiseLinear initial_;
  std::vector<double> source_;                            // scratch: the inflow per particle
  std::vector<std::array<long, 2>> columns_;              // scratch: an inflow zone's columns
  std::map<std::size_t, std::vector<double>> behind_;     // per wall layer: face distances
  std::map<std::size_t, PiecewiseLinear> wall_flux_;      // walls water enters through
  std::map<std::size_t, PiecewiseLinear> wall_pressure_;  // drained faces: psi held
  std::set<std::size_t> seepage_faces_;  // drained where the soil beside is saturated, else shut
};

}  // namespace geosph
