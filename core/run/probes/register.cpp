#include "core/run/probes/energy.hpp"
#include "core/run/probes/probes.hpp"
#include "core/run/probes/runout.hpp"
#include "core/run/probes/stress_free.hpp"
#include "core/run/probes/wetting_front.hpp"

namespace geosph {

namespace {
template <int D>
std::size_t probe_layer(const Config& c, const World<D>& w) {
  const std::string name = c.string("layer");
  if (!w.has_layer(name)) {
    std::vector<std::string> names;
    for (const auto& l : w.layers) names.push_back(l.name());
    c.fail("layer", "no layer named '" + name + "'" + did_you_mean(name, names));
  }
  return w.layer_index(name);
}

// An optional box min..max (the whole space when absent); with_optional_box appends its keys.
template <int D>
std::pair<Vec<D>, Vec<D>> optional_box(const Config& c) {
  const double inf = std::numeric_limits<double>::infinity();
  return {c.vec<D>("min", Vec<D>::Constant(-inf)), c.vec<D>("max", Vec<D>::Constant(inf))};
}

// A required box min..max, above min on every axis (darcy_flux, head).
template <int D>
std::pair<Vec<D>, Vec<D>> required_box(const Config& c) {
  const Vec<D> lo = c.vec<D>("min"), hi = c.vec<D>("max");
  for (int d = 0; d < D; ++d)
    if (!(hi[d] > lo[d])) c.fail("max", "must be above min on every axis");
  return {lo, hi};
}

inline std::vector<ParamSpec> with_optional_box(std::vector<ParamSpec> params) {
  params.push_back(ParamSpec::vector("min", "m", "D", "only the particles inside the box min..max",
                                     "the whole layer"));
  params.push_back(ParamSpec::vector("max", "m", "D", "the box's other corner", "the whole layer"));
  return params;
}

// A named scalar field of a layer, and an optional box (field_maximum, field_mean).
template <int D>
struct FieldInBox {
  std::size_t layer;
  std::string field;
  Vec<D> lo, hi;
};

template <int D>
FieldInBox<D> field_in_box(const Config& c, const World<D>& w) {
  const auto layer = probe_layer(c, w);
  const std::string field = c.string("field");
  const auto& L = w.layers[layer];
  if (!L.has_scalar(field)) {
    std::vector<std::string> names;
    for (const auto& [n, f] : L.scalars()) names.push_back(n);
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    c.fail("field", "layer '" + c.string("layer") + "' has no scalar field '" + field + "'" +
                        did_you_mean(field, names) + "; fields: " + list);
  }
  const auto [lo, hi] = optional_box<D>(c);
  return {layer, field, lo, hi};
}

inline std::vector<ParamSpec> field_in_box_params(const std::string& example) {
  return with_optional_box(
      {ParamSpec::word("field", "a named scalar field of the layer (" + example + ", ...)")});
}
}  // namespace

template <int D>
void register_probes(ProbeRegistry<D>& r) {
  using Ptr = std::unique_ptr<Probe<D>>;
  r.add(
      "surface_height",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        const auto at = c.numbers("at", D - 1);
        Vec<D - 1> pos;
        for (int d = 0; d < D - 1; ++d) pos[d] = at[static_cast<std::size_t>(d)];
        const double band = c.number("band", 0.0, Range::non_negative());
        return std::make_unique<SurfaceHeightProbe<D>>(c.string("name"), layer, pos, band, w.dx);
      },
      {ParamSpec::vector("at", "m", "D-1", "horizontal position"),
       {"band", "m", 0.0, 0.0, 1e300, "width across which the level is averaged (0: the line)"}},
      "free-surface height of a layer above a horizontal position: where the kernel sum of its "
      "volume falls to half the bulk's");
  r.add(
      "furthest_particle",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        const std::string axis = c.choice(
            "axis", "x",
            D == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"});
        const double origin = c.number("origin", 0.0);
        return std::make_unique<FrontProbe<D>>(c.string("name"), layer, axis[0] - 'x', origin,
                                               w.dx);
      },
      {ParamSpec::choice(
           "axis",
           D == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"},
           "x", "the axis of the front"),
       {"origin", "m", 0.0, -1e300, 1e300, "front measured from here"}},
      "the single furthest particle of a layer along an axis, plus half a spacing (a water "
      "front; for a deposit's run-out see mass_front and deposit_front)");
  // The horizontal axes a run-out runs along.
  const std::vector<std::string> horizontal =
      D == 2 ? std::vector<std::string>{"x"} : std::vector<std::string>{"x", "y"};
  // The keys every deposit probe reads (its layer, a horizontal axis and the origin along it),
  // and the mass fraction that sets a deposit's front.
  struct DepositAxis {
    std::size_t layer;
    int axis;
    double origin;
  };
  auto deposit_axis = [horizontal](const Config& c, const World<D>& w) {
    const auto layer = probe_layer(c, w);
    const int axis = c.choice("axis", "x", horizontal)[0] - 'x';
    return DepositAxis{layer, axis, c.number("origin", 0.0)};
  };
  auto front_fraction = [](const Config& c) {
    return c.number("fraction", 0.99, Range::half_open(0.0, 1.0));
  };
  auto deposit_params = [horizontal](std::vector<ParamSpec> more) {
    std::vector<ParamSpec> params{
        ParamSpec::choice("axis", horizontal, "x", "the axis of the deposit"),
        {"origin", "m", 0.0, -1e300, 1e300, "measured from here (the back wall)"}};
    params.insert(params.end(), more.begin(), more.end());
    return params;
  };
  const ParamSpec fraction_spec{
      "fraction", "-", 0.99, 0.0, 1.0, "of the layer's mass behind the deposit's front", true};
  r.add(
      "mass_front",
      [deposit_axis, front_fraction](const Config& c, const World<D>& w) -> Ptr {
        const DepositAxis d = deposit_axis(c, w);
        return std::make_unique<MassFrontProbe<D>>(c.string("name"), d.layer, d.axis, d.origin,
                                                   front_fraction(c), w.dx);
      },
      deposit_params({fraction_spec}),
      "run-out of a deposit: where the rearmost fraction (99 %) of the layer's mass ends");
  r.add(
      "deposit_front",
      [deposit_axis](const Config& c, const World<D>& w) -> Ptr {
        const DepositAxis d = deposit_axis(c, w);
        const int min_particles = c.integer("min_particles", 3, Range::closed(1, 1000));
        return std::make_unique<DepositFrontProbe<D>>(c.string("name"), d.layer, d.axis, d.origin,
                                                      min_particles, w.dx);
      },
      deposit_params(
          {{"min_particles", "-", 3, 1, 1000, "thickness, in particles, that still counts"}}),
      "run-out of a deposit: the end of its unbroken part at least 3 particles thick (columns "
      "one spacing wide)");
  r.add(
      "surface_slope",
      [deposit_axis, front_fraction](const Config& c, const World<D>& w) -> Ptr {
        const DepositAxis d = deposit_axis(c, w);
        const double fraction = front_fraction(c);
        const double across = D == 3 ? c.number("across", 0.0) : 0.0;
        return std::make_unique<SurfaceSlopeProbe<D>>(c.string("name"), d.layer, d.axis, d.origin,
                                                      fraction, across, w.dx);
      },
      deposit_params({fraction_spec,
                      {"across", "m", 0.0, -1e300, 1e300,
                       "3D: the lines' place on the other horizontal axis"}}),
      "angle (deg) of a deposit's free surface over the middle third of its extent (from origin "
      "to the mass front), positive where it falls away from the origin");
  r.add(
      "pressure",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        return std::make_unique<PressureProbe<D>>(c.string("name"), layer, c.vec<D>("at"));
      },
      {ParamSpec::vector("at", "m", "D", "point")}, "Shepard-interpolated pressure at a point");
  r.add(
      "kernel_sum",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        return std::make_unique<KernelSumProbe<D>>(c.string("name"), layer, c.vec<D>("at"));
      },
      {ParamSpec::vector("at", "m", "D", "point")},
      "kernel sum of the layer's particle volumes at a point (1 where they tile the space)");
  r.add(
      "hydrostatic_error",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        const double surface = c.number("surface");
        const double rho = c.number("density", 1000.0, Range::positive());
        return std::make_unique<HydrostaticErrorProbe<D>>(c.string("name"), layer, surface, rho);
      },
      {{"surface", "m", NAN, -1e300, 1e300, "free-surface height H"},
       {"density", "kg/m^3", 1000.0, 0.0, 1e300, "reference density"}},
      "normalised L2 error of particle pressures against rho g (H - z)");
  r.add(
      "volume",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        return std::make_unique<VolumeProbe<D>>(c.string("name"), layer);
      },
      {}, "volume of a layer, sum of m / rho");
  r.add(
      "density_variation",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        const double rho = c.number("density", 1000.0, Range::positive());
        return std::make_unique<DensityVariationProbe<D>>(c.string("name"), layer, rho);
      },
      {{"density", "kg/m^3", 1000.0, 0.0, 1e300, "reference density"}},
      "largest |rho / rho0 - 1| over a layer");
  r.add(
      "outside_count",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        const double margin = c.number("margin_spacings", 0.0, Range::non_negative()) * w.dx;
        const Vec<D> lo = c.vec<D>("min") - Vec<D>::Constant(margin),
                     hi = c.vec<D>("max") + Vec<D>::Constant(margin);
        return std::make_unique<OutsideCountProbe<D>>(c.string("name"), layer, lo, hi);
      },
      {ParamSpec::vector("min", "m", "D", "box corner"),
       ParamSpec::vector("max", "m", "D", "box corner"),
       {"margin_spacings", "dx", 0.0, 0.0, 1e300,
        "the box grows by this many spacings (0.5: the first wall row)"}},
      "number of particles of a layer outside a box: leaks through walls");
  r.add(
      "displacement",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        const auto& L = w.layers[layer];
        if (!L.has_vector("displacement"))
          c.fail("layer",
                 "layer '" + c.string("layer") + "' carries no displacement (soil layers do)");
        std::int64_t id = -1;
        if (c.has("at")) {
          const Vec<D> at = c.vec<D>("at");
          double best = std::numeric_limits<double>::infinity();
          for (std::size_t i = 0; i < L.owned(); ++i)
            if ((L.x[i] - at).norm() < best) {
              best = (L.x[i] - at).norm();
              id = L.id[i];
            }
          if (id < 0 && w.placed)
            c.fail("layer", "layer '" + c.string("layer") + "' has no particles");
        }
        return std::make_unique<DisplacementProbe<D>>(c.string("name"), layer, id);
      },
      {ParamSpec::vector("at", "m", "D", "follow the particle that starts nearest this point",
                         "largest over the layer")},
      "displacement magnitude |x - x0| of a soil layer: the largest, or one particle's");
  r.add(
      "failure_line_angle",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        if (!w.layers[layer].has_vector("displacement"))
          c.fail("layer",
                 "layer '" + c.string("layer") + "' carries no displacement (soil layers do)");
        const std::string axis =
            c.choice("axis", "x",
                     D == 2 ? std::vector<std::string>{"x"} : std::vector<std::string>{"x", "y"});
        const double direction =
            c.number("direction", 1.0, Range::closed(-1.0, 1.0)) < 0.0 ? -1.0 : 1.0;
        const double from = c.number("from"), to = c.number("to");
        if (!(to > from + w.dx)) c.fail("to", "must be more than one spacing above from");
        const double threshold = c.number("threshold_spacings", 1.0, Range::positive()) * w.dx;
        return std::make_unique<FailureLineAngleProbe<D>>(c.string("name"), layer, axis[0] - 'x',
                                                          direction, from, to, threshold, w.dx);
      },
      {ParamSpec::choice(
           "axis", D == 2 ? std::vector<std::string>{"x"} : std::vector<std::string>{"x", "y"}, "x",
           "horizontal axis the material slides along"),
       {"direction", "-", 1.0, -1.0, 1.0, "+1 or -1: the sliding side"},
       {"from", "m", NAN, -1e300, 1e300, "lowest initial height used"},
       {"to", "m", NAN, -1e300, 1e300, "highest initial height used"},
       {"threshold_spacings", "dx", 1.0, 0.0, 1e300,
        "undisturbed: displacement below this many spacings"}},
      "angle (deg) of the boundary of the undisturbed zone of a soil layer (failure line)");
  r.add(
      "field_maximum",
      [](const Config& c, const World<D>& w) -> Ptr {
        const FieldInBox<D> f = field_in_box(c, w);
        return std::make_unique<FieldMaximumProbe<D>>(c.string("name"), f.layer, f.field, f.lo,
                                                      f.hi);
      },
      field_in_box_params("plastic_strain"),
      "largest value of a scalar field over a layer or a box of it");
  r.add(
      "field_mean",
      [](const Config& c, const World<D>& w) -> Ptr {
        const FieldInBox<D> f = field_in_box(c, w);
        return std::make_unique<FieldMeanProbe<D>>(c.string("name"), f.layer, f.field, f.lo, f.hi);
      },
      field_in_box_params("pore_pressure"),
      "volume-weighted mean (m / rho) of a scalar field over a layer or a box of it");
  r.add(
      "wetting_front",
      [](const Config& c, const World<D>& w) -> Ptr {
        const FieldInBox<D> f = field_in_box(c, w);
        return std::make_unique<WettingFrontProbe<D>>(c.string("name"), f.layer, f.field,
                                                      c.number("reaches"), f.lo, f.hi, w.dx);
      },
      [] {
        auto params = field_in_box_params("saturation");
        params.push_back({"reaches", "-", std::numeric_limits<double>::quiet_NaN(), -1e300, 1e300,
                          "the field's value behind the front (in the field's unit)"});
        return params;
      }(),
      "depth below the surface (the highest particle, along the last axis) down to which a "
      "field has reached a value, row by row without a gap: a wetting front");
  r.add(
      "field_integral",
      [](const Config& c, const World<D>& w) -> Ptr {
        const FieldInBox<D> f = field_in_box(c, w);
        const double area = c.number("per_area", 1.0, Range::positive());
        return std::make_unique<FieldIntegralProbe<D>>(c.string("name"), f.layer, f.field, f.lo,
                                                       f.hi, area);
      },
      [] {
        auto params = field_in_box_params("water_content");
        params.push_back({"per_area", "m^(D-1)", 1.0, 0.0, 1e300,
                          "divide by this area (a column's cross-section: a depth)", true});
        return params;
      }(),
      "volume integral (sum of f m / rho) of a scalar field over a layer or a box of it, per "
      "area where one is given (the water stored in a column, as a depth)");
  r.add(
      "stress_mean",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        if (!w.layers[layer].has_tensor("stress"))
          c.fail("layer",
                 "layer '" + c.string("layer") + "' carries no stress (a soil layer does)");
        const std::string vertical = D == 2 ? "yy" : "zz";
        const std::string component = c.string("component", vertical);
        const std::string axes = D == 2 ? "xy" : "xyz";
        const auto row = axes.find(component.empty() ? '?' : component[0]);
        const auto column = axes.find(component.size() == 2 ? component[1] : '?');
        if (component.size() != 2 || row == std::string::npos || column == std::string::npos)
          c.fail("component", "a stress component is two axes of " + axes + " ('" + vertical +
                                  "', 'xy', ...), not '" + component + "'");
        const auto [lo, hi] = optional_box<D>(c);
        return std::make_unique<StressMeanProbe<D>>(c.string("name"), layer, static_cast<int>(row),
                                                    static_cast<int>(column), lo, hi);
      },
      with_optional_box({ParamSpec::word("component", "two axes: xx, yy, xy, ... (zz in 3D)",
                                         "the vertical normal stress (yy in 2D, zz in 3D)")}),
      "volume-weighted mean of a stress component of a soil layer over a box (its effective "
      "stress), Pa, tension positive");
  r.add(
      "head",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        const auto [lo, hi] = required_box<D>(c);
        const double rho = c.number("density", 1000.0, Range::positive());
        const double g = w.gravity.norm();
        if (!(g > 0.0)) c.fail("model", "a head needs gravity (the case's gravity is zero)");
        return std::make_unique<HeadProbe<D>>(c.string("name"), layer, lo, hi, rho * g,
                                              -w.gravity / g);
      },
      {ParamSpec::vector("min", "m", "D", "box corner"),
       ParamSpec::vector("max", "m", "D", "the box's other corner"),
       {"density", "kg/m^3", 1000.0, 0.0, 1e300, "rho_w of p / (rho_w g)"}},
      "piezometric head p / (rho_w g) + z of a fluid layer, volume-weighted over a box (a "
      "piezometer averaged across it), m; NaN while the box holds none of the layer");
  // The soil layer whose mean velocity in a flux probe's box is taken off (none: v_s = 0).
  auto solid_of = [](const Config& c, const World<D>& w) {
    if (!c.has("relative_to")) return DarcyFluxProbe<D>::kNoSolid;
    const std::string s = c.string("relative_to");
    if (!w.has_layer(s)) c.fail("relative_to", "no layer named '" + s + "'");
    return w.layer_index(s);
  };
  const ParamSpec relative_to = ParamSpec::word(
      "relative_to", "the soil layer whose mean velocity in the box is taken off", "none: v_s = 0");
  r.add(
      "darcy_flux",
      [solid_of](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        const auto [lo, hi] = required_box<D>(c);
        return std::make_unique<DarcyFluxProbe<D>>(c.string("name"), layer, lo, hi, solid_of(c, w));
      },
      {ParamSpec::vector("min", "m", "D", "box corner"),
       ParamSpec::vector("max", "m", "D", "the box's other corner"), relative_to},
      "Darcy flux q = sum V n (v - v_s) / sum V of a fluid layer over a box, vertical (upward "
      "positive), m/s");
  const std::vector<std::string> axes =
      D == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
  r.add(
      "discharge",
      [solid_of, axes](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        const auto [lo, hi] = required_box<D>(c);
        const int axis = c.choice("axis", "x", axes)[0] - 'x';
        return std::make_unique<DarcyFluxProbe<D>>(c.string("name"), layer, lo, hi, solid_of(c, w),
                                                   axis, true);
      },
      {ParamSpec::vector("min", "m", "D",
                         "box corner (the section: the box spans the flow's "
                         "depth, a few spacings along the axis)"),
       ParamSpec::vector("max", "m", "D", "the box's other corner"),
       ParamSpec::choice("axis", axes, "x", "the direction of the flow counted"), relative_to},
      "volume of a fluid layer crossing a section per unit time, sum V n (v - v_s) over a box "
      "divided by its length along the axis: m^2/s per metre in 2D, m^3/s in 3D");
  r.add(
      "geostatic_error",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        if (!w.layers[layer].has_tensor("stress"))
          c.fail("layer", "layer '" + c.string("layer") + "' carries no stress");
        const double surface = c.number("surface");
        const double rho = c.number("density", Range::positive());
        const double k0 = c.number("k0", Range::closed(0.0, 10.0));
        const bool vertical =
            c.choice("component", "vertical", {"vertical", "horizontal"}) == "vertical";
        return std::make_unique<GeostaticErrorProbe<D>>(c.string("name"), layer, surface, rho, k0,
                                                        vertical);
      },
      {{"surface", "m", NAN, -1e300, 1e300, "ground surface height H"},
       {"density", "kg/m^3", NAN, 0.0, 1e300, "bulk density"},
       {"k0", "-", NAN, 0.0, 10.0, "earth pressure coefficient at rest"},
       ParamSpec::choice("component", {"vertical", "horizontal"}, "vertical",
                         "sigma_v or sigma_h")},
      "normalised L2 error of a layer's stress against sigma_v = -rho g (H - z), sigma_h = K0 "
      "sigma_v");
  r.add(
      "total_stress_error",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        const auto& L = w.layers[layer];
        if (!L.has_tensor("stress") || !L.has_scalar("pore_pressure"))
          c.fail("layer", "layer '" + c.string("layer") +
                              "' carries no stress and pore pressure (a soil layer in a "
                              "seepage coupling does)");
        const double target = c.number("target");
        if (target == 0.0) c.fail("target", "must not be zero (the error is relative to it)");
        const auto [lo, hi] = optional_box<D>(c);
        return std::make_unique<TotalStressErrorProbe<D>>(c.string("name"), layer, target, lo, hi);
      },
      with_optional_box(
          {{"target", "Pa", NAN, -1e300, 1e300, "the total vertical stress expected (-q)"}}),
      "normalised L2 error of a porous layer's total vertical stress sigma'_v - p_w against a "
      "target");
  r.add(
      "stress_free_fraction",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        const auto& L = w.layers[layer];
        if (!L.has_tensor("stress") || !L.has_vector("displacement"))
          c.fail("layer",
                 "layer '" + c.string("layer") + "' carries no stress (a soil layer does)");
        const double moved = c.number("moved", w.dx, Range::non_negative());
        const double interior = c.number("interior", 0.9, Range::closed(0.0, 2.0));
        const double threshold = c.number("threshold", 1e-3, Range::non_negative());
        return std::make_unique<StressFreeFractionProbe<D>>(c.string("name"), layer, moved,
                                                            interior, threshold);
      },
      {{"moved", "m", NAN, 0.0, 1e300, "counted once displaced more than this", false, "dx"},
       {"interior", "-", 0.9, 0.0, 2.0,
        "counted where the kernel sum of all layers' particle volumes is at least this"},
       {"threshold", "Pa", 1e-3, 0.0, 1e300, "no stress: a Frobenius norm at most this"}},
      "share of a soil layer's moved interior particles that carry no stress (tension-cracked)");
  r.add(
      "energy",
      [](const Config& c, const World<D>& w) -> Ptr {
        const auto layer = probe_layer(c, w);
        if (layer >= w.energy.size() || !w.energy[layer].kept)
          c.fail("layer",
                 "layer '" + c.string("layer") + "' keeps no energy record (a soil layer does)");
        const std::string term = c.choice("term", "residual", energy_terms());
        return std::make_unique<EnergyProbe<D>>(c.string("name"), layer, term);
      },
      {ParamSpec::choice("term", energy_terms(), "residual",
                         "kinetic, potential_drop (since the start), elastic (stored now); "
                         "dissipated so far: plastic, viscous; work done on the layer: wall, "
                         "artificial_stress, other (damping, explicit coupling); stress_work (of "
                         "its own stress's pair "
                         "forces); residual (of the balance)")},
      "a term of a layer's energy record in J (per metre of depth in 2D): the balance kinetic + "
      "potential + elastic + dissipated - work done on it keeps its start value but for the "
      "residual");
}

template void register_probes<2>(ProbeRegistry<2>&);
template void register_probes<3>(ProbeRegistry<3>&);

}  // namespace geosph
