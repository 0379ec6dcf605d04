#include "apps/case/plugins.hpp"

#include <dlfcn.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "apps/case/plugin_api.hpp"

namespace geosph {

std::string resolve_plugin_path(const std::string& path, const std::string& case_file) {
  std::filesystem::path p(path);
  if (!p.is_absolute() && !case_file.empty() && case_file.front() != '<')
    p = std::filesystem::path(case_file).parent_path() / p;
  // Absolute, so that dlopen never searches the library path for a bare file name.
  return std::filesystem::absolute(p).lexically_normal().string();
}

template <int D>
void load_plugin(const std::string& library, Registries<D>& registries) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(library, ec)) throw std::runtime_error("no such file '" + library + "'");
  // A regular file (after links), not a device or a FIFO; named in full before it runs.
  const std::string real = fs::canonical(library, ec).string();
  if (ec || !fs::is_regular_file(real))
    throw std::runtime_error("'" + library + "' is not a regular file");
  if (real != library)
    std::fprintf(stderr, "geosph: loading plugin %s (%s)\n", library.c_str(), real.c_str());
  else
    std::fprintf(stderr, "geosph: loading plugin %s\n", library.c_str());
  // Never closed: the factories and the laws they make live in the library.
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw std::runtime_error("cannot load '" + library + "': " + dlerror());
  using Version = int (*)();
  using Register = void (*)(PluginRegistries&);
  auto version = reinterpret_cast<Version>(dlsym(handle, "geosph_plugin_api_version"));
  auto enter = reinterpret_cast<Register>(dlsym(handle, "geosph_register"));
  if (!version || !enter)
    throw std::runtime_error(
        "'" + library +
        "' is not a geosph plugin: it defines no geosph_register (use GEOSPH_PLUGIN "
        "from apps/case/plugin_api.hpp)");
  if (version() != GEOSPH_PLUGIN_API_VERSION)
    throw std::runtime_error("'" + library + "' was built for plugin API " +
                             std::to_string(version()) + ", this geosph has " +
                             std::to_string(GEOSPH_PLUGIN_API_VERSION) + "; rebuild it");
  PluginRegistries r{registries.soil_models, registries.eos, registries.seepage_laws,
                     registries.retention_laws};
  try {
    enter(r);
  } catch (const std::exception& e) {
    throw std::runtime_error("'" + library + "' failed to register: " + e.what());
  } catch (...) {
    throw std::runtime_error("'" + library +
                             "' failed to register: it threw something that is not a "
                             "std::exception");
  }
}

template <int D>
Registries<D> case_registries(const Config& root, const Registries<D>& builtins) {
  Registries<D> r = builtins;
  if (!root.has("plugins")) return r;
  for (const auto& path : root.words("plugins")) {
    try {
      load_plugin<D>(resolve_plugin_path(path, root.file()), r);
    } catch (const std::exception& e) {
      root.fail("plugins", std::string("plugin ") + e.what());
    }
  }
  return r;
}

template void load_plugin<2>(const std::string&, Registries<2>&);
template void load_plugin<3>(const std::string&, Registries<3>&);
template Registries<2> case_registries<2>(const Config&, const Registries<2>&);
template Registries<3> case_registries<3>(const Config&, const Registries<3>&);

}  // namespace geosph
