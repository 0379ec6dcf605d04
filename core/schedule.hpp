// Orders the stages of a step from what each declares: a stage runs after every stage that
// writes a field it reads, and stages writing the same field keep the order they were declared
// in (sums into one rate stay deterministic). Among stages free to run, the earliest declared
// goes first. A read with no producer (neither written by a stage nor carried by the layer at
// the start of a step) and a cycle are errors that name the fields. The schedule also marks,
// before each stage, the fields read at neighbours whose last writer ran since the last mark:
// that is where a halo exchange goes in a distributed run.
#pragma once

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/stage.hpp"

namespace geosph {

class ScheduleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <int D>
struct Schedule {
  std::vector<Stage<D>> stages;                // in run order
  std::vector<std::vector<std::string>> halo;  // halo[k]: fields to exchange before stage k
};

// given: the fields every layer carries at the start of a step (positions, velocities, masses,
// densities and the named fields the layers declared); moved: those of them the time step
// changed (the fields of layers that move), stale at neighbours until exchanged.
template <int D>
Schedule<D> make_schedule(std::vector<Stage<D>> stages, const std::set<std::string>& given,
                          const std::set<std::string>& moved) {
  const std::size_t n = stages.size();
  std::map<std::string, std::vector<std::size_t>> writers;
  for (std::size_t k = 0; k < n; ++k)
    for (const auto& f : stages[k].writes) {
      auto& w = writers[f];
      if (w.empty() || w.back() != k) w.push_back(k);
    }
  std::vector<std::set<std::size_t>> after(n);  // after[k]: stages k must wait for
  std::vector<std::string> missing;
  for (std::size_t k = 0; k < n; ++k) {
    auto need = [&](const std::string& f) {
      const auto it = writers.find(f);
      if (it == writers.end()) {
        if (!given.count(f)) missing.push_back("'" + f + "' (read by " + stages[k].name + ")");
        return;
      }
      for (std::size_t w : it->second)
        if (w != k) after[k].insert(w);
    };
    for (const auto& f : stages[k].neighbour_reads) need(f);
    for (const auto& f : stages[k].reads) need(f);
  }
  for (const auto& [f, ws] : writers)
    for (std::size_t m = 1; m < ws.size(); ++m) after[ws[m]].insert(ws[m - 1]);
  if (!missing.empty()) {
    std::string msg = "no stage writes ";
    for (std::size_t m = 0; m < missing.size(); ++m) msg += (m ? ", " : "") + missing[m];
    throw ScheduleError(msg + ": a phase, wall or coupling that computes it is missing");
  }
  std::vector<std::size_t> order;
  std::vector<bool> placed(n, false);
  while (order.size() < n) {
    std::size_t next = n;
    for (std::size_t k = 0; k < n && next == n; ++k) {
      if (placed[k]) continue;
      if (std::all_of(after[k].begin(), after[k].end(), [&](std::size_t w) { return placed[w]; }))
        next = k;
    }
    if (next == n) {
      std::ostringstream os;
      os << "the stages wait on each other in a cycle:";
      for (std::size_t k = 0; k < n; ++k) {
        if (placed[k]) continue;
        os << " " << stages[k].name << " (reads";
        for (const auto& f : stages[k].neighbour_reads) os << " " << f;
        for (const auto& f : stages[k].reads) os << " " << f;
        os << ");";
      }
      throw ScheduleError(os.str());
    }
    placed[next] = true;
    order.push_back(next);
  }

  Schedule<D> s;
  // A field is fresh at neighbours once exchanged; a write makes it stale again.
  std::set<std::string> stale = moved;
  for (std::size_t k : order) {
    std::vector<std::string> exchange;
    for (const auto& f : stages[k].neighbour_reads)
      if (stale.erase(f)) exchange.push_back(f);
    s.halo.push_back(exchange);
    for (const auto& f : stages[k].writes) stale.insert(f);
    s.stages.push_back(std::move(stages[k]));
  }
  return s;
}

// The stage list as `geosph check --stages` prints it.
template <int D>
std::string describe(const Schedule<D>& s) {
  std::ostringstream os;
  for (std::size_t k = 0; k < s.stages.size(); ++k) {
    const auto& st = s.stages[k];
    if (!s.halo[k].empty()) {
      os << "   -- halo exchange:";
      for (const auto& f : s.halo[k]) os << " " << f;
      os << "\n";
    }
    os << (k + 1 < 10 ? " " : "") << k + 1 << ". " << st.name << "  [" << st.destination;
    if (!st.sources.empty()) {
      os << " <-";
      for (std::size_t m = 0; m < st.sources.size(); ++m) os << (m ? ", " : " ") << st.sources[m];
    }
    os << "]\n";
    auto list = [&](const char* what, const std::vector<std::string>& f) {
      if (f.empty()) return;
      os << "      " << what << ":";
      for (const auto& x : f) os << " " << x;
      os << "\n";
    };
    list("reads at neighbours", st.neighbour_reads);
    list("reads", st.reads);
    list("writes", st.writes);
  }
  return os.str();
}

}  // namespace geosph
