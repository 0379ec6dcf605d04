#include <cmath>
#include <numbers>

#include "boundaries/dummy_wall.hpp"
#include "boundaries/flow_boundary_model.hpp"
#include "boundaries/load_model.hpp"
#include "boundaries/outflow.hpp"
#include "boundaries/reservoir.hpp"
#include "boundaries/stress_wall.hpp"
#include "boundaries/surface_traction.hpp"
#include "boundaries/wall_model.hpp"

namespace geosph {

namespace {
template <int D>
RepulsiveWall repulsive_from(const Config& c, const WallContext<D>& ctx) {
  const double strength = c.number("strength", Range::positive());
  const double cutoff = c.number("cutoff", ctx.dx, Range::positive());
  return {ctx.layer, strength, cutoff};
}

// A soil wall's contact: the slip kind, and for friction the wall friction angle (the soil's
// friction angle unless the case gives one).
WallContact soil_contact(const Config& c, const SolidLayer& soil) {
  const std::string slip = c.choice("slip", "no_slip", {"no_slip", "free_slip", "frictional"});
  if (slip != "frictional") {
    if (c.has("friction_angle"))
      c.fail("friction_angle", "a wall friction angle needs slip: frictional");
    return {slip == "free_slip" ? WallContact::Slip::free_slip : WallContact::Slip::no_slip};
  }
  double phi = soil.friction_angle();
  if (c.has("friction_angle") || !std::isfinite(phi))
    phi = c.number("friction_angle", Range::closed(0.0, 89.0));
  return {WallContact::Slip::frictional, std::tan(phi * std::numbers::pi / 180.0)};
}
}  // namespace

template <int D>
void register_walls(WallRegistry<D>& r) {
  r.add(
      "dummy",
      [](const Config& c, WallContext<D>& ctx) {
        if (ctx.solid) {
          // Soil: the wall carries the extrapolated stress; no slip, free slip or friction.
          auto& wall = ctx.sim.world.layers[ctx.layer];
          wall.add_tensor("stress");
          const WallContact contact = soil_contact(c, *ctx.solid);
          if (contact.slip != WallContact::Slip::no_slip) wall.add_vector(kSlipVelocity);
          ctx.sim.components.push_back(std::make_unique<StressWall<D>>(
              c.string("name"), ctx.layer, ctx.solid->layer(), contact));
          ctx.solid->add_stress_wall(ctx.layer, contact);
          return;
        }
        if (!ctx.fluid) c.fail_here("a dummy wall needs a water or soil layer to hold");
        ctx.sim.components.push_back(
            std::make_unique<DummyWall<D>>(c.string("name"), ctx.layer, *ctx.fluid));
        ctx.fluid->add_dummy_wall(ctx.layer);
        if (c.has("repulsive")) {
          const Config rc = c.child("repulsive");
          ctx.fluid->add_repulsive_wall(repulsive_from(rc, ctx));
          rc.done();
        }
      },
      {{"layers", "-", 3, 1, 20, "rows of wall particles"},
       {"refinement", "-", 1, 1, 4,
        "wall particles per spacing along a block's face (rows stay dx apart across it)"},
       ParamSpec::words("holds",
                        "the layers it holds; several: one wall layer each on the same points",
                        "the first phase"),
       ParamSpec::choice("slip", {"no_slip", "free_slip", "frictional"}, "no_slip",
                         "at soil walls"),
       {"friction_angle", "deg", NAN, 0.0, 89.0, "wall friction angle of a frictional soil wall",
        true, "the soil's friction angle"},
       {"repulsive.strength", "m^2/s^2", NAN, 0.0, 1e300,
        "optional Monaghan force on top (D ~ g H)", true, "none"},
       {"repulsive.cutoff", "m", 0.0, 0.0, 1e300, "r0 of that force", true, "dx"}},
      "dummy particles carrying the extrapolated fluid pressure (Adami et al. 2012)");
  r.add(
      "repulsive",
      [](const Config& c, WallContext<D>& ctx) {
        if (!ctx.fluid)
          c.fail_here("a repulsive wall acts on water: the case has none, or the wall holds soil");
        ctx.fluid->add_repulsive_wall(repulsive_from(c, ctx));
      },
      {{"layers", "-", 3, 1, 20, "rows of wall particles"},
       {"strength", "m^2/s^2", NAN, 0.0, 1e300,
        "D of the Lennard-Jones force, of the order of g H"},
       {"cutoff", "m", 0.0, 0.0, 1e300, "r0, the force acts inside it", true, "dx"}},
      "Monaghan (1994) repulsive particles, f = D[(r0/r)^12 - (r0/r)^4] x / r^2");
}

template void register_walls<2>(WallRegistry<2>&);
template void register_walls<3>(WallRegistry<3>&);

namespace {
// The particles of the row at an axis-aligned face (min = max on one axis, the normal): those
// within 0.75 dx of its plane and inside its span; each gets an equal share of its area.
template <int D>
void share_face(const Config& c, ParticleSet<D>& L, std::vector<double>& area, double dx,
                bool placed) {
  const Config f = c.child("face");
  const Vec<D> lo = f.vec<D>("min"), hi = f.vec<D>("max");
  int axis = -1;
  double extent = 1.0;
  for (int d = 0; d < D; ++d) {
    if (hi[d] < lo[d]) f.fail("max", "must not be below min on any axis");
    if (hi[d] - lo[d] < 1e-9 * dx) {
      if (axis >= 0) f.fail("max", "a face is flat on exactly one axis (min = max there)");
      axis = d;
    } else {
      extent *= hi[d] - lo[d];
    }
  }
  if (axis < 0) f.fail("max", "a face is flat on one axis: give min = max on its normal axis");
  f.done();
  std::vector<std::size_t> under;
  for (std::size_t i = 0; i < L.owned(); ++i) {
    bool inside = std::abs(L.x[i][axis] - lo[axis]) <= 0.75 * dx;
    for (int d = 0; d < D; ++d)
      if (d != axis) inside = inside && L.x[i][d] >= lo[d] && L.x[i][d] <= hi[d];
    if (inside) under.push_back(i);
  }
  if (under.empty() && placed)
    c.fail("face", "no particle of layer '" + L.name() +
                       "' lies within 0.75 dx of the face: put it on the layer's surface");
  for (std::size_t i : under) area[i] = extent / static_cast<double>(under.size());
}
}  // namespace

template <int D>
void register_loads(LoadRegistry<D>& r) {
  r.add(
      "surface_traction",
      [](const Config& c, World<D>& w) -> std::unique_ptr<Component<D>> {
        const std::string name = c.string("name");
        const std::string layer = c.string("layer");
        if (!w.has_layer(layer)) c.fail("layer", "no layer named '" + layer + "'");
        auto& L = w.layers[w.layer_index(layer)];
        const std::string area = name + "_area";
        if (L.has_scalar(area)) c.fail("name", "layer '" + layer + "' has a field '" + area + "'");
        L.add_scalar(area);
        share_face<D>(c, L, L.scalar(area), w.dx, w.placed);
        const Vec<D> traction = c.vec<D>("traction");
        const double ramp = c.number("ramp", 0.0, Range::non_negative());
        return std::make_unique<SurfaceTraction<D>>(name, w.layer_index(layer), area, traction,
                                                    ramp);
      },
      {ParamSpec::word("layer", "the loaded layer"),
       ParamSpec::vector("face.min", "m", "D", "a corner of the loaded face (on the surface)"),
       ParamSpec::vector("face.max", "m", "D", "the other corner; equal to min on the normal axis"),
       ParamSpec::vector("traction", "Pa", "D", "force per face area, e.g. [0, -10000] downward"),
       {"ramp", "s", 0.0, 0.0, 1e300, "rises linearly from zero over this time (0: at once)"}},
      "a traction passed whole to the particles of the layer's row at an axis-aligned face");
}

template void register_loads<2>(LoadRegistry<2>&);
template void register_loads<3>(LoadRegistry<3>&);

namespace {
// A reservoir's target: a level (m), or a table of [time, level] points with times increasing.
PiecewiseLinear level_schedule(const Config& c) {
  if (!c.has("level")) c.fail("level", "is required: a level (m) or a table [[t, level], ...]");
  return piecewise_linear(c, "level", "time");
}
}  // namespace

template <int D>
void register_flow_boundaries(FlowBoundaryRegistry<D>& r) {
  r.add(
      "reservoir",
      [](const Config& c, FlowBoundaryContext<D>& ctx) -> std::unique_ptr<FlowBoundary<D>> {
        const World<D>& w = ctx.world;
        const Config z = c.child("zone");
        const Vec<D> lo = z.vec<D>("min"), hi = z.vec<D>("max");
        for (int d = 0; d + 1 < D; ++d) {
          const double n = (hi[d] - lo[d]) / w.dx;
          if (!(n >= 1.0) || std::abs(n - std::round(n)) > 1e-6)
            z.fail("max",
                   "the zone's width on every horizontal axis must be a whole number of "
                   "spacings (dx), at least one");
        }
        if (!(hi[D - 1] - lo[D - 1] >= w.dx)) z.fail("max", "the zone must be at least dx high");
        z.done();
        Vec<D> down = Vec<D>::Zero();
        down[D - 1] = -1.0;
        if (!(w.gravity.norm() > 0.0) || w.gravity.normalized().dot(down) < 1.0 - 1e-12)
          c.fail("model", "a reservoir holds a level: gravity must point down the last axis");
        PiecewiseLinear target = level_schedule(c);
        for (const auto& [t, level] : target.points())
          if (!(level > lo[D - 1] && level <= hi[D - 1] - w.dx))
            c.fail("level",
                   "every level must lie above the zone's bottom and at least dx below "
                   "its top");
        const double tolerance = c.number("tolerance", 0.0, Range::closed(0.0, 0.5 * w.dx));
        return std::make_unique<Reservoir<D>>(c.string("name"), ctx.layer, lo, hi,
                                              std::move(target), w.dx, tolerance);
      },
      {ParamSpec::word("layer", "the fluid layer it holds"),
       ParamSpec::vector("zone.min", "m", "D",
                         "the zone's lower corner (its bottom below the "
                         "level, in free water)"),
       ParamSpec::vector("zone.max", "m", "D", "the upper corner (its top above the level)"),
       ParamSpec::table("level", "the level held (m), or [[t, level], ...] piecewise linear"),
       {"tolerance", "m", 0.0, 0.0, 1e300,
        "how far the level may stray before water is added or taken off (at most dx / 2; 0: "
        "half a particle's volume over the zone's area)"}},
      "holds a free-surface level by adding water on top of its zone and taking it off");
  r.add(
      "outflow",
      [](const Config& c, FlowBoundaryContext<D>& ctx) -> std::unique_ptr<FlowBoundary<D>> {
        const Config z = c.child("zone");
        const Vec<D> lo = z.vec<D>("min"), hi = z.vec<D>("max");
        for (int d = 0; d < D; ++d)
          if (!(hi[d] > lo[d])) z.fail("max", "must be above min on every axis");
        z.done();
        return std::make_unique<Outflow<D>>(c.string("name"), ctx.layer, lo, hi);
      },
      {ParamSpec::word("layer", "the fluid layer it drains"),
       ParamSpec::vector("zone.min", "m", "D", "the zone's lower corner"),
       ParamSpec::vector("zone.max", "m", "D", "the upper corner")},
      "takes out of the run every particle of the layer that is in its zone (a drain)");
}

template void register_flow_boundaries<2>(FlowBoundaryRegistry<2>&);
template void register_flow_boundaries<3>(FlowBoundaryRegistry<3>&);

}  // namespace geosph
