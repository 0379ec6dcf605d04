// Google Benchmark micro-benchmarks of the hot path: kernel evaluation, neighbour-grid rebuild,
// one rate evaluation (every pair loop of a step) of the water and the soil layer, the
// Drucker-Prager stress update, and a whole step. Sizes are particle counts of the named case.
//   ./build/geosph-micro --benchmark_filter=Water
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>

#include "apps/case/case_builder.hpp"
#include "constitutive/soil/drucker_prager.hpp"

using namespace geosph;

namespace {

std::string exact(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

// The benchmark dam break with about n water particles (1 m x 2 m column: n = 2 / dx^2).
std::unique_ptr<Case<2>> dam_break(double n) {
  const double dx = std::sqrt(2.0 / n);
  // Whole spacings: the tank and the column must be multiples of dx.
  const double spacing = 1.0 / std::round(1.0 / dx);
  const Config root = Config::load_file(GEOSPH_SOURCE_DIR "/cases/bench/dam_break_2d.yaml",
                                        {"particles.dx=" + exact(spacing)});
  auto cs = build_case<2>(root, builtin_registries<2>());
  cs->sim.initialize();
  return cs;
}

// The column collapse (a = 0.5) with about n soil particles (0.2 m x 0.1 m: n = 0.02 / dx^2).
std::unique_ptr<Case<2>> soil_column(double n) {
  const double spacing = 0.01 / std::round(0.01 / std::sqrt(0.02 / n));
  const Config root =
      Config::load_file(GEOSPH_SOURCE_DIR "/cases/column_collapse/column_collapse.yaml",
                        {"particles.dx=" + exact(spacing)});
  auto cs = build_case<2>(root, builtin_registries<2>());
  cs->sim.initialize();
  return cs;
}

void per_particle(benchmark::State& st, const World<2>& w) {
  st.counters["particles"] = static_cast<double>(w.particle_count());
  st.counters["particles_per_second"] = benchmark::Counter(
      static_cast<double>(w.particle_count()) * static_cast<double>(st.iterations()),
      benchmark::Counter::kIsRate);
}

template <class K>
void BM_Kernel(benchmark::State& st) {
  const K k(1.3);
  double sum = 0.0;
  for (auto _ : st) {
    for (int i = 0; i < 1024; ++i) {
      const double r = 2.6 * i / 1024.0;
      sum += k.w(r) + k.dw_over_r(r);
    }
    benchmark::DoNotOptimize(sum);
  }
  st.SetItemsProcessed(st.iterations() * 1024);
}
BENCHMARK(BM_Kernel<CubicSpline<2>>);
BENCHMARK(BM_Kernel<WendlandC2<2>>);

void BM_NeighbourRebuild(benchmark::State& st) {
  auto cs = dam_break(static_cast<double>(st.range(0)));
  for (auto _ : st) cs->sim.world.rebuild_neighbours();
  per_particle(st, cs->sim.world);
}
BENCHMARK(BM_NeighbourRebuild)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);

// One rate evaluation of every stage of a case: its pair loops and wall extrapolation.
void rate_evaluation(benchmark::State& st, Case<2>& cs) {
  auto& w = cs.sim.world;
  for (auto _ : st)
    for (auto& stage : cs.sim.schedule().stages) stage.run(w);
  per_particle(st, w);
}

void BM_WaterInteract(benchmark::State& st) {
  rate_evaluation(st, *dam_break(static_cast<double>(st.range(0))));
}
BENCHMARK(BM_WaterInteract)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_SoilInteract(benchmark::State& st) {
  rate_evaluation(st, *soil_column(static_cast<double>(st.range(0))));
}
BENCHMARK(BM_SoilInteract)->Arg(5000)->Arg(80000)->Unit(benchmark::kMillisecond);

// The batch stress update of the law alone, on states at and inside yield.
void BM_DruckerPragerRates(benchmark::State& st) {
  const std::size_t n = static_cast<std::size_t>(st.range(0));
  const DruckerPrager law(1e7, 0.3, 1e4, 30.0, 0.0,
                          DruckerPrager::Matching::mohr_coulomb_plane_strain);
  std::vector<Mat3> stress(n), strain_rate(n), spin(n, Mat3::Zero()), rate(n);
  std::vector<double> plastic(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    stress[i] = -1e5 * Mat3::Identity();
    stress[i](0, 1) = stress[i](1, 0) = 2e4 * static_cast<double>(i % 7) / 7.0;
    strain_rate[i] = Mat3::Zero();
    strain_rate[i](0, 1) = strain_rate[i](1, 0) = 0.01;
  }
  std::vector<double> plastic_rate(n);
  double* state[] = {plastic.data()};
  double* state_rate[] = {plastic_rate.data()};
  const SoilPoints pts{stress, strain_rate, spin, state};
  for (auto _ : st) {
    law.rates(pts, {rate, state_rate});
    benchmark::DoNotOptimize(rate.data());
  }
  st.SetItemsProcessed(st.iterations() * static_cast<long>(n));
}
BENCHMARK(BM_DruckerPragerRates)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_WaterStep(benchmark::State& st) {
  auto cs = dam_break(static_cast<double>(st.range(0)));
  for (auto _ : st) cs->sim.step();
  per_particle(st, cs->sim.world);
}
BENCHMARK(BM_WaterStep)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_SoilStep(benchmark::State& st) {
  auto cs = soil_column(static_cast<double>(st.range(0)));
  for (auto _ : st) cs->sim.step();
  per_particle(st, cs->sim.world);
}
BENCHMARK(BM_SoilStep)->Arg(5000)->Arg(80000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
