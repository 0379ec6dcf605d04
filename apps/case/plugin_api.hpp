// The one entry point of a geosph plugin: a shared library named in a case (`plugins: [lib.so]`)
// that adds soil laws, equations of state, seepage and retention laws to the registries without
// touching the tree.
//
//   #include "apps/case/plugin_api.hpp"
//   GEOSPH_PLUGIN(registries) {
//     registries.soil_models.add("von_mises", make_von_mises, VonMises::parameters(), "J2
//     plasticity");
//   }
//
// Build it against the same geosph headers (g++ -std=c++20 -shared -fPIC -I<geosph> -I<eigen3>
// ...): symbols such as Config::params resolve against the geosph executable, which exports them.
#pragma once

#include "constitutive/eos/equation_of_state.hpp"
#include "constitutive/retention/retention_law.hpp"
#include "constitutive/soil/soil_model.hpp"
#include "phases/couplings/seepage_law.hpp"

// Raised whenever PluginRegistries or the interfaces it carries change shape.
#define GEOSPH_PLUGIN_API_VERSION 4

namespace geosph {

// The dimension-free families a plugin may extend.
struct PluginRegistries {
  SoilModelRegistry& soil_models;
  EosRegistry& eos;
  SeepageLawRegistry& seepage_laws;
  RetentionLawRegistry& retention_laws;
};

}  // namespace geosph

// Defines geosph_register (the entry point) and the API version the loader checks first.
#define GEOSPH_PLUGIN(registries)              \
  extern "C" int geosph_plugin_api_version() { \
    return GEOSPH_PLUGIN_API_VERSION;          \
  }                                            \
  extern "C" void geosph_register(geosph::PluginRegistries& registries)
