#include "apps/seepage_failure/embankment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "apps/case/case_builder.hpp"
#include "apps/case/plugins.hpp"
#include "apps/case/run_built.hpp"
#include "apps/seepage_failure/seepage_failure.hpp"
#include "core/run/io/atomic_file.hpp"
#include "core/run/probes/probes.hpp"

namespace geosph {

namespace {

std::string station_probe(std::size_t k) {
  return "phreatic_line_" + std::to_string(k);
}
constexpr const char* kDischarge = "embankment_discharge";

}  // namespace

EmbankmentSpec read_embankment(const Config& root) {
  EmbankmentSpec s;
  const Config sf = root.child("seepage_failure");
  if (case_dimension(root) != 2)
    sf.fail_here("the seepage-failure app analyses a 2D section (dimension: 2)");
  s.soil = section_layer(sf, root, "soil", "soil");
  s.water = section_layer(sf, root, "water", "water");
  s.dx = root.child("particles").number("dx", Range::positive());

  // The section: the soil layer's first block, its ground profile (or its top) over its bottom.
  const auto soil = case_entry(root, "phases", s.soil);
  const Config block = soil->list("blocks").front();
  const auto lo = block.numbers("min", 2), hi = block.numbers("max", 2);
  EmbankmentSection& e = s.section;
  e.base = lo[1];
  if (block.has("surface")) {
    for (const auto& p : block.table("surface", 2)) {
      const double x = std::clamp(p[0], lo[0], hi[0]);
      if (!e.surface.empty() && x <= e.surface.back()[0]) continue;
      e.surface.push_back({x, std::min(p[1], hi[1])});
    }
  } else {
    e.surface = {{lo[0], hi[1]}, {hi[0], hi[1]}};
  }

  // The upstream level: a reservoir boundary holding one level.
  const std::string up = sf.string("upstream");
  const auto reservoir = case_entry(root, "boundaries", up);
  if (!reservoir || !reservoir->has("model") || reservoir->string("model") != "reservoir")
    sf.fail("upstream", "no reservoir boundary named '" + up + "' (the section reads its level)");
  if (!reservoir->node()["level"].IsScalar())
    sf.fail("upstream", "reservoir '" + up +
                            "' follows a level table; the embankment's steady line needs one "
                            "held level");
  e.upstream_level = reservoir->number("level");

  const Config em = sf.child("embankment");
  s.stations = em.numbers("stations", 0);
  for (double x : s.stations)
    if (!(x > e.surface.front()[0] && x < e.surface.back()[0]))
      em.fail("stations", "each station must lie inside the section, between its ends");
  e.downstream_level = em.number("tailwater", e.base);
  s.band = em.number("band", 2.0 * s.dx, Range::non_negative());
  em.done();
  s.time_scale = sf.number("time_scale", 1.0, Range::positive());
  s.steady_band = sf.number("steady_band", 0.5 * s.dx, Range::positive());
  s.final_window = sf.number("final_window", Range::positive());
  s.flow_net_spacing = sf.number("flow_net_spacing", s.dx / 4.0, Range::positive());
  sf.done();
  // The soil's conductivity, where the case's coupling gives one (Darcy's law).
  for (const auto& c : root.list("couplings"))
    if (c.has("law") && c.child("law").has("hydraulic_conductivity"))
      s.conductivity = c.child("law").number("hydraulic_conductivity");
  return s;
}

double final_mean(const std::vector<double>& t, const std::vector<double>& v, double window) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t.back() - window) sum += v[k], ++count;
  return count > 0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

SteadyLine steady_line(const std::vector<double>& t, const std::vector<std::vector<double>>& at,
                       double final_window, double band) {
  SteadyLine out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.steady_time = nan;
  if (t.empty()) {
    out.line.assign(at.size(), nan);
    return out;
  }
  std::size_t first_steady = 0;  // every station stayed in its band from this sample on
  for (const auto& v : at) {
    const double end = final_mean(t, v, final_window);
    out.line.push_back(end);
    std::size_t after = t.size();
    for (std::size_t k = t.size(); k-- > 0;) {
      if (!(std::fabs(v[k] - end) <= band)) break;  // NaN: no water there yet
      after = k;
    }
    first_steady = std::max(first_steady, after);
  }
  if (first_steady < t.size()) out.steady_time = t[first_steady];
  return out;
}

namespace {

// The flow net of the section (or only its checks); a section the grid cannot take is an error
// at the case's section.
PhreaticLine solve_or_fail(const Config& root, const EmbankmentSpec& s, bool solve = true) {
  try {
    if (solve) return solve_phreatic_line(s.section, s.flow_net_spacing);
    check_phreatic_section(s.section, s.flow_net_spacing);
    return {};
  } catch (const std::invalid_argument& e) {
    root.child("seepage_failure").fail("embankment", e.what());
  }
}

void add_probes(Case<2>& cs, const EmbankmentSpec& s) {
  const auto& w = cs.sim.world;
  const std::size_t water = w.layer_index(s.water), soil = w.layer_index(s.soil);
  for (const auto& p : cs.probes)
    if (p->name().rfind("phreatic_line_", 0) == 0 || p->name() == kDischarge)
      throw ConfigError("the seepage-failure app adds a probe named '" + p->name() +
                        "': give the case's own probe another name");
  for (std::size_t k = 0; k < s.stations.size(); ++k)
    cs.probes.push_back(std::make_unique<SurfaceHeightProbe<2>>(
        station_probe(k), water, Vec<1>(s.stations[k]), s.band, s.dx));
  // The discharge through the section under the crest's middle, two spacings either side.
  const double x = s.section.crest(), top = s.section.top();
  cs.probes.push_back(
      std::make_unique<DarcyFluxProbe<2>>(kDischarge, water, Vec<2>(x - 2.0 * s.dx, s.section.base),
                                          Vec<2>(x + 2.0 * s.dx, top + s.dx), soil, 0, true));
}

// The run's line from the stations' probes.
SteadyLine run_line(const ProbeSeries& series, const EmbankmentSpec& s) {
  std::vector<std::vector<double>> at;
  for (std::size_t k = 0; k < s.stations.size(); ++k) at.push_back(series.of(station_probe(k)));
  return steady_line(series.t, at, s.final_window, s.steady_band);
}

JsonObject analyse(const SteadyLine& run, double discharge, const EmbankmentSpec& s,
                   const PhreaticLine& net, std::map<std::string, double>& results, bool quiet) {
  std::vector<double> reference, error;
  double worst = 0.0;
  for (std::size_t k = 0; k < s.stations.size(); ++k) {
    reference.push_back(net.height_at(s.stations[k]));
    error.push_back(run.line[k] - reference.back());
    worst = std::isnan(error.back()) ? error.back() : std::max(worst, std::fabs(error.back()));
  }
  JsonObject r;
  r.set("mode", "embankment_seepage");
  r.set_list("stations", s.stations);
  r.set_list("phreatic_line", run.line);
  r.set_list("flow_net_line", reference);
  r.set_list("line_error", error);
  r.set("largest_line_error", worst);
  r.set("largest_line_error_spacings", worst / s.dx);
  r.set("steady_time", run.steady_time);
  r.set("time_scale", s.time_scale);
  r.set("time_to_steady_state", run.steady_time * s.time_scale);
  const double expected = s.conductivity * net.discharge;  // NaN without a Darcy k
  r.set("discharge", discharge);
  r.set("flow_net_discharge", expected);
  r.set("discharge_ratio", discharge / expected);
  JsonObject fn;
  fn.set("spacing", net.spacing);
  fn.set("discharge_per_conductivity", net.discharge);
  fn.set("exit_height", net.exit_height);
  fn.set("iterations", static_cast<double>(net.iterations));
  r.set("flow_net", fn);
  results["seepage_failure.largest_line_error"] = worst;
  results["seepage_failure.time_to_steady_state"] = run.steady_time * s.time_scale;
  results["seepage_failure.discharge_ratio"] = discharge / expected;
  if (quiet) return r;
  std::printf("embankment seepage: the phreatic line at the end against the flow net's (m):\n");
  for (std::size_t k = 0; k < s.stations.size(); ++k)
    std::printf("  x = %.4g: %.4f against %.4f (%+.4f)\n", s.stations[k], run.line[k], reference[k],
                error[k]);
  std::printf(
      "largest difference %.4g m (%.3g dx); steady from t = %.4g s (%.4g s at the time "
      "scale %g)\n",
      worst, worst / s.dx, run.steady_time, run.steady_time * s.time_scale, s.time_scale);
  std::printf("discharge under the crest %.4g m^2/s against the flow net's %.4g (ratio %.4f)\n",
              discharge, expected, discharge / expected);
  return r;
}

std::string line_csv(const EmbankmentSpec& s, const std::vector<double>& run,
                     const PhreaticLine& net) {
  std::ostringstream out;
  out.precision(9);
  out << "x,phreatic_line,flow_net_line\n";
  for (std::size_t k = 0; k < s.stations.size(); ++k)
    out << s.stations[k] << ',' << run[k] << ',' << net.height_at(s.stations[k]) << '\n';
  return out.str();
}

}  // namespace

// The section's checks; the solve waits for the run.
void check_embankment(const Config& root) {
  solve_or_fail(root, read_embankment(root), false);
}

CaseOutcome run_embankment(const CaseRequest& rq, const Config& root) {
  const EmbankmentSpec s = read_embankment(root);
  const PhreaticLine net = solve_or_fail(root, s);  // a bad section fails before the build
  const Registries<2> registries = case_registries<2>(root, builtin_registries<2>());
  auto cs = build_case<2>(root, registries);
  add_probes(*cs, s);
  const std::filesystem::path dir = rq.out_dir.empty() ? std::filesystem::path("out") / cs->name
                                                       : std::filesystem::path(rq.out_dir);
  // The app's results from the probe series, beside the run's outputs.
  auto report = [&](const ProbeSeries& series, JsonObject& summary,
                    std::map<std::string, double>& results) {
    const SteadyLine run = run_line(series, s);
    const double discharge = final_mean(series.t, series.of(kDischarge), s.final_window);
    summary.set("mode", "seepage_failure");
    summary.set("seepage_failure", analyse(run, discharge, s, net, results, rq.quiet));
    write_text_atomically((dir / "flow_net.csv").string(), net.csv());
    write_text_atomically((dir / "phreatic_line.csv").string(), line_csv(s, run.line, net));
    write_text_atomically((dir / "summary.json").string(), summary.str() + "\n");
  };
  CaseOutcome out;
  try {
    out = run_built_case<2>(*cs, rq);
  } catch (const SimulationError& e) {
    // What the probes saw up to the stop is still the line of that time; the error goes on.
    std::map<std::string, double> results;
    JsonObject summary;
    summary.set("case", cs->name);
    summary.set("stopped", std::string(e.what()));
    report(read_probe_series((dir / "probes.csv").string()), summary, results);
    throw;
  }
  report(out.report.series, out.summary, out.results);
  return out;
}

}  // namespace geosph
