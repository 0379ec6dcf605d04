// A probe samples one number from the world at a time (free-surface height, front, pressure).
#pragma once

#include <memory>
#include <string>

#include "core/config.hpp"
#include "core/registry.hpp"
#include "core/world.hpp"

namespace geosph {

template <int D>
class Probe {
 public:
  explicit Probe(std::string name) : name_(std::move(name)) {}
  virtual ~Probe() = default;
  const std::string& name() const { return name_; }
  virtual double sample(const World<D>& w) const = 0;

 private:
  std::string name_;
};

template <int D>
using ProbeRegistry = Registry<std::unique_ptr<Probe<D>>, const Config&, const World<D>&>;

template <int D>
void register_probes(ProbeRegistry<D>& registry);

}  // namespace geosph
