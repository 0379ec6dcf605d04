// geosph-bench: runs a case for a fixed number of steps with no output and prints one JSON line:
// particles, steps, wall seconds, particle-steps per second (per core too), neighbours per
// particle, ns per pair interaction and peak RSS.
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/case/case_builder.hpp"

using namespace geosph;

namespace {

template <int D>
int bench(const Config& root, int steps, int threads) {
  auto cs = build_case<D>(root, builtin_registries<D>());
  auto& sim = cs->sim;
  auto& w = sim.world;
  const auto t0 = std::chrono::steady_clock::now();
  sim.initialize();
  const auto t1 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) sim.step();
  const auto t2 = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(t2 - t1).count();
  // Pair visits per step: every moving particle against each layer (what the loops walk).
  double pairs = 0.0, moving = 0.0;
  for (std::size_t l = 0; l < w.layers.size(); ++l) {
    if (!w.integrated[l]) continue;
    moving += static_cast<double>(w.layers[l].size());
    for (std::size_t i = 0; i < w.layers[l].size(); ++i)
      for (std::size_t src = 0; src < w.layers.size(); ++src)
        w.neighbours.visit(w.layers[l].x[i], src, w.layers[src].x,
                           [&](std::uint32_t, const Vec<D>&, double) { pairs += 1.0; });
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double particles = static_cast<double>(w.particle_count());
  const double pps = particles * steps / seconds;
  std::printf(
      "{\"case\": \"%s\", \"particles\": %.0f, \"moving_particles\": %.0f, \"threads\": %d, \"steps\": %d, "
      "\"wall_seconds\": %.3f, \"setup_seconds\": %.3f, \"particle_steps_per_second\": %.4g, "
      "\"particle_steps_per_second_per_core\": %.4g, \"neighbours_per_particle\": %.2f, "
      "\"ns_per_pair\": %.3f, \"peak_rss_mb\": %.1f, \"bytes_per_particle\": %.0f, \"t\": %.5g}\n",
      cs->name.c_str(), particles, moving, threads, steps, seconds,
      std::chrono::duration<double>(t1 - t0).count(), pps, pps / threads, pairs / moving,
      seconds * 1e9 / (pairs * steps), ru.ru_maxrss / 1024.0, ru.ru_maxrss * 1024.0 / particles, w.t);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file;
  std::vector<std::string> overrides;
  int steps = 200, threads = 1;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--steps" && k + 1 < argc) {
      steps = std::stoi(argv[++k]);
    } else if (a == "--threads" && k + 1 < argc) {
      threads = std::stoi(argv[++k]);
    } else if (a == "--set" && k + 1 < argc) {
      overrides.push_back(argv[++k]);
    } else if (file.empty() && a[0] != '-') {
      file = a;
    } else {
      std::fprintf(stderr, "usage: geosph-bench CASE.yaml [--steps N] [--threads N] [--set KEY=VALUE ...]\n");
      return 2;
    }
  }
  if (file.empty() || steps < 1 || threads < 1) {
    std::fprintf(stderr, "usage: geosph-bench CASE.yaml [--steps N] [--threads N] [--set KEY=VALUE ...]\n");
    return 2;
  }
  omp_set_num_threads(threads);
  try {
    const Config root = Config::load_file(file, overrides);
    return case_dimension(root) == 2 ? bench<2>(root, steps, threads) : bench<3>(root, steps, threads);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "geosph-bench: %s\n", e.what());
    return 2;
  }
}
