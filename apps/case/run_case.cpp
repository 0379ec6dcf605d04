#include "apps/case/run_case.hpp"

#include <omp.h>

#include <filesystem>
#include <sstream>

#include "apps/case/case_builder.hpp"
#include "apps/case/plugins.hpp"
#include "apps/case/run_built.hpp"
#include "apps/case/strength_reduction.hpp"
#include "apps/rainfall_slope/rainfall_slope.hpp"
#include "apps/seepage_failure/seepage_failure.hpp"
#include "core/run/io/atomic_file.hpp"
#include "core/run/memory.hpp"
#ifdef GEOSPH_MPI
#include "core/distributed/mpi_distribution.hpp"
#endif

namespace geosph {

namespace {

template <int D>
CaseOutcome run_dim(const Config& root, const CaseRequest& rq) {
  const Registries<D> registries = case_registries<D>(root, builtin_registries<D>());
  auto cs = build_case<D>(root, registries);
#ifdef GEOSPH_MPI
  cs->sim.world.distribution = make_mpi_distribution<D>(BalanceOptions{cs->imbalance});
#endif
  return run_built_case<D>(*cs, rq);
}

}  // namespace

namespace {
// A check places the particles of a case up to this many (a few seconds, a few hundred MB);
// a larger case is checked key by key and its particles left to the run.
constexpr double kCheckPlacesAtMost = 2e6;

template <int D>
CaseCheck check_built(const Config& root) {
  // build_case has ordered the stages already (an error there is a case error). An unplaced
  // build first: it reads every key, and counts and sizes the particles without making them.
  const auto& registries = case_registries<D>(root, builtin_registries<D>());
  auto cs = build_case<D>(root, registries, BuildOptions{false});
  const bool place = cs->planned_particles <= kCheckPlacesAtMost;
  if (place) cs = build_case<D>(root, registries);
  CaseCheck out;
  std::ostringstream size;
  size.precision(3);
  if (place)
    size << cs->sim.world.particle_count() << " particles in " << cs->sim.world.layers.size()
         << " layers";
  else
    size << "about " << cs->planned_particles << " particles in " << cs->sim.world.layers.size()
         << " layers, not placed (more than " << kCheckPlacesAtMost
         << "; the run places them, and checks then that the walls leave each layer some, the "
            "faces of loads and the domain)";
  size << "; a run takes about " << memory_size(cs->memory_estimate) << " (of "
       << memory_size(available_memory_bytes()) << " available)";
  out.size = size.str();
  out.stages = describe(cs->sim.schedule());
  out.stages += "time scheme: " + cs->sim.scheme->name() + "; the time levels it steps:\n";
  for (const auto& line : cs->sim.integrator().describe()) out.stages += "   " + line + "\n";
  return out;
}
}  // namespace

CaseCheck check_case(const std::string& file, const std::vector<std::string>& overrides,
                     bool load_plugins) {
  const Config root = Config::load_file(file, overrides);
  if (root.has("plugins") && !load_plugins)
    root.fail("plugins",
              "the case loads libraries, and a library runs code as it loads: geosph check "
              "loads them only when asked (--load-plugins)");
  if (root.has("strength_reduction")) check_strength_reduction(root);
  if (root.has("seepage_failure")) check_seepage_failure(root);
  if (root.has("rainfall_slope")) check_rainfall_slope(root);
  return case_dimension(root) == 2 ? check_built<2>(root) : check_built<3>(root);
}

CaseOutcome run_case(const CaseRequest& rq) {
  if (rq.threads > 0) omp_set_num_threads(rq.threads);
  const Config root = Config::load_file(rq.file, rq.overrides);
  if (rq.seepage_failure && !root.has("seepage_failure"))
    root.fail_here(
        "geosph seepage-failure needs a seepage_failure section (the pile, the two reservoirs, "
        "the flume; docs/USER_GUIDE.md, \"Seepage failure\")");
  if (rq.rainfall_slope) require_rainfall_slope(root);
#ifdef GEOSPH_MPI
  // Each of these drives runs of its own (a sweep, the app's states): one rank runs them.
  if (MpiSession::ranks() > 1)
    for (const char* driver : {"rainfall_slope", "seepage_failure", "strength_reduction"})
      if (root.has(driver))
        root.fail(driver, std::string("a ") + driver +
                              " case runs on one rank (a distributed run is one geosph run)");
#endif
  if (root.has("rainfall_slope")) {
    for (const char* other : {"seepage_failure", "strength_reduction"})
      if (root.has(other))
        root.fail("rainfall_slope", std::string("a case is a rainfall-slope analysis or a ") +
                                        other +
                                        " case, not both (the app's states run the "
                                        "strength reduction)");
    return run_rainfall_slope(rq, root);
  }
  if (root.has("seepage_failure")) {
    if (root.has("strength_reduction"))
      root.fail("seepage_failure",
                "a case is a strength-reduction sweep or a seepage-failure "
                "analysis, not both");
    return run_seepage_failure(rq, root);
  }
  if (root.has("strength_reduction")) {
    if (!rq.restart.empty())
      throw ConfigError(
          rq.file +
          ": --restart continues one run, and a strength-reduction case is a sweep of runs; "
          "run it again without --restart (each factor runs anew)");
    return run_strength_reduction(rq, root);
  }
  return case_dimension(root) == 2 ? run_dim<2>(root, rq) : run_dim<3>(root, rq);
}

namespace {
template <class R>
void describe(std::ostringstream& os, const R& reg) {
  os << "[" << reg.family() << "]\n";
  for (const auto& [key, e] : reg.entries()) {
    os << "  " << key << (e.description.empty() ? "" : "  -- " + e.description) << "\n";
    for (const auto& p : e.params) {
      using Kind = ParamSpec::Kind;
      os << "      " << p.name;
      switch (p.kind) {
        case Kind::number:
          os << " [" << p.unit << "]";
          break;
        case Kind::choice: {
          os << ": one of";
          for (std::size_t k = 0; k < p.choices.size(); ++k)
            os << (k ? " | " : " ") << p.choices[k];
          break;
        }
        case Kind::word:
          os << ": a name";
          break;
        case Kind::words:
          os << ": a list of names";
          break;
        case Kind::vector:
          os << ": " << p.count << " numbers [" << p.unit << "]";
          break;
        case Kind::table:
          os << ": a table";
          break;
      }
      if (p.required())
        os << ", required";
      else if (!p.default_text.empty())
        os << ", default " << p.default_text;
      else
        os << ", default " << p.default_value;
      if (!p.description.empty()) os << "  -- " << p.description;
      os << "\n";
    }
  }
}
}  // namespace

std::string describe_models(const std::vector<std::string>& plugins) {
  std::ostringstream os;
  Registries<2> r = builtin_registries<2>();
  for (const auto& lib : plugins) load_plugin<2>(resolve_plugin_path(lib, ""), r);
  describe(os, r.kernels);
  describe(os, r.time_schemes);
  describe(os, r.phases);
  describe(os, r.couplings);
  describe(os, r.eos);
  describe(os, r.soil_models);
  describe(os, r.walls);
  describe(os, r.loads);
  describe(os, r.boundaries);
  describe(os, r.seepage_laws);
  describe(os, r.retention_laws);
  describe(os, r.probes);
  describe(os, r.results);
  return os.str();
}

}  // namespace geosph
