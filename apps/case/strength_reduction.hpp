// Slope stability by strength reduction: the case runs once per factor SRF with the soil law's
// strength-reduced copy (c / SRF and tan(phi) / SRF for Drucker-Prager); the factor of safety is
// the first SRF whose displacement keeps growing.
#pragma once

#include <string>
#include <vector>

#include "apps/case/run_case.hpp"
#include "core/config.hpp"

namespace geosph {

struct StrengthReductionSpec {
  std::vector<double> factors;  // SRF values, increasing
  std::string probe;            // a displacement probe of the case
  double growth_limit = 0.01;   // m: failed when the probe grows more than this over the window
  double window = 0.25;         // the last fraction of the run the growth is measured over
  double displacement_limit = 1e300;  // m: failed beyond this displacement in any case
  std::string layer;                  // the soil phase whose law is reduced
};

// Reads and checks the case's strength_reduction section.
StrengthReductionSpec read_strength_reduction(const Config& root);

// The section and, on the built case, that its soil law can be strength-reduced.
void check_strength_reduction(const Config& root);

// Growth of a displacement series over the last `window` of the run (from the first sample at or
// after the window's start).
double displacement_growth(const std::vector<double>& t, const std::vector<double>& u,
                           double window);

// Whether a run's displacement series kept growing: over the last `window` of the run it grew by
// more than growth_limit, or it passed displacement_limit.
bool displacement_unbounded(const std::vector<double>& t, const std::vector<double>& u,
                            const StrengthReductionSpec& spec);

// Runs the factors in order up to the first failure; writes DIR/srf_<SRF>/ (a whole run each),
// DIR/strength_reduction.csv and DIR/summary.json with factor_of_safety and the curve.
CaseOutcome run_strength_reduction(const CaseRequest& request, const Config& root);

}  // namespace geosph
