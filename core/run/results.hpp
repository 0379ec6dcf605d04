// Case results computed from probe time series at the end of a run (summary.json "results").
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/registry.hpp"

namespace geosph {

struct ProbeSeries {
  std::vector<std::string> names;
  std::vector<double> t;
  std::vector<std::vector<double>> values;  // values[probe][sample]

  std::size_t index(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return k;
    throw std::out_of_range("no probe named '" + name + "'");
  }
  const std::vector<double>& of(const std::string& name) const { return values[index(name)]; }
  // Linear interpolation of a probe at time tt (clamped to the sampled range).
  double at(const std::string& name, double tt) const {
    const auto& v = of(name);
    if (t.empty()) return NAN;
    if (tt <= t.front()) return v.front();
    if (tt >= t.back()) return v.back();
    const auto it = std::upper_bound(t.begin(), t.end(), tt);
    const std::size_t k = static_cast<std::size_t>(it - t.begin());
    const double s = (tt - t[k - 1]) / (t[k] - t[k - 1]);
    return v[k - 1] + s * (v[k] - v[k - 1]);
  }
};

// One row of probes.csv (t, then each probe's value) as numbers.
std::vector<double> csv_numbers(const std::string& line);

// probes.csv read back: the names from its header, then its rows while each is whole (a run
// stopped while it wrote one leaves it short).
ProbeSeries read_probe_series(const std::string& file);

// The first time a series v(t) reaches `value` from where it starts (from below when it starts
// below, from above otherwise), linear between samples: t's first where it starts there, NaN
// where it never does.
double first_time_reaching(const std::vector<double>& t, const std::vector<double>& v,
                           double value);

class Result {
 public:
  explicit Result(std::string name) : name_(std::move(name)) {}
  virtual ~Result() = default;
  const std::string& name() const { return name_; }
  virtual double evaluate(const ProbeSeries& s) const = 0;

 private:
  std::string name_;
};

using ResultRegistry =
    Registry<std::unique_ptr<Result>, const Config&, const std::vector<std::string>&>;

// difference, relative_change, range, reference_rms.
void register_results(ResultRegistry& registry);

}  // namespace geosph
