// One stage of a step's rate evaluation: what a phase, wall or coupling computes, for which
// destination layer, from which source layers, and the fields it reads and writes. The
// schedule (core/schedule.hpp) orders the stages from these declarations.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace geosph {

template <int D>
struct World;

template <int D>
struct Stage {
  std::string name;                          // what it computes, in the field's words
  std::string destination;                   // the layer whose particles it writes
  std::vector<std::string> sources;          // layers it sums over (empty: per particle only)
  std::vector<std::string> neighbour_reads;  // "layer.field" read at neighbouring particles
  std::vector<std::string> reads;            // "layer.field" read at the particle itself
  std::vector<std::string> writes;           // "layer.field" or "<component>.<scratch>"
  // A stage without sources writes its fields for every particle of the layer, halo copies
  // included ([0, size)), so that a distributed run has them at the copies without an exchange.
  std::function<void(World<D>&)> run;

  // The stage sums over the particles of `layer`, reading these of their fields.
  Stage& from(const std::string& layer, const std::vector<std::string>& fields) {
    sources.push_back(layer);
    for (const auto& f : fields) neighbour_reads.push_back(layer + "." + f);
    return *this;
  }
};

// "layer.field" for each field of one layer.
inline std::vector<std::string> fields_of(const std::string& layer,
                                          const std::vector<std::string>& fields) {
  std::vector<std::string> out;
  out.reserve(fields.size());
  for (const auto& f : fields) out.push_back(layer + "." + f);
  return out;
}

}  // namespace geosph
