// geosph-bench: runs a case for a fixed number of steps with no output and prints one JSON line:
// particles, steps, wall seconds, particle-steps per second (all particles and the moving ones,
// per core too), neighbours per particle, ns per pair interaction and peak RSS; one line per
// thread count when given several.
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/case/case_builder.hpp"
#include "apps/case/wait_policy.hpp"
#ifdef GEOSPH_MPI
#include "core/distributed/mpi_distribution.hpp"
#endif

using namespace geosph;

namespace {

struct Run {
  double wall = 0.0, setup = 0.0, particles = 0.0, moving = 0.0, pairs = 0.0, t = 0.0;
  std::string name;
  std::string distribution;  // a distributed run's statistics, as JSON members
};

template <int D>
Run bench(const Config& root, int steps, bool count_pairs) {
  auto cs = build_case<D>(root, builtin_registries<D>());
  auto& sim = cs->sim;
  auto& w = sim.world;
#ifdef GEOSPH_MPI
  w.distribution = make_mpi_distribution<D>(BalanceOptions{cs->imbalance});
#endif
  const auto t0 = std::chrono::steady_clock::now();
  sim.initialize();
  const auto t1 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) sim.step();
  // The slowest rank's time (the others waited for it at the next exchange).
  const double wall = w.max_over_ranks(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
  Run r;
  r.name = cs->name;
  r.wall = wall;
  r.setup = std::chrono::duration<double>(t1 - t0).count();
  r.particles = static_cast<double>(w.particle_count());
  r.t = w.t;
  // Pair visits per step: every moving particle against each layer (what the loops walk).
  for (std::size_t l = 0; l < w.layers.size(); ++l) {
    if (!w.integrated[l]) continue;
    r.moving += static_cast<double>(w.layers[l].owned());
    if (!count_pairs) continue;
    for (std::size_t i = 0; i < w.layers[l].owned(); ++i)
      for (std::size_t src = 0; src < w.layers.size(); ++src)
        w.neighbours.visit(w.layers[l].x[i], src, w.layers[src].x,
                           [&](std::uint32_t, const Vec<D>&, double) { r.pairs += 1.0; });
  }
  if (w.distribution) {
    r.moving = w.distribution->sum(r.moving);
    r.pairs = w.distribution->sum(r.pairs);
    for (const auto& [k, v] : w.distribution->statistics(w))
      r.distribution += ", \"" + k + "\": " + std::to_string(v);
  }
  return r;
}

std::vector<int> thread_list(const std::string& text) {
  std::vector<int> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    out.push_back(std::stoi(text.substr(pos, comma - pos)));
    pos = comma + 1;
  }
  return out;
}

int usage() {
  std::fprintf(stderr,
               "usage: geosph-bench CASE.yaml [--steps N] [--threads N[,N...]] [--repeat N] "
               "[--set KEY=VALUE ...]\n");
  return 2;
}

}  // namespace

// With several thread counts and repeats the runs alternate (1, 2, 1, 2, ...) so that the load of
// a shared machine falls on all of them alike; each line reports the fastest of its repeats.
int main(int argc, char** argv) {
  geosph::start_with_passive_waits(argv);
#ifdef GEOSPH_MPI
  const MpiSession mpi(argc, argv);
  const bool print = MpiSession::rank() == 0;
  const int ranks = MpiSession::ranks();
#else
  const bool print = true;
  const int ranks = 1;
#endif
  std::string file;
  std::vector<std::string> overrides;
  int steps = 200, repeat = 1;
  std::vector<int> threads{1};
  try {
    for (int k = 1; k < argc; ++k) {
      const std::string a = argv[k];
      if (a == "--steps" && k + 1 < argc) {
        steps = std::stoi(argv[++k]);
      } else if (a == "--threads" && k + 1 < argc) {
        threads = thread_list(argv[++k]);
      } else if (a == "--repeat" && k + 1 < argc) {
        repeat = std::stoi(argv[++k]);
      } else if (a == "--set" && k + 1 < argc) {
        overrides.push_back(argv[++k]);
      } else if (file.empty() && a[0] != '-') {
        file = a;
      } else {
        return usage();
      }
    }
  } catch (const std::exception&) {
    return usage();
  }
  if (file.empty() || steps < 1 || repeat < 1 ||
      std::any_of(threads.begin(), threads.end(), [](int t) { return t < 1; }))
    return usage();
  try {
    const Config root = Config::load_file(file, overrides);
    const int dim = case_dimension(root);
    std::vector<Run> best(threads.size());
    std::vector<std::vector<double>> walls(threads.size());
    double pairs = 0.0;
    for (int r = 0; r < repeat; ++r)
      for (std::size_t k = 0; k < threads.size(); ++k) {
        omp_set_num_threads(threads[k]);
        const bool first = r == 0 && k == 0;
        Run run = dim == 2 ? bench<2>(root, steps, first) : bench<3>(root, steps, first);
        if (first) pairs = run.pairs;
        walls[k].push_back(run.wall);
        if (r == 0 || run.wall < best[k].wall) best[k] = run;
      }
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    for (std::size_t k = 0; k < threads.size(); ++k) {
      const Run& b = best[k];
      const double pps = b.particles * steps / b.wall;
      // Moving (fluid and soil) particles only: the fair figure against a code whose walls are
      // fewer rows.
      const double mpps = b.moving * steps / b.wall;
      std::string runs;
      for (double w : walls[k]) runs += (runs.empty() ? "" : ", ") + std::to_string(w);
      if (print)
        std::printf(
            "{\"case\": \"%s\", \"particles\": %.0f, \"moving_particles\": %.0f, \"threads\": %d, "
            "\"steps\": %d, \"wall_seconds\": %.3f, \"setup_seconds\": %.3f, "
            "\"particle_steps_per_second\": %.4g, \"particle_steps_per_second_per_core\": %.4g, "
            "\"moving_particle_steps_per_second\": %.4g, "
            "\"moving_particle_steps_per_second_per_core\": %.4g, "
            "\"neighbours_per_particle\": %.2f, \"ns_per_pair\": %.3f, \"peak_rss_mb\": %.1f, "
            "\"bytes_per_particle\": %.0f, \"t\": %.5g, \"repeats\": %d, \"wall_seconds_runs\": "
            "[%s], "
            "\"speedup_over_first\": %.3f, \"omp_wait_policy\": \"%s\"%s}\n",
            b.name.c_str(), b.particles, b.moving, threads[k], steps, b.wall, b.setup, pps,
            pps / (threads[k] * ranks), mpps, mpps / (threads[k] * ranks), pairs / b.moving,
            b.wall * 1e9 / (pairs * steps), ru.ru_maxrss / 1024.0,
            ru.ru_maxrss * 1024.0 / b.particles, b.t, repeat, runs.c_str(), best[0].wall / b.wall,
            geosph::wait_policy().c_str(), b.distribution.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "geosph-bench: %s\n", e.what());
    return 2;
  }
}
