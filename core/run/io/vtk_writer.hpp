// ParaView output: one .vtp per layer per frame and a .pvd collection that lists them.
#pragma once

#include <string>
#include <vector>

#include "core/particles.hpp"

namespace geosph {

// `run_id` goes into the file's field data, so that a frame names the run that wrote it.
template <int D>
void write_vtp(const std::string& path, const ParticleSet<D>& layer,
               const std::string& run_id = {});

class PvdCollection {
 public:
  PvdCollection(std::string path, std::string run_id)
      : path_(std::move(path)), run_id_(std::move(run_id)) {}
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
  std::string path_, run_id_;
  std::vector<Entry> entries_;
};

}  // namespace geosph
