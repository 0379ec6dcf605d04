// Terzaghi 1D consolidation scored against the case (REFERENCES 4, cases/consolidation).
#pragma once

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/case_runner.hpp"

namespace geosph::testing_support {

// Terzaghi's excess pore pressure u/u0 at depth z below the drained top, and the degree of
// consolidation U (REFERENCES 4), H the drainage path.
inline double terzaghi_u(double z, double tv, double h) {
  double s = 0.0;
  for (int m = 0; m < 200; ++m) {
    const double big_m = std::numbers::pi * (2 * m + 1) / 2.0;
    s += 2.0 / big_m * std::sin(big_m * z / h) * std::exp(-big_m * big_m * tv);
  }
  return s;
}
inline double terzaghi_degree(double tv) {
  double s = 0.0;
  for (int m = 0; m < 200; ++m) {
    const double big_m = std::numbers::pi * (2 * m + 1) / 2.0;
    s += 2.0 / (big_m * big_m) * std::exp(-big_m * big_m * tv);
  }
  return 1.0 - s;
}
struct Consolidation {
  double tv, by_settlement, by_pressure, terzaghi, isochrone_l2, total_stress_l2;
};
// The Morikawa & Asai set at dx = 0.02 m and conductivity k, run to Tv = 0.94 and scored at
// Tv = 0.05, 0.197, 0.848 (Tv from the model's cv*, cases/consolidation/README.md): U from the
// settlement and from the mean pore pressure, the L2 error of the pore pressure at five depths
// against the isochrone (in u0), and the total stress's normalised L2 error against -q below the
// loaded row.
inline std::vector<Consolidation> terzaghi_scores(double k = 1e-3,
                                                  std::vector<std::string> overrides = {}) {
  const double e = 10e6, nu = 0.3, n = 0.3, gamma_w = 1000.0 * 9.81, q = 1e4;
  const double k_w = 1000.0 * 450.0 * 450.0;
  const double e_oed = e * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
  const double cv = k / (gamma_w * (1.0 / e_oed + n / k_w)), final_settlement = q / e_oed;
  // The shipped case at k = 1e-3 ends at t = 0.7 s (Tv = 0.94); time scales with 1 / k.
  auto key = [](const std::string& path, double value) {
    std::ostringstream os;
    os << path << "=" << std::setprecision(17) << value;
    return os.str();
  };
  overrides.insert(overrides.end(),
                   {"particles.dx=0.02", key("couplings.seepage.law.hydraulic_conductivity", k),
                    key("time.end", 0.7e-3 / k), key("output.probe_interval", 1e-6 / k),
                    key("output.frame_interval", 0.05e-3 / k)});
  const auto r = testing_support::run_shipped_case("consolidation/consolidation.yaml",
                                                   std::move(overrides), "terzaghi");
  const auto& s = r.report.series;
  const std::vector<std::pair<std::string, double>> depths{
      {"p_z010", 0.1}, {"p_z025", 0.25}, {"p_z050", 0.5}, {"p_z075", 0.75}, {"p_z100", 0.995}};
  std::vector<Consolidation> out;
  for (double tv : {0.05, 0.197, 0.848}) {
    std::size_t at = 0;
    while (at + 1 < s.t.size() && cv * s.t[at] < tv) ++at;
    const double tv_at = cv * s.t[at];
    double err2 = 0.0;
    for (const auto& [probe, z] : depths) {
      const double du = s.of(probe)[at] / q - terzaghi_u(z, tv_at, 1.0);
      err2 += du * du;
    }
    out.push_back({tv_at, s.of("settlement")[at] / final_settlement,
                   1.0 - s.of("mean_pore_pressure")[at] / q, terzaghi_degree(tv_at),
                   std::sqrt(err2 / depths.size()), s.of("total_stress_error")[at]});
    const auto& c = out.back();
    std::printf(
        "Tv %.3f: U %.4f by settlement, %.4f by pore pressure (Terzaghi %.4f), isochrone L2 "
        "%.4f, total stress L2 %.4f\n",
        c.tv, c.by_settlement, c.by_pressure, c.terzaghi, c.isochrone_l2, c.total_stress_l2);
  }
  return out;
}

}  // namespace geosph::testing_support
