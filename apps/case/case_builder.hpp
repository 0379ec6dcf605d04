// Turns a validated case file into a ready simulation with its probes, results and output plan.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "apps/case/registries.hpp"
#include "core/run/runner.hpp"

namespace geosph {

// A reported count a component keeps (e.g. particles that crossed a thin wall).
struct Counter {
  std::string name;
  std::function<double()> value;
};

template <int D>
struct Case {
  std::string name;
  Simulation<D> sim;
  std::vector<std::unique_ptr<Probe<D>>> probes;
  std::vector<std::unique_ptr<Result>> results;
  std::vector<Counter> counters;
  RunOptions options;
  double memory_estimate = 0.0;    // bytes the run will take (core/run/memory.hpp), from the build
  double planned_particles = 0.0;  // those the blocks and walls make
  // A distributed run repartitions where the most loaded rank carries more than this times the
  // mean (parallel.imbalance).
  double imbalance = 1.15;
};

struct BuildOptions {
  // False: every key is read and checked and nothing is placed (a large case's check); what
  // needs the particles (walls leaving each layer some, the faces of loads, the domain) waits.
  bool place_particles = true;
};

// 2 or 3, from the case's `dimension` key.
int case_dimension(const Config& root);

// The layer of a phase model that an app's section names under key, or the case's only one.
std::string section_layer(const Config& section, const Config& root, const std::string& key,
                          const std::string& model);

template <int D>
std::unique_ptr<Case<D>> build_case(const Config& root, const Registries<D>& registries,
                                    const BuildOptions& options = {});

// The registries filled with every built-in model, made once.
template <int D>
const Registries<D>& builtin_registries();

// Text of the resolved case: every key and the value used, defaults marked.
std::string resolved_text(const Config& root);
std::string case_text(const Config& root);

}  // namespace geosph
