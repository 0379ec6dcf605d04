// libFuzzer target for the case loader: any text must give a case or a ConfigError, never a
// crash, a hang or another exception. Built with clang (-DGEOSPH_FUZZ=ON); see
// tests/fuzz/README.md.
#include <cstddef>
#include <cstdint>
#include <string>

#include "apps/case/case_builder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace geosph;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // A small particle budget keeps each input fast; the budget check itself is under test.
    const Config root = Config::load_string(text, "fuzz.yaml", {"particles.max=20000"});
    if (case_dimension(root) == 2)
      build_case<2>(root, builtin_registries<2>());
    else
      build_case<3>(root, builtin_registries<3>());
  } catch (const ConfigError&) {
  }
  return 0;
}
