// ParaView output: one .vtp per layer per frame and a .pvd collection that lists them.
#pragma once

#include <string>
#include <vector>

#include "core/particles.hpp"

namespace geosph {

template <int D>
void write_vtp(const std::string& path, const ParticleSet<D>& layer);

class PvdCollection {
 public:
  explicit PvdCollection(std::string path) : path_(std::move(path)) {}
  void add(double time, int part, const std::string& file) {
    entries_.push_back({time, part, file});
  }
  void write() const;  // rewrites the whole collection atomically

 private:
  struct Entry {
    double time;
    int part;
    std::string file;
  };
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace geosph
