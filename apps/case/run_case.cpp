#include "apps/case/run_case.hpp"

#include <omp.h>

#include <filesystem>
#include <sstream>

#include "apps/case/case_builder.hpp"
#include "apps/case/plugins.hpp"
#include "apps/case/strength_reduction.hpp"
#include "core/io/atomic_file.hpp"

namespace geosph {

template <int D>
const Registries<D>& builtin_registries() {
  static const Registries<D> r = [] {
    Registries<D> x;
    register_builtins<D>(x);
    return x;
  }();
  return r;
}
template const Registries<2>& builtin_registries<2>();
template const Registries<3>& builtin_registries<3>();

namespace {

template <int D>
CaseOutcome run_dim(const Config& root, const CaseRequest& rq) {
  if (root.has("strength_reduction")) read_strength_reduction(root);  // the driver's keys, checked
  const Registries<D> registries = case_registries<D>(root, builtin_registries<D>());
  auto cs = build_case<D>(root, registries);
  CaseOutcome out;
  out.name = cs->name;
  out.out_dir =
      rq.out_dir.empty() ? (std::filesystem::path("out") / cs->name).string() : rq.out_dir;
  cs->options.out_dir = out.out_dir;
  cs->options.quiet = rq.quiet;
  cs->options.restart_file = rq.restart;
  std::filesystem::create_directories(out.out_dir);
  write_text_atomically(
      (std::filesystem::path(out.out_dir) / (cs->name + ".resolved.yaml")).string(),
      cs->options.resolved_text);
  Runner<D> runner(cs->sim, cs->probes, cs->options);
  out.report = runner.run();
  const auto& rep = out.report;
  JsonObject results;
  for (std::size_t k = 0; k < rep.series.names.size(); ++k) {
    const double v = rep.series.values[k].empty() ? NAN : rep.series.values[k].back();
    out.results[rep.series.names[k]] = v;
  }
  for (const auto& r : cs->results) out.results[r->name()] = r->evaluate(rep.series);
  for (const auto& c : cs->counters) out.results[c.name] = c.value();
  for (const auto& [k, v] : out.results) results.set(k, v);
  auto& s = out.summary;
  s.set("case", cs->name);
  s.set("dimension", static_cast<double>(D));
  s.set("particles", static_cast<double>(rep.particles));
  s.set("steps", static_cast<double>(rep.steps));
  s.set("end_time", cs->sim.world.t);
  s.set("wall_seconds", rep.wall_seconds);
  s.set("particle_steps_per_second",
        rep.wall_seconds > 0
            ? static_cast<double>(rep.particles) * rep.steps_this_run / rep.wall_seconds
            : 0.0);
  s.set("steps_this_run", static_cast<double>(rep.steps_this_run));
  s.set("last_checkpoint", rep.last_checkpoint);
  if (!rq.restart.empty()) s.set("restarted_from", rq.restart);
  s.set("threads", static_cast<double>(omp_get_max_threads()));
  s.set("frames", static_cast<double>(rep.frames));
  s.set("results", results);
  write_text_atomically((std::filesystem::path(out.out_dir) / "summary.json").string(),
                        s.str() + "\n");
  return out;
}

}  // namespace

namespace {
template <int D>
std::string stages_of(const Config& root) {
  // build_case has ordered the stages already (an error there is a case error).
  auto cs = build_case<D>(root, case_registries<D>(root, builtin_registries<D>()));
  std::string out = describe(cs->sim.schedule());
  out += "time scheme: " + cs->sim.scheme->name() + "; the time levels it steps:\n";
  for (const auto& line : cs->sim.integrator().describe()) out += "   " + line + "\n";
  return out;
}
}  // namespace

std::string check_case(const std::string& file, const std::vector<std::string>& overrides) {
  const Config root = Config::load_file(file, overrides);
  if (root.has("strength_reduction")) read_strength_reduction(root);
  return case_dimension(root) == 2 ? stages_of<2>(root) : stages_of<3>(root);
}

CaseOutcome run_case(const CaseRequest& rq) {
  if (rq.threads > 0) omp_set_num_threads(rq.threads);
  const Config root = Config::load_file(rq.file, rq.overrides);
  if (root.has("strength_reduction") && !rq.single_run) {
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
  describe(os, r.seepage_laws);
  describe(os, r.probes);
  describe(os, r.results);
  return os.str();
}

}  // namespace geosph
