#include "apps/case/strength_reduction.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "apps/case/case_builder.hpp"
#include "apps/case/plugins.hpp"
#include "apps/case/run_built.hpp"
#include "core/run/io/atomic_file.hpp"
#include "phases/soil/soil_phase.hpp"

namespace geosph {

StrengthReductionSpec read_strength_reduction(const Config& root) {
  StrengthReductionSpec s;
  const Config sr = root.child("strength_reduction");
  const Config f = sr.child("factors");
  const double from = f.number("from", Range::positive());
  const double to = f.number("to", Range::positive());
  const double step = f.number("step", 0.05, Range::positive());
  f.done();
  if (!(to >= from)) sr.fail("factors", "to must not be below from");
  if ((to - from) / step > 1000) sr.fail("factors", "more than 1000 factors; raise step");
  for (int k = 0; from + k * step <= to + 1e-9 * step; ++k) s.factors.push_back(from + k * step);
  s.probe = sr.string("probe");
  s.growth_limit = sr.number("growth_limit", 0.01, Range::positive());
  s.window = sr.number("window", 0.25, Range::open(0.0, 1.0));
  s.displacement_limit = sr.number("displacement_limit", 1e300, Range::positive());
  // The soil layer whose strength is reduced: the one the section names, or the case's only one.
  s.layer = section_layer(sr, root, "layer", "soil");
  sr.done();
  bool found = false;
  std::vector<std::string> names;
  for (const auto& p : root.list("probes")) {
    names.push_back(p.string("name"));
    if (names.back() == s.probe) found = found || p.string("model") == "displacement";
  }
  if (!found)
    sr.fail("probe",
            "needs the name of a displacement probe of this case ('" + s.probe + "' is not one)");
  return s;
}

double displacement_growth(const std::vector<double>& t, const std::vector<double>& u,
                           double window) {
  if (t.empty()) return 0.0;
  const double t_start = t.back() - window * (t.back() - t.front());
  std::size_t k = 0;
  while (k + 1 < t.size() && t[k] < t_start) ++k;
  return u.back() - u[k];
}

bool displacement_unbounded(const std::vector<double>& t, const std::vector<double>& u,
                            const StrengthReductionSpec& spec) {
  if (t.empty()) return false;
  return displacement_growth(t, u, spec.window) > spec.growth_limit ||
         u.back() > spec.displacement_limit;
}

namespace {

// The soil phase the sweep reduces, with a law that can be reduced (else a case error at the
// law's key).
template <int D>
SoilPhase<D>& reducible_soil(Case<D>& cs, const Config& root, const std::string& layer) {
  const std::size_t l = cs.sim.world.layer_index(layer);
  SoilPhase<D>* soil = nullptr;
  for (auto& c : cs.sim.components)
    if (auto* s = dynamic_cast<SoilPhase<D>*>(c.get()); s && s->layer() == l) soil = s;
  if (!soil) throw std::logic_error("no soil phase for layer '" + layer + "'");
  if (!soil->law().strength_reduced(1.0))
    for (const auto& p : root.list("phases"))
      if ((p.has("name") ? p.string("name") : std::string("soil")) == layer)
        p.child("law").fail("model", "law '" + p.child("law").string("model") +
                                         "' has no strength to reduce (strength reduction needs "
                                         "a law that gives a strength-reduced copy)");
  return *soil;
}

template <int D>
CaseOutcome sweep(const CaseRequest& rq, const Config& root, const StrengthReductionSpec& spec) {
  const Registries<D> registries = case_registries<D>(root, builtin_registries<D>());
  const std::string name = root.string("name");
  CaseOutcome out;
  out.name = name;
  out.out_dir = rq.out_dir.empty() ? (std::filesystem::path("out") / name).string() : rq.out_dir;
  const OutputFolder folder(out.out_dir, name, output_folder_use(rq));
  std::vector<double> srf, displacement, growth, failed;
  double fos = NAN, wall = 0.0, steps = 0.0, particles = 0.0;
  JsonObject at_failure;  // the results of the run at the factor of safety
  std::ostringstream csv;
  bool header = false;
  for (const double factor : spec.factors) {
    auto cs = build_case<D>(root, registries);
    SoilPhase<D>& soil = reducible_soil<D>(*cs, root, spec.layer);
    auto reduced = soil.law().strength_reduced(factor);
    const auto strength = reduced->strength();
    soil.set_law(std::move(reduced));
    std::ostringstream tag, note;
    tag << std::fixed << std::setprecision(2) << factor;
    note << std::setprecision(17) << "# strength reduction: SRF " << factor << ", layer "
         << spec.layer;
    for (const auto& [k, v] : strength) note << ", " << k << " " << v;
    cs->options.resolved_text += note.str() + "\n";
    if (!header) {
      csv << "srf";
      for (const auto& [k, v] : strength) csv << "," << k;
      csv << ",displacement,growth,failed\n";
      header = true;
    }
    CaseRequest one = rq;
    one.quiet = true;
    one.out_dir = (std::filesystem::path(out.out_dir) / ("srf_" + tag.str())).string();
    const CaseOutcome r = run_built_case<D>(*cs, one);
    const auto& series = r.report.series;
    const auto& u = series.of(spec.probe);
    const auto& t = series.t;
    const double g = displacement_growth(t, u, spec.window);  // the growth the decision uses
    const bool fails = displacement_unbounded(t, u, spec);
    srf.push_back(factor);
    displacement.push_back(u.back());
    growth.push_back(g);
    failed.push_back(fails ? 1.0 : 0.0);
    wall += r.report.wall_seconds;
    steps += static_cast<double>(r.report.steps_this_run);
    particles = static_cast<double>(r.report.particles);
    csv << tag.str() << std::setprecision(10);
    for (const auto& [k, v] : strength) csv << "," << v;
    csv << "," << u.back() << "," << g << "," << (fails ? 1 : 0) << "\n";
    write_text_atomically((std::filesystem::path(out.out_dir) / "strength_reduction.csv").string(),
                          csv.str());
    if (!rq.quiet) {
      std::string values;
      for (const auto& [k, v] : strength) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%s = %.6g, ", k.c_str(), v);
        values += buf;
      }
      std::printf("SRF %s: %s%s = %.4g m (grew %.3g m over the last %.0f %%): %s\n",
                  tag.str().c_str(), values.c_str(), spec.probe.c_str(), u.back(), g,
                  100.0 * spec.window, fails ? "fails" : "stable");
    }
    if (fails) {
      fos = factor;
      for (const auto& [k, v] : r.results) {
        at_failure.set(k, v);
        out.results["at_factor_of_safety." + k] = v;
      }
      break;
    }
  }

  JsonObject results;
  results.set("factor_of_safety", fos);
  results.set_list("srf", srf);
  results.set_list("displacement", displacement);
  results.set_list("displacement_growth", growth);
  results.set_list("failed", failed);
  if (std::isfinite(fos)) results.set("at_factor_of_safety", at_failure);
  out.results["factor_of_safety"] = fos;
  auto& s = out.summary;
  s.set("case", name);
  s.set("run_id", folder.run_id());
  s.set("mode", "strength_reduction");
  s.set("particles", particles);
  s.set("steps", steps);
  s.set("wall_seconds", wall);
  s.set("particle_steps_per_second", wall > 0 ? particles * steps / wall : 0.0);
  s.set("probe", spec.probe);
  if (!std::isfinite(fos))
    s.set("note", "no factor up to " + std::to_string(spec.factors.back()) +
                      " failed: the factor of safety is larger");
  s.set("results", results);
  write_text_atomically((std::filesystem::path(out.out_dir) / "summary.json").string(),
                        s.str() + "\n");
  return out;
}

template <int D>
void check_dim(const Config& root, const StrengthReductionSpec& spec) {
  // Unplaced: the sweep's keys and its soil layer need no particles (check_case places them).
  auto cs =
      build_case<D>(root, case_registries<D>(root, builtin_registries<D>()), BuildOptions{false});
  reducible_soil<D>(*cs, root, spec.layer);
}

}  // namespace

void check_strength_reduction(const Config& root) {
  const StrengthReductionSpec spec = read_strength_reduction(root);
  if (case_dimension(root) == 2)
    check_dim<2>(root, spec);
  else
    check_dim<3>(root, spec);
}

CaseOutcome run_strength_reduction(const CaseRequest& rq, const Config& root) {
  const StrengthReductionSpec spec = read_strength_reduction(root);
  return case_dimension(root) == 2 ? sweep<2>(rq, root, spec) : sweep<3>(rq, root, spec);
}

}  // namespace geosph
