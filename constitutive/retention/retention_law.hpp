// The soil-water retention curve of an unsaturated soil, chosen by name in a coupling's
// `retention:`. In the suction head h = (p_a - p_w) / gamma_w (m; h <= 0 is saturated), each law
// gives the effective saturation S_e = (S - S_r) / (1 - S_r) in (0, 1], its slope -dS_e/dh, the
// inverse, the relative permeability k_r(S_e) and Bishop's chi (S_e unless a law says otherwise).
// Heads keep the parameters in the units of soil physics (van Genuchten's alpha in 1/m).
#pragma once

#include <memory>
#include <string>

#include "core/config.hpp"
#include "core/registry.hpp"

namespace geosph {

class RetentionLaw {
 public:
  explicit RetentionLaw(double residual_saturation) : residual_(residual_saturation) {}
  virtual ~RetentionLaw() = default;
  virtual double effective_saturation(double suction_head) const = 0;
  virtual double saturation_slope(double suction_head) const = 0;  // -dS_e/dh, 1/m
  // The suction head of an effective saturation in (0, 1]; 0 at 1.
  virtual double suction_head(double effective_saturation) const = 0;
  virtual double relative_permeability(double effective_saturation) const = 0;
  virtual double bishop_chi(double effective_saturation) const { return effective_saturation; }
  // The suction head up to which the soil stays saturated (0 unless the law has an air entry).
  virtual double air_entry_head() const { return 0.0; }
  double residual_saturation() const { return residual_; }
  double saturation(double suction_head) const {
    return residual_ + (1.0 - residual_) * effective_saturation(suction_head);
  }

 private:
  double residual_;
};

using RetentionLawRegistry = Registry<std::unique_ptr<RetentionLaw>, const Config&>;

// The law a coupling's `retention:` block names; an unknown model or a bad parameter is an error
// that names the block's key.
inline std::unique_ptr<RetentionLaw> make_retention_law(const Config& block,
                                                        const RetentionLawRegistry& laws) {
  const std::string model = block.string("model");
  if (!laws.contains(model)) block.fail("model", laws.unknown_message(model));
  try {
    return laws.create(model, block);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(e.what()) + " (retention model '" + model + "')");
  }
}

// Fills the registry with the built-in laws (van_genuchten, gardner, brooks_corey, linear,
// liakopoulos).
void register_retention_laws(RetentionLawRegistry& registry);

}  // namespace geosph
