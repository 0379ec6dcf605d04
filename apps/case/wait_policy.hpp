// OpenMP threads waiting at a barrier spin by default, and spinning threads starve any other
// process that wants the cores: two 2-thread runs side by side on two cores took 11 times as long
// as one after the other. The runtime reads its policy as it loads, before main, so a geosph
// started without one starts itself again with OMP_WAIT_POLICY=passive; one the user set is kept.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace geosph {

inline void start_with_passive_waits(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  setenv("OMP_WAIT_POLICY", "passive", 1);
  execv("/proc/self/exe", argv);
  // Not started again (no /proc): it runs on with the runtime's default.
  unsetenv("OMP_WAIT_POLICY");
}

// The policy this run's threads wait by, as summary.json records it.
inline std::string wait_policy() {
  const char* p = std::getenv("OMP_WAIT_POLICY");
  return p ? p : "default";
}

}  // namespace geosph
