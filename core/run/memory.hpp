// What a case's particles will take in memory, and what the machine has: a case is refused
// before its particles are allocated when the estimate does not fit.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/particles.hpp"

namespace geosph {

// The bytes of one particle's fields: the core ones and every named field the layer declares.
template <int D>
double field_bytes_per_particle(const ParticleSet<D>& L) {
  const double vec = sizeof(Vec<D>), scalar = sizeof(double);
  double bytes = 3 * vec + 4 * scalar + sizeof(std::int64_t);  // x, v, a; m, rho, drho, p; id
  bytes += scalar * static_cast<double>(L.scalars().size());
  bytes += vec * static_cast<double>(L.vectors().size());
  bytes += sizeof(Mat3) * static_cast<double>(L.tensors().size());
  return bytes;
}

// A particle's share of a run: its fields twice (the integrator's previous time levels and a
// step's scratch come near another copy), the neighbour search's cell arrays and the scratch
// a phase declares.
template <int D>
double run_bytes_per_particle(const ParticleSet<D>& L) {
  return 2.0 * field_bytes_per_particle(L) + 32.0 + L.scratch_bytes();
}

// What writing a frame of the layer adds while it is written: VTK's copy of every field, its
// points and cells. One layer is written at a time.
template <int D>
double frame_bytes_per_particle(const ParticleSet<D>& L) {
  return field_bytes_per_particle(L) + 64.0;
}

// What a run takes beside its particles: the output libraries' buffers (HDF5's chunk caches,
// VTK's writers), thread stacks. Measured: a run of 131,018 soil particles grew the process by
// 119 MB against 113 MB of particle estimate.
inline constexpr double kRunOverheadBytes = 32.0 * 1024 * 1024;

// The peak a run of these layers reaches: every layer's run share, the largest frame copy and
// the overhead.
// docs/PERFORMANCE.md compares it with the peak memory of runs.
template <int D>
double run_memory_bytes(const std::vector<ParticleSet<D>>& layers) {
  double total = 0.0, frame = 0.0;
  for (const auto& L : layers) {
    const double n = static_cast<double>(L.size());
    total += n * run_bytes_per_particle(L);
    frame = std::max(frame, n * frame_bytes_per_particle(L));
  }
  return total + frame + kRunOverheadBytes;
}

// The memory this process may still take: the kernel's MemAvailable, or the control group's
// limit less its use where that is lower (a container), or the physical memory as a last resort.
inline double available_memory_bytes() {
  double available = 0.0;
  {
    std::ifstream in("/proc/meminfo");
    std::string key, unit;
    double value = 0.0;
    while (in >> key >> value >> unit)
      if (key == "MemAvailable:") available = value * 1024.0;
  }
  if (available <= 0.0) {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0) available = static_cast<double>(pages) * page;
  }
  auto read_number = [](const char* path, double& out) {
    std::ifstream in(path);
    std::string text;
    if (!(in >> text) || text == "max") return false;
    std::istringstream is(text);
    return static_cast<bool>(is >> out);
  };
  double limit = 0.0, used = 0.0;
  if (read_number("/sys/fs/cgroup/memory.max", limit) &&
      read_number("/sys/fs/cgroup/memory.current", used) && limit > used)
    available = available > 0.0 ? std::min(available, limit - used) : limit - used;
  return available;
}

// 512 MiB, 7.8 GiB: a size as people read it.
inline std::string memory_size(double bytes) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  const double mib = bytes / (1024.0 * 1024.0);
  if (mib < 1024.0) {
    os.precision(mib < 10.0 ? 1 : 0);
    os << mib << " MiB";
  } else {
    os.precision(1);
    os << mib / 1024.0 << " GiB";
  }
  return os.str();
}

}  // namespace geosph
