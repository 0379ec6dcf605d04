#include "apps/case/run_built.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <filesystem>
#include <optional>

#include "apps/case/wait_policy.hpp"
#include "core/run/io/atomic_file.hpp"
#include "core/run/io/output_folder.hpp"
#ifdef GEOSPH_MPI
#include "core/distributed/mpi_distribution.hpp"
#endif

namespace geosph {

template <int D>
CaseOutcome run_built_case(Case<D>& cs, const CaseRequest& rq) {
  CaseOutcome out;
  out.name = cs.name;
  out.out_dir = rq.out_dir.empty() ? (std::filesystem::path("out") / cs.name).string() : rq.out_dir;
  cs.options.out_dir = out.out_dir;
  cs.options.quiet = rq.quiet;
  cs.options.restart_file = rq.restart;
  cs.options.force = rq.force;
  // A distributed run's first rank owns the folder and writes every file.
  const bool root = !cs.sim.world.distribution || cs.sim.world.distribution->rank() == 0;
  std::optional<OutputFolder> folder;
  auto take_folder = [&] {
    folder.emplace(out.out_dir, cs.name, output_folder_use(rq));
    cs.options.run_id = folder->run_id();
    cs.options.resolved_text = "# run " + folder->run_id() + "\n" + cs.options.resolved_text;
    write_text_atomically(
        (std::filesystem::path(out.out_dir) / (cs.name + ".resolved.yaml")).string(),
        cs.options.resolved_text);
  };
#ifdef GEOSPH_MPI
  if (cs.sim.world.distribution)
    MpiSession::on_first_rank(take_folder);
  else
    take_folder();
#else
  take_folder();
#endif
  Runner<D> runner(cs.sim, cs.probes, cs.options);
  out.report = runner.run();
  JsonObject distribution;  // collective: every rank takes part
  if (cs.sim.world.distribution)
    for (const auto& [k, v] : cs.sim.world.distribution->statistics(cs.sim.world))
      distribution.set(k, v);
  if (!root) return out;
  const auto& rep = out.report;
  JsonObject results;
  for (std::size_t k = 0; k < rep.series.names.size(); ++k) {
    const double v = rep.series.values[k].empty() ? NAN : rep.series.values[k].back();
    out.results[rep.series.names[k]] = v;
  }
  for (const auto& r : cs.results) out.results[r->name()] = r->evaluate(rep.series);
  for (const auto& c : cs.counters) out.results[c.name] = c.value();
  for (const auto& [k, v] : out.results) results.set(k, v);
  auto& s = out.summary;
  s.set("case", cs.name);
  s.set("run_id", cs.options.run_id);
  if (cs.sim.world.distribution) s.set("distribution", distribution);
  s.set("dimension", static_cast<double>(D));
  s.set("particles", static_cast<double>(rep.particles));
  s.set("steps", static_cast<double>(rep.steps));
  s.set("end_time", cs.sim.world.t);
  s.set("wall_seconds", rep.wall_seconds);
  s.set("particle_steps_per_second",
        rep.wall_seconds > 0
            ? static_cast<double>(rep.particles) * rep.steps_this_run / rep.wall_seconds
            : 0.0);
  s.set("steps_this_run", static_cast<double>(rep.steps_this_run));
  s.set("last_checkpoint", rep.last_checkpoint);
  if (!rq.restart.empty()) s.set("restarted_from", rq.restart);
  if (!rep.forced_restart.empty()) s.set("restart_forced_past", rep.forced_restart);
  if (!rep.notes.empty()) {
    JsonObject notes;  // numbered, in the order they were given
    for (std::size_t k = 0; k < rep.notes.size(); ++k)
      notes.set(std::to_string(k + 1), rep.notes[k]);
    s.set("start_notes", notes);
  }
  s.set("threads", static_cast<double>(omp_get_max_threads()));
  s.set("omp_wait_policy", wait_policy());
  s.set("frames", static_cast<double>(rep.frames));
  // The estimate a case is admitted by, beside what the process took (its peak resident set).
  s.set("memory_estimate_bytes", cs.memory_estimate);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  s.set("peak_memory_bytes", static_cast<double>(usage.ru_maxrss) * 1024.0);
  s.set("results", results);
  try {
    write_text_atomically((std::filesystem::path(out.out_dir) / "summary.json").string(),
                          s.str() + "\n");
  } catch (const WriteError& e) {
    throw WriteError(std::string(e.what()) + "; the run reached its end; " +
                     (rep.last_checkpoint.empty()
                          ? "no checkpoint was written"
                          : "the last good checkpoint is " + rep.last_checkpoint));
  }
  return out;
}

template CaseOutcome run_built_case<2>(Case<2>&, const CaseRequest&);
template CaseOutcome run_built_case<3>(Case<3>&, const CaseRequest&);

}  // namespace geosph
