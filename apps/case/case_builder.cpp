#include "apps/case/case_builder.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "boundaries/crossing_monitor.hpp"
#include "boundaries/reservoir.hpp"
#include "boundaries/wall_geometry.hpp"
#include "core/lattice.hpp"
#include "core/piecewise_linear.hpp"
#include "core/run/memory.hpp"
#include "core/schedule.hpp"

namespace geosph {

int case_dimension(const Config& root) {
  return root.integer("dimension", 2, Range::closed(2, 3));
}

std::string section_layer(const Config& sf, const Config& root, const std::string& key,
                          const std::string& model) {
  std::vector<std::string> names;
  for (const auto& p : root.list("phases"))
    if (p.has("model") && p.string("model") == model)
      names.push_back(p.has("name") ? p.string("name") : model);
  if (sf.has(key)) {
    const std::string want = sf.string(key);
    if (std::find(names.begin(), names.end(), want) == names.end())
      sf.fail(key, "no " + model + " layer named '" + want + "'");
    return want;
  }
  if (names.empty()) sf.fail_here("needs a " + model + " layer (a phase of model " + model + ")");
  if (names.size() > 1)
    sf.fail_here("the case has " + std::to_string(names.size()) + " " + model +
                 " layers; name one: " + key + ": NAME");
  return names.front();
}

std::string resolved_text(const Config& root) {
  std::string out = "# every key with the value used; '# default' marks values not in the file\n";
  for (const auto& [k, v] : root.resolved()) out += k + ": " + v + "\n";
  return out;
}

std::string case_text(const Config& root) {
  YAML::Emitter e;
  e << root.node();
  return std::string(e.c_str()) + "\n";
}

namespace {

// Lattices fill a box exactly only when each side is a whole number of spacings.
template <int D>
void check_whole_spacings(const Config& c, const std::string& key, const Vec<D>& lo,
                          const Vec<D>& hi, double dx) {
  for (int d = 0; d < D; ++d) {
    const double n = (hi[d] - lo[d]) / dx;
    if (std::fabs(n - std::round(n)) > 1e-6 * std::max(1.0, n)) {
      std::ostringstream os;
      os << "side " << d << " is " << (hi[d] - lo[d]) << " m, " << n << " spacings of dx = " << dx
         << "; make it a whole number of spacings";
      c.fail(key, os.str());
    }
  }
}

template <int D>
struct Geometry {
  std::vector<WallPoint<D>> points;
  std::vector<std::pair<Vec<2>, Vec<2>>> segments;  // thin walls' centre lines (2D)
  double volume_fraction = 1.0;                     // a particle's volume over dx^D
};

// The memory the particles planned so far will take in the run, checked before each block or
// wall is allocated: a case that cannot fit is refused with the estimate, never a bad_alloc.
struct MemoryBudget {
  double available = available_memory_bytes();
  double particles = 0.0, bytes = kRunOverheadBytes;

  void add(const Config& c, const std::string& key, double count, double bytes_each) {
    particles += count;
    bytes += count * bytes_each;
    if (bytes <= available) return;
    std::ostringstream os;
    os.precision(3);
    os << "the case would need about " << memory_size(bytes) << " for its " << particles
       << " particles (about " << static_cast<long>(bytes / particles)
       << " bytes each), more than this machine has available (" << memory_size(available)
       << "); use a coarser particles.dx or a smaller domain";
    c.fail(key, os.str());
  }
};

// Rows of wall particles a fluid or soil particle half a spacing from the wall's face reaches
// with its kernel support: the wall must have them, or its kernel sums fall short at the face.
int rows_for_support(double support, double dx) {
  return std::max(1, static_cast<int>(std::ceil(support / dx - 1.0 - 1e-9)));
}

std::string thickness_message(int rows, double support, double dx, int need) {
  std::ostringstream os;
  os << "the wall is " << rows << (rows == 1 ? " row" : " rows") << " (" << rows * dx
     << " m) thick across its face; the kernel's support (2h = " << support / dx << " dx) needs "
     << need << " rows at dx = " << dx << ": make it at least " << need * dx << " m thick";
  return os.str();
}

template <int D>
Geometry<D> wall_geometry(const Config& wc, double dx, int layers, int refinement,
                          double max_particles, MemoryBudget& memory, double bytes_each,
                          double support) {
  Geometry<D> g;
  const bool box = wc.has("box"), seg = wc.has("segment"), poly = wc.has("polyline"),
             block = wc.has("block");
  if (int(box) + int(seg) + int(poly) + int(block) != 1)
    wc.fail_here(
        "give exactly one geometry: box: {min, max}, segment: {from, to}, polyline: {points} or "
        "block: {min, max}");
  if (block) {
    // A filled region of wall particles (a base, a side), facing `normal` (zero: every side).
    const Config b = wc.child("block");
    const Vec<D> lo = b.vec<D>("min"), hi = b.vec<D>("max");
    for (int d = 0; d < D; ++d)
      if (!(hi[d] - lo[d] >= dx))
        b.fail("max", "must be at least one spacing above min on every axis");
    check_whole_spacings<D>(b, "max", lo, hi, dx);
    double count = 1.0;
    for (int d = 0; d < D; ++d) count *= (hi[d] - lo[d]) / dx;
    if (count > max_particles)
      b.fail("max", "the wall would have more than " +
                        std::to_string(static_cast<long>(max_particles)) + " particles");
    Vec<D> normal = b.vec<D>("normal", Vec<D>::Zero());
    if (normal.norm() > 0.0) normal.normalize();
    int axis = -1, axes = 0;
    for (int d = 0; d < D; ++d)
      if (normal[d] != 0.0) {
        axis = d;
        ++axes;
      }
    if (axes == 1) {
      const int rows = static_cast<int>(std::lround((hi[axis] - lo[axis]) / dx));
      const int need = rows_for_support(support, dx);
      if (rows < need) b.fail("max", thickness_message(rows, support, dx, need));
    }
    b.done();
    // Refined along the face (the axes the normal has no part on), one spacing across it.
    Vec<D> spacing = Vec<D>::Constant(dx);
    if (refinement > 1) {
      int across = 0;
      for (int d = 0; d < D; ++d) across += std::fabs(normal[d]) > 0.0 ? 1 : 0;
      if (across != 1)
        wc.fail("refinement",
                "a refined block needs a normal along one axis (the block is refined along its "
                "face)");
      for (int d = 0; d < D; ++d)
        if (normal[d] == 0.0) {
          spacing[d] = dx / refinement;
          g.volume_fraction /= refinement;
        }
      if (count / g.volume_fraction > max_particles)
        wc.fail("refinement", "the wall would have more than " +
                                  std::to_string(static_cast<long>(max_particles)) + " particles");
    }
    memory.add(b, "max", count / g.volume_fraction, bytes_each);
    for (const auto& x : lattice_box<D>(lo, hi, spacing)) g.points.push_back({x, normal});
    return g;
  }
  if (refinement > 1) wc.fail("refinement", "only block walls are refined");
  if (box) {
    const Config b = wc.child("box");
    const Vec<D> lo = b.vec<D>("min"), hi = b.vec<D>("max");
    for (int d = 0; d < D; ++d)
      if (!(hi[d] > lo[d])) b.fail("max", "must be above min on every axis");
    check_whole_spacings<D>(b, "max", lo, hi, dx);
    double count = 1.0, inner = 1.0;
    for (int d = 0; d < D; ++d) {
      count *= (hi[d] - lo[d]) / dx + 2.0 * layers;
      inner *= (hi[d] - lo[d]) / dx;
    }
    if (count - inner > max_particles)
      b.fail("max", "the wall would have more than " +
                        std::to_string(static_cast<long>(max_particles)) +
                        " particles (raise particles.max)");
    memory.add(b, "max", count - inner, bytes_each);
    std::vector<int> open;
    const char* faces[6] = {"left", "right", "bottom", "top", "front", "back"};
    std::vector<std::string> allowed;
    if constexpr (D == 2)
      allowed = {"left", "right", "bottom", "top"};
    else
      allowed = {"left", "right", "front", "back", "bottom", "top"};
    for (const auto& f : b.words("open")) {
      if (std::find(allowed.begin(), allowed.end(), f) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        b.fail("open", "'" + f + "' is not a face; faces: " + list);
      }
      // Face index 2*axis + side; the vertical axis is the last one.
      int idx = 0;
      for (int k = 0; k < 6; ++k)
        if (f == faces[k]) idx = k;
      int axis = idx / 2, side = idx % 2;
      if constexpr (D == 3) {
        if (idx == 2 || idx == 3) axis = 2;  // bottom/top: z
        if (idx == 4 || idx == 5) axis = 1;  // front/back: y
        side = (idx == 3 || idx == 5 || idx == 1) ? 1 : 0;
      }
      open.push_back(2 * axis + side);
    }
    b.done();
    g.points = box_wall<D>(lo, hi, dx, layers, open);
  } else {
    const Config s = wc.child(seg ? "segment" : "polyline");
    if constexpr (D != 2) {
      s.fail_here(std::string(seg ? "segment" : "polyline") +
                  " walls are two-dimensional; use a box in 3D");
    } else {
      std::vector<Vec<2>> corners;
      if (seg) {
        corners = {s.vec<2>("from"), s.vec<2>("to")};
      } else {
        for (const auto& row : s.table("points", 2)) corners.emplace_back(row[0], row[1]);
        if (corners.size() < 2) s.fail("points", "a polyline needs at least two points");
      }
      s.done();
      double length = 0.0;
      for (std::size_t k = 0; k + 1 < corners.size(); ++k)
        length += (corners[k + 1] - corners[k]).norm();
      if (length / dx * layers > max_particles)
        s.fail(seg ? "to" : "points", "the wall would have more than " +
                                          std::to_string(static_cast<long>(max_particles)) +
                                          " particles");
      memory.add(s, seg ? "to" : "points", length / dx * layers, bytes_each);
      for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
        if ((corners[k + 1] - corners[k]).norm() < dx)
          s.fail(seg ? "to" : "points", "each segment must be at least one spacing long");
        // A corner shared by two segments gets its particles once.
        for (const auto& p : segment_wall(corners[k], corners[k + 1], dx, layers)) {
          bool duplicate = false;
          for (const auto& q : g.points) duplicate = duplicate || (q.x - p.x).norm() < 0.5 * dx;
          if (!duplicate) g.points.push_back(p);
        }
        g.segments.emplace_back(corners[k], corners[k + 1]);
      }
    }
  }
  return g;
}

template <int D>
void check_name(const Config& c, const std::string& key, const std::string& name) {
  if (name.empty() || !std::all_of(name.begin(), name.end(), [](unsigned char ch) {
        return std::isalnum(ch) || ch == '_' || ch == '-';
      }))
    c.fail(key, "'" + name + "' must be letters, digits, '_' or '-'");
}

// Drops fluid particles closer than 0.75 dx to a wall particle: walls carve the fluid blocks.
// The wall points are binned by cell (0.75 dx) in a sorted key list, so memory follows the wall
// count, not the domain (a grid of cells that small over a 1e6-particle tank would not).
template <int D>
std::vector<bool> carved(const std::vector<PlacedParticle<D>>& fluid,
                         const std::vector<Vec<D>>& walls, double dx) {
  std::vector<bool> drop(fluid.size(), false);
  if (walls.empty() || fluid.empty()) return drop;
  const double cell = 0.75 * dx, r2 = cell * cell;
  auto pack = [](const std::array<long, 3>& k) {
    std::uint64_t key = 0;
    for (int d = 0; d < 3; ++d)
      key = (key << 21) | (static_cast<std::uint64_t>(k[d] + (1L << 20)) & 0x1FFFFF);
    return key;
  };
  auto cell_of = [&](const Vec<D>& x) {
    std::array<long, 3> k{0, 0, 0};
    for (int d = 0; d < D; ++d) k[d] = static_cast<long>(std::floor(x[d] / cell));
    return k;
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> bins(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w)
    bins[w] = {pack(cell_of(walls[w])), static_cast<std::uint32_t>(w)};
  std::sort(bins.begin(), bins.end());
  const long reach_z = D == 3 ? 1 : 0;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    const auto c = cell_of(fluid[i].x);
    for (long dz = -reach_z; dz <= reach_z && !drop[i]; ++dz)
      for (long dy = -1; dy <= 1 && !drop[i]; ++dy)
        for (long dx_ = -1; dx_ <= 1 && !drop[i]; ++dx_) {
          const std::uint64_t key = pack({c[0] + dx_, c[1] + dy, c[2] + dz});
          auto it =
              std::lower_bound(bins.begin(), bins.end(), std::make_pair(key, std::uint32_t{0}));
          for (; it != bins.end() && it->first == key; ++it)
            if ((fluid[i].x - walls[it->second]).squaredNorm() < r2) drop[i] = true;
        }
  }
  return drop;
}

// A block's profile [[x, height], ...] under `key` (none where absent): x increasing, spanning
// the block's x range.
template <int D>
std::optional<PiecewiseLinear> block_profile(const Config& b, const std::string& key,
                                             const Vec<D>& lo, const Vec<D>& hi, double dx) {
  if (!b.has(key)) return std::nullopt;
  const auto rows = b.table(key, 2);
  if (rows.size() < 2) b.fail(key, "needs at least two points [x, height]");
  std::vector<std::array<double, 2>> points;
  for (const auto& row : rows) points.push_back({row[0], row[1]});
  for (std::size_t k = 1; k < points.size(); ++k)
    if (!(points[k][0] > points[k - 1][0])) b.fail(key, "x must increase from point to point");
  if (points.front()[0] > lo[0] + 1e-9 * dx || points.back()[0] < hi[0] - 1e-9 * dx)
    b.fail(key, "must span the block's x range, from min to max");
  return PiecewiseLinear(std::move(points));
}

// The keys of the case format before layers were a list, each with the form that replaced it.
void reject_old_form(const Config& root) {
  for (const char* layer : {"water", "soil"})
    if (root.has(layer))
      root.fail(layer,
                std::string("layers are listed under phases: now; write\n  phases:\n    - name: ") +
                    layer + "\n      model: " + layer + "\n      ...  (the keys that were under " +
                    layer + ":)");
  if (root.has("couplings") && root.node()["couplings"].IsMap())
    root.fail(
        "couplings",
        "is a list now; write\n  couplings:\n    - model: seepage\n      between: [soil, water]\n"
        "      law: {model: darcy, hydraulic_conductivity: ...}");
}

// The index of the phase a key names, or an error naming the key.
std::size_t phase_named(const Config& c, const std::string& key, const std::string& name,
                        const std::vector<std::string>& phases, const std::string& more = {}) {
  const auto it = std::find(phases.begin(), phases.end(), name);
  if (it == phases.end())
    c.fail(key, "no layer named '" + name + "'" + did_you_mean(name, phases) + more);
  return static_cast<std::size_t>(it - phases.begin());
}

// A wall's `holds`: the phases it holds (indices), each named once.
std::vector<std::size_t> held_layers(const Config& wc, const std::vector<std::string>& phases) {
  if (!wc.has("holds")) return {0};
  const YAML::Node n = wc.node()["holds"];
  if (n.IsScalar()) {
    const std::string& v = n.Scalar();
    const std::string list = v == "soil_and_water" ? "[water, soil]" : "[" + v + "]";
    wc.fail("holds", "is a list of layer names now: holds: " + list);
  }
  const auto words = wc.words("holds");
  if (words.empty())
    wc.fail("holds", "names no layer; give the layers the wall holds, e.g. [water]");
  std::string all;
  for (const auto& p : phases) all += (all.empty() ? "" : ", ") + p;
  std::vector<std::size_t> held;
  for (const auto& w : words) {
    const std::size_t k = phase_named(wc, "holds", w, phases, "; the case's layers: " + all);
    if (std::find(held.begin(), held.end(), k) != held.end())
      wc.fail("holds", "names layer '" + w + "' twice");
    held.push_back(k);
  }
  return held;
}

}  // namespace

template <int D>
std::unique_ptr<Case<D>> build_case(const Config& root, const Registries<D>& reg,
                                    const BuildOptions& options) {
  auto cs = std::make_unique<Case<D>>();
  auto& sim = cs->sim;
  auto& world = sim.world;
  world.placed = options.place_particles;
  case_dimension(root);
  cs->name = root.string("name");
  check_name<D>(root, "name", cs->name);
  root.string("description", "");
  reject_old_form(root);

  const Config parts = root.child("particles");
  const double dx = parts.number("dx", Range::positive());
  // Guards against a typo in dx asking for more memory than the machine has.
  const double max_particles = parts.number("max", 5e7, Range::positive());
  parts.done();
  world.dx = dx;

  const Config kc = root.child_or_empty("kernel");
  const std::string kmodel = kc.string("model", "cubic_spline");
  if (!reg.kernels.contains(kmodel)) kc.fail("model", reg.kernels.unknown_message(kmodel));
  const double h_over_dx = kc.number("h_over_dx", 1.3, Range::closed(1.0, 3.0));
  kc.done();
  world.kernel = reg.kernels.create(kmodel, h_over_dx * dx);

  Vec<D> g = Vec<D>::Zero();
  g[D - 1] = -9.81;
  world.gravity = root.vec<D>("gravity", g);

  const Config tc = root.child("time");
  cs->options.end_time = tc.number("end", Range::positive());
  sim.control.cfl = tc.number("cfl", 0.2, Range::half_open(0.0, 1.0));
  sim.control.dt_max = tc.number("dt_max", 1e-2, Range::positive());
  sim.control.dt_min = tc.number("dt_min", 1e-9, Range::positive());
  sim.control.sort_interval = tc.integer("sort_interval", 25, Range::closed(1, 1e6));
  const std::string scheme = tc.string("scheme", "verlet");
  if (!reg.time_schemes.contains(scheme))
    tc.fail("scheme", reg.time_schemes.unknown_message(scheme));
  sim.scheme = reg.time_schemes.create(scheme, tc);
  tc.done();

  if (root.has("domain")) {
    const Config dc = root.child("domain");
    const Vec<D> lo = dc.vec<D>("min"), hi = dc.vec<D>("max");
    for (int d = 0; d < D; ++d)
      if (!(hi[d] > lo[d])) dc.fail("max", "must be above min on every axis");
    for (const std::string& a : dc.words("periodic")) {
      const int d = a.size() == 1 ? a[0] - 'x' : -1;
      if (d < 0 || d >= D)
        dc.fail("periodic", "'" + a + "' is not an axis (x, y" + (D == 3 ? ", z)" : ")"));
      const double spacings = (hi[d] - lo[d]) / dx;
      if (std::abs(spacings - std::round(spacings)) > 1e-6)
        dc.fail("periodic", "the period max - min along " + a +
                                " must be a whole number of particle spacings dx (it is " +
                                std::to_string(spacings) + ")");
      if (hi[d] - lo[d] < 3.0 * kernel_support(world.kernel))
        dc.fail("periodic", "the period along " + a + " must be at least three kernel supports (" +
                                std::to_string(3.0 * kernel_support(world.kernel)) + " m)");
      world.periodic.axis[d] = true;
      world.periodic.min[d] = lo[d];
      world.periodic.length[d] = hi[d] - lo[d];
    }
    dc.done();
    sim.control.check_domain = true;
    sim.control.domain_min.assign(lo.data(), lo.data() + D);
    sim.control.domain_max.assign(hi.data(), hi.data() + D);
  }

  const Config oc = root.child_or_empty("output");
  cs->options.frame_interval =
      oc.number("frame_interval", cs->options.end_time / 50, Range::positive());
  cs->options.probe_interval =
      oc.number("probe_interval", cs->options.frame_interval / 10, Range::positive());
  cs->options.checkpoint_interval =
      oc.number("checkpoint_interval", cs->options.end_time / 10, Range::non_negative());
  for (auto [key, at] : {std::pair{"frame_interval", &cs->options.frame_interval_at},
                         std::pair{"probe_interval", &cs->options.probe_interval_at},
                         std::pair{"checkpoint_interval", &cs->options.checkpoint_interval_at}})
    if (oc.has(key)) *at = oc.where(key);
  cs->options.checkpoints_kept = oc.integer("checkpoints_kept", 3, Range::closed(1, 1000000));
  cs->options.vtk = oc.boolean("vtk", true);
  cs->options.hdf5 = oc.boolean("hdf5", true);
  oc.done();

  // A distributed run's balance: read by every build, so that one case runs on both.
  const Config parallel = root.child_or_empty("parallel");
  cs->imbalance = parallel.number("imbalance", 1.15, Range::closed(1.0, 100.0));
  parallel.done();

  // Phases: one layer each, its physics from the phase registry, its particles from its blocks.
  struct Block {
    Vec<D> lo, hi;
    Config cfg;
    std::size_t phase;
  };
  struct PhaseEntry {
    std::unique_ptr<Phase<D>> phase;
    std::string name;
    Config cfg;
    std::vector<PlacedParticle<D>> placed;
    std::vector<Vec<D>> wall_points;  // of the walls that hold it: they carve its blocks
  };
  std::vector<PhaseEntry> phases;
  std::vector<Block> blocks;
  std::vector<std::string> names;
  std::set<std::string> taken;
  double planned = 0.0;
  MemoryBudget memory;
  const auto phase_list = root.list("phases");
  if (phase_list.empty())
    root.fail("phases", "is required: a list of layers, e.g. [{name: water, model: water, ...}]");
  for (const auto& pc : phase_list) {
    const std::string model = pc.string("model");
    if (!reg.phases.contains(model)) pc.fail("model", reg.phases.unknown_message(model));
    const std::string name = pc.string("name", model);
    check_name<D>(pc, "name", name);
    if (!taken.insert(name).second) pc.fail("name", "two layers named '" + name + "'");
    const std::size_t layer = world.add_layer(name, true);
    PhaseContext<D> ctx{world, layer, reg.eos, reg.soil_models};
    PhaseEntry e{reg.phases.create(model, pc, ctx), name, pc, {}, {}};
    const auto list = pc.list("blocks");
    if (list.empty()) pc.fail("blocks", "is required: at least one block {min: [...], max: [...]}");
    for (const auto& b : list) {
      const Vec<D> lo = b.vec<D>("min"), hi = b.vec<D>("max");
      double count = 1.0;
      for (int d = 0; d < D; ++d) count *= std::max(0.0, (hi[d] - lo[d]) / dx);
      planned += count;
      if (planned > max_particles)
        b.fail("max", "the blocks would make more than " +
                          std::to_string(static_cast<long>(max_particles)) +
                          " particles at dx = " + std::to_string(dx) + " (raise particles.max)");
      // The placed lattice and the layer it fills exist together while the phase places it.
      memory.add(b, "max", count,
                 run_bytes_per_particle(world.layers[layer]) +
                     frame_bytes_per_particle(world.layers[layer]) + sizeof(PlacedParticle<D>));
      for (int d = 0; d < D; ++d)
        if (!(hi[d] - lo[d] >= dx))
          b.fail("max", "must be at least one spacing above min on every axis");
      check_whole_spacings<D>(b, "max", lo, hi, dx);
      const Vec<D> v = b.vec<D>("velocity", Vec<D>::Zero());
      // A fluid block may start at a pressure above its hydrostatic one (an undrained load).
      const double pressure = b.number("pressure", 0.0);
      if (pressure != 0.0 && !e.phase->fluid())
        b.fail("pressure",
               "only a fluid layer's block starts at a pressure; layer '" + name +
                   "' is not a fluid (a soil block's stress comes from initial_stress)");
      // A fluid block may start from a piezometric head instead of its own top: a level (m), or
      // [[height, head], ...] piecewise linear in height (the head falling through a plug).
      std::optional<PiecewiseLinear> head;
      if (b.has("head")) {
        if (!e.phase->fluid())
          b.fail("head", "only a fluid layer's block starts from a head; layer '" + name +
                             "' is not a fluid (a soil block's stress comes from initial_stress)");
        head = piecewise_linear(b, "head", "height");
      }
      // Optional profiles [[x, height], ...]: a ground surface (only particles below it are kept:
      // a slope) and a bottom (only particles above it: water standing on a slope).
      const std::optional<PiecewiseLinear> surface = block_profile<D>(b, "surface", lo, hi, dx);
      const std::optional<PiecewiseLinear> bottom = block_profile<D>(b, "bottom", lo, hi, dx);
      b.done();
      blocks.push_back({lo, hi, b, phases.size()});
      if (!world.placed) {
        // Unplaced, a block is held to the domain by its corners.
        for (int d = 0; d < D; ++d)
          if (sim.control.check_domain &&
              (lo[d] < sim.control.domain_min[d] || hi[d] > sim.control.domain_max[d]))
            b.fail("max", "the block reaches outside the domain; enlarge domain or move it");
        continue;
      }
      for (const auto& x : lattice_box<D>(lo, hi, dx)) {
        double top = hi[D - 1];
        if (surface) {
          top = std::min(top, surface->at(x[0]));
          if (x[D - 1] > top) continue;
        }
        // Strictly above a bottom, so that a point on a shared slope line goes to the slope only.
        if (bottom && x[D - 1] <= bottom->at(x[0]) + 1e-6 * dx) continue;
        if (head) top = head->at(x[D - 1]);
        e.placed.push_back({x, v, top, pressure});
      }
    }
    pc.done();
    names.push_back(name);
    phases.push_back(std::move(e));
  }

  // Walls: particles from geometry, behaviour from the wall registry. A wall is one layer for
  // each layer it holds (the first keeps the wall's name, the others '<wall>_<layer>'), and
  // carves the blocks of those layers only: a screen that holds the soil lets the water through.
  struct Thin {
    std::string name;
    std::vector<std::pair<std::string, std::size_t>> fluids;  // counter name, fluid layer
    std::vector<std::pair<Vec<2>, Vec<2>>> segments;
  };
  std::vector<Thin> thin_walls;
  std::vector<std::map<std::string, std::size_t>> wall_layers;
  for (const auto& wc : root.list("walls")) {
    const std::string name = wc.string("name");
    check_name<D>(wc, "name", name);
    if (!taken.insert(name).second) wc.fail("name", "two layers named '" + name + "'");
    const std::string model = wc.string("model", "dummy");
    if (!reg.walls.contains(model)) wc.fail("model", reg.walls.unknown_message(model));
    // A box's rows: by default enough for a particle at its face to find the whole support.
    const double support = kernel_support(world.kernel);
    const int full_rows = std::max(3, static_cast<int>(std::ceil(support / dx - 0.5 - 1e-9)));
    const int layers = wc.integer("layers", full_rows, Range::closed(1, 20));
    if (wc.has("box") && layers < rows_for_support(support, dx))
      wc.fail("layers", thickness_message(layers, support, dx, rows_for_support(support, dx)));
    const int refinement = wc.integer("refinement", 1, Range::closed(1, 4));
    const std::vector<std::size_t> held = held_layers(wc, names);
    // A wall particle per held layer, each with a normal and a few fields its model declares.
    ParticleSet<D> bare;
    bare.add_vector("normal");
    bare.add_tensor("stress");
    const double wall_bytes = static_cast<double>(held.size()) * run_bytes_per_particle(bare);
    const Geometry<D> geo =
        wall_geometry<D>(wc, dx, layers, refinement, max_particles, memory, wall_bytes, support);
    std::map<std::string, std::size_t> made;
    Thin thin{name, {}, geo.segments};
    for (std::size_t k = 0; k < held.size(); ++k) {
      PhaseEntry& owner = phases[held[k]];
      const std::string suffix = k == 0 ? "" : "_" + owner.name;
      const std::string layer_name = name + suffix;
      if (k > 0 && !taken.insert(layer_name).second)
        wc.fail("name", "two layers named '" + layer_name + "'");
      const std::size_t l = world.add_layer(layer_name, false);
      auto& L = world.layers[l];
      L.add_vector("normal");
      const double rho_wall = owner.phase->wall_density();
      for (const auto& p : world.placed ? geo.points : std::vector<WallPoint<D>>{}) {
        L.push_back(p.x, Vec<D>::Zero(), rho_wall * geo.volume_fraction * std::pow(dx, D),
                    rho_wall);
        L.vector("normal").back() = p.normal;
        owner.wall_points.push_back(p.x);
      }
      WallContext<D> ctx{sim, l, owner.phase->fluid(), owner.phase->solid(), dx};
      reg.walls.create(model, wc, ctx);
      made[owner.name] = l;
      // A thin wall counts the particles of the fluids it holds that cross it.
      if (owner.phase->fluid())
        thin.fluids.emplace_back(name + suffix + "_crossings", owner.phase->layer());
    }
    wc.done();
    wall_layers.push_back(made);
    if (!geo.segments.empty()) thin_walls.push_back(std::move(thin));
  }

  // Couplings: each joins the layers it names; those it lets overlap may share space.
  std::vector<std::unique_ptr<Component<D>>> couplings;
  std::set<std::pair<std::size_t, std::size_t>> may_overlap;
  for (const auto& cc : root.list("couplings")) {
    const std::string model = cc.string("model");
    if (!reg.couplings.contains(model)) cc.fail("model", reg.couplings.unknown_message(model));
    cc.string("name", model);
    CouplingContext<D> ctx{world, {}, wall_layers, reg.seepage_laws, reg.retention_laws};
    std::vector<std::size_t> joined;
    for (const auto& layer : cc.words("between")) {
      joined.push_back(phase_named(cc, "between", layer, names));
      ctx.between.push_back(phases[joined.back()].phase.get());
    }
    couplings.push_back(reg.couplings.create(model, cc, ctx));
    cc.done();
    if (ctx.overlapping)
      for (std::size_t a : joined)
        for (std::size_t b : joined) may_overlap.insert({a, b});
  }

  // Blocks of one layer never overlap, nor those of layers no coupling lets share space.
  for (std::size_t k = 0; k < blocks.size(); ++k)
    for (std::size_t m = 0; m < k; ++m) {
      const Block &a = blocks[k], &b = blocks[m];
      if (a.phase != b.phase && may_overlap.count({a.phase, b.phase})) continue;
      bool overlap = true;
      for (int d = 0; d < D; ++d)
        overlap = overlap && a.lo[d] < b.hi[d] - 1e-9 * dx && b.lo[d] < a.hi[d] - 1e-9 * dx;
      if (overlap)
        a.cfg.fail(
            "min",
            "this block overlaps an earlier block: particles would sit on top of each other");
    }

  // Each phase places what the walls left of its blocks, with its initial state.
  for (auto& e : phases) {
    if (!world.placed) {
      e.phase->place(world, {});
      continue;
    }
    const auto drop = carved<D>(e.placed, e.wall_points, dx);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < e.placed.size(); ++i)
      if (!drop[i]) e.placed[kept++] = e.placed[i];
    if (kept == 0)
      e.cfg.fail("blocks", "no particle of layer '" + e.name + "' is left outside the walls");
    e.placed.resize(kept);
    e.phase->place(world, e.placed);
    e.placed = {};
  }
  // Loads act on the placed particles of a layer.
  std::vector<std::unique_ptr<Component<D>>> loads;
  std::set<std::string> load_names;
  for (const auto& lc : root.list("loads")) {
    const std::string name = lc.string("name");
    check_name<D>(lc, "name", name);
    if (!load_names.insert(name).second) lc.fail("name", "two loads named '" + name + "'");
    const std::string model = lc.string("model");
    if (!reg.loads.contains(model)) lc.fail("model", reg.loads.unknown_message(model));
    loads.push_back(reg.loads.create(model, lc, world));
    lc.done();
  }
  // Flow boundaries act on a fluid layer's particles between steps (a held reservoir level).
  std::vector<std::unique_ptr<Component<D>>> boundaries;
  for (const auto& bc : root.list("boundaries")) {
    const std::string name = bc.string("name");
    check_name<D>(bc, "name", name);
    if (!load_names.insert(name).second)
      bc.fail("name", "two loads or boundaries named '" + name + "'");
    const std::string model = bc.string("model");
    if (!reg.boundaries.contains(model)) bc.fail("model", reg.boundaries.unknown_message(model));
    PhaseEntry& e = phases[phase_named(bc, "layer", bc.string("layer"), names)];
    if (!e.phase->fluid()) bc.fail("layer", "layer '" + e.name + "' is not a fluid");
    FlowBoundaryContext<D> ctx{world, e.phase->layer()};
    auto made = reg.boundaries.create(model, bc, ctx);
    const FlowBoundary<D>* fb = made.get();
    for (const auto& [key, value] : fb->totals())
      cs->counters.push_back({name + "_" + key, [fb, k = key] { return fb->totals().at(k); }});
    boundaries.push_back(std::move(made));
    bc.done();
  }
  // The walls' components are first in the list (their factories added them), then the
  // couplings, the loads, the flow boundaries, the phases and the crossing monitors of thin walls
  // (a leak through a sheet pile).
  for (auto& c : couplings) sim.components.push_back(std::move(c));
  for (auto& c : loads) sim.components.push_back(std::move(c));
  for (auto& c : boundaries) sim.components.push_back(std::move(c));
  for (auto& e : phases) sim.components.push_back(std::move(e.phase));
  if constexpr (D == 2) {
    for (const auto& t : thin_walls)
      for (const auto& [counter, layer] : t.fluids) {
        auto mon = std::make_unique<CrossingMonitor>(t.name, layer, t.segments);
        const CrossingMonitor* m = mon.get();
        cs->counters.push_back({counter, [m] { return static_cast<double>(m->crossings()); }});
        sim.components.push_back(std::move(mon));
      }
  }

  if (sim.control.check_domain)
    for (const auto& L : world.layers)
      for (std::size_t i = 0; i < L.size(); ++i)
        for (int d = 0; d < D; ++d)
          if (L.x[i][d] < sim.control.domain_min[d] || L.x[i][d] > sim.control.domain_max[d] ||
              (world.periodic.axis[d] && L.x[i][d] >= sim.control.domain_max[d])) {
            std::ostringstream os;
            os << "layer '" << L.name() << "' has a particle at (" << L.x[i].transpose()
               << ") outside the domain"
               << (world.periodic.axis[d] ? " (its periodic axis takes [min, max))" : "")
               << "; enlarge domain or move the geometry";
            root.fail("domain", os.str());
          }

  std::set<std::string> probe_names;
  for (const auto& pc : root.list("probes")) {
    const std::string name = pc.string("name");
    check_name<D>(pc, "name", name);
    if (!probe_names.insert(name).second) pc.fail("name", "two probes named '" + name + "'");
    const std::string model = pc.string("model");
    if (model == "front" && !reg.probes.contains(model))
      pc.fail("model",
              "the probe 'front' is now 'furthest_particle' (the single furthest particle, a "
              "water front); a deposit's run-out is 'mass_front' or 'deposit_front'");
    if (!reg.probes.contains(model)) pc.fail("model", reg.probes.unknown_message(model));
    cs->probes.push_back(reg.probes.create(model, pc, world));
    pc.done();
  }
  const std::vector<std::string> pnames(probe_names.begin(), probe_names.end());
  for (const auto& rc : root.list("results")) {
    const std::string model = rc.string("model");
    if (!reg.results.contains(model)) rc.fail("model", reg.results.unknown_message(model));
    cs->results.push_back(reg.results.create(model, rc, pnames));
    rc.done();
  }
  root.done();
  if (world.placed && world.particle_count() == 0) root.fail_here("the case has no particles");
  try {
    sim.schedule();
  } catch (const ScheduleError& e) {
    root.fail_here(std::string("the step's stages cannot be ordered: ") + e.what());
  }
  // With every layer's fields declared, the estimate is made of what was built.
  cs->planned_particles = memory.particles;
  cs->memory_estimate = world.placed ? run_memory_bytes(world.layers) : memory.bytes;
  if (world.placed && cs->memory_estimate > memory.available) {
    MemoryBudget built{memory.available, 0.0, 0.0};
    built.add(parts, "dx", static_cast<double>(world.particle_count()),
              cs->memory_estimate / static_cast<double>(world.particle_count()));
  }
  cs->options.case_name = cs->name;
  cs->options.case_text = case_text(root);
  cs->options.resolved_text = resolved_text(root);
  return cs;
}

template std::unique_ptr<Case<2>> build_case<2>(const Config&, const Registries<2>&,
                                                const BuildOptions&);
template std::unique_ptr<Case<3>> build_case<3>(const Config&, const Registries<3>&,
                                                const BuildOptions&);

}  // namespace geosph
