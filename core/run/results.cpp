#include "core/run/results.hpp"

#include <array>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <tuple>
#include <utility>

namespace geosph {

std::vector<double> csv_numbers(const std::string& line) {
  std::stringstream ls(line);
  std::string cell;
  std::vector<double> row;
  while (std::getline(ls, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
  return row;
}

ProbeSeries read_probe_series(const std::string& file) {
  ProbeSeries series;
  std::ifstream in(file);
  std::string line, cell;
  if (!std::getline(in, line)) return series;
  std::stringstream header(line);
  std::getline(header, cell, ',');  // t
  while (std::getline(header, cell, ',')) series.names.push_back(cell);
  series.values.resize(series.names.size());
  while (std::getline(in, line)) {
    const std::vector<double> row = csv_numbers(line);
    if (row.size() != series.names.size() + 1) break;
    series.t.push_back(row[0]);
    for (std::size_t k = 0; k < series.names.size(); ++k) series.values[k].push_back(row[k + 1]);
  }
  return series;
}

double first_time_reaching(const std::vector<double>& t, const std::vector<double>& v,
                           double value) {
  if (v.empty()) return NAN;
  const double sign = v.front() < value ? 1.0 : -1.0;
  if (sign * (v.front() - value) >= 0.0) return t.front();
  for (std::size_t k = 1; k < v.size(); ++k)
    if (sign * (v[k] - value) >= 0.0) {
      const double f = (value - v[k - 1]) / (v[k] - v[k - 1]);
      return t[k - 1] + f * (t[k] - t[k - 1]);
    }
  return NAN;
}

namespace {

std::string probe_name(const Config& c, const std::string& key,
                       const std::vector<std::string>& probes) {
  const std::string p = c.string(key);
  if (std::find(probes.begin(), probes.end(), p) == probes.end())
    c.fail(key, "no probe named '" + p + "'" + did_you_mean(p, probes));
  return p;
}

// The two probes of a result's key `of`.
std::pair<std::string, std::string> probe_pair(const Config& c,
                                               const std::vector<std::string>& probes) {
  const auto of = c.words("of");
  if (of.size() != 2) c.fail("of", "expected two probe names [a, b]");
  for (const auto& p : of)
    if (std::find(probes.begin(), probes.end(), p) == probes.end())
      c.fail("of", "no probe named '" + p + "'" + did_you_mean(p, probes));
  return {of[0], of[1]};
}

// A result's name and the probe of its key `probe`.
std::pair<std::string, std::string> one_probe(const Config& c,
                                              const std::vector<std::string>& probes) {
  c.string("model");
  auto n = c.string("name");
  return {n, probe_name(c, "probe", probes)};
}

// A result's name and the two probes of its key `of`.
std::array<std::string, 3> two_probes(const Config& c, const std::vector<std::string>& probes) {
  c.string("model");
  auto n = c.string("name");
  auto [a, b] = probe_pair(c, probes);
  c.done();
  return {n, a, b};
}

// Final value of one probe minus the final value of another.
class Difference final : public Result {
 public:
  Difference(std::string n, std::string a, std::string b) : Result(std::move(n)), a_(a), b_(b) {}
  double evaluate(const ProbeSeries& s) const override {
    return s.t.empty() ? NAN : s.of(a_).back() - s.of(b_).back();
  }

 private:
  std::string a_, b_;
};

// Final value of one probe over the final value of another (an energy residual over the
// potential-energy drop).
class Ratio final : public Result {
 public:
  Ratio(std::string n, std::string a, std::string b) : Result(std::move(n)), a_(a), b_(b) {}
  double evaluate(const ProbeSeries& s) const override {
    return s.t.empty() ? NAN : s.of(a_).back() / s.of(b_).back();
  }

 private:
  std::string a_, b_;
};

// Final over initial value, minus one (e.g. the volume error of a layer).
class RelativeChange final : public Result {
 public:
  RelativeChange(std::string n, std::string p) : Result(std::move(n)), p_(p) {}
  double evaluate(const ProbeSeries& s) const override {
    if (s.t.empty()) return NAN;
    const auto& v = s.of(p_);
    return v.back() / v.front() - 1.0;
  }

 private:
  std::string p_;
};

// Largest minus smallest value of a probe from a time on (drift, sloshing amplitude).
class ValueRange final : public Result {
 public:
  ValueRange(std::string n, std::string p, double from)
      : Result(std::move(n)), p_(p), from_(from) {}
  double evaluate(const ProbeSeries& s) const override {
    const auto& v = s.of(p_);
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t k = 0; k < s.t.size(); ++k)
      if (s.t[k] >= from_) {
        lo = std::min(lo, v[k]);
        hi = std::max(hi, v[k]);
      }
    return hi >= lo ? hi - lo : NAN;
  }

 private:
  std::string p_;
  double from_;
};

// Largest value of a probe from a time on (e.g. the worst pressure error after settling).
class Maximum final : public Result {
 public:
  Maximum(std::string n, std::string p, double from) : Result(std::move(n)), p_(p), from_(from) {}
  double evaluate(const ProbeSeries& s) const override {
    const auto& v = s.of(p_);
    double hi = -INFINITY;
    for (std::size_t k = 0; k < s.t.size(); ++k)
      if (s.t[k] >= from_) hi = std::max(hi, v[k]);
    return std::isfinite(hi) ? hi : NAN;
  }

 private:
  std::string p_;
  double from_;
};

// A probe's value at a time (the end where none is given) minus its first, times a scale (the
// water a column has taken in: its stored water now against at the start).
class ValueChange final : public Result {
 public:
  ValueChange(std::string n, std::string p, double at, double scale)
      : Result(std::move(n)), p_(p), at_(at), scale_(scale) {}
  double evaluate(const ProbeSeries& s) const override {
    if (s.t.empty() || at_ > s.t.back() + 1e-9 * std::max(1.0, std::fabs(at_))) return NAN;
    const double now = std::isnan(at_) ? s.of(p_).back() : s.at(p_, at_);
    return scale_ * (now - s.of(p_).front());
  }

 private:
  std::string p_;
  double at_, scale_;
};

// The first time a probe reaches a value (first_time_reaching), times a scale (a time-scaled
// run's real time): a slope's time to failure, its gauge's displacement reaching a criterion.
class FirstTime final : public Result {
 public:
  FirstTime(std::string n, std::string p, double value, double scale)
      : Result(std::move(n)), p_(p), value_(value), scale_(scale) {}
  double evaluate(const ProbeSeries& s) const override {
    return scale_ * first_time_reaching(s.t, s.of(p_), value_);
  }

 private:
  std::string p_;
  double value_, scale_;
};

// Time mean of a probe, or of the difference of two, over from <= t <= to, times a scale (the
// steady flux through a permeameter; the head lost between two piezometers over their distance).
class TimeMean final : public Result {
 public:
  TimeMean(std::string n, std::string a, std::string b, double from, double to, double scale)
      : Result(std::move(n)), a_(a), b_(b), from_(from), to_(to), scale_(scale) {}
  double evaluate(const ProbeSeries& s) const override {
    const auto& a = s.of(a_);
    const std::vector<double>* b = b_.empty() ? nullptr : &s.of(b_);
    double sum = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < s.t.size(); ++k)
      if (s.t[k] >= from_ && s.t[k] <= to_) {
        sum += a[k] - (b ? (*b)[k] : 0.0);
        ++count;
      }
    return count ? scale_ * sum / count : NAN;
  }

 private:
  std::string a_, b_;
  double from_, to_, scale_;
};

// RMS of the relative difference to a reference table, in scaled time and value
// (T = t * time_scale, Z = value * value_scale), over reference points with T <= until.
class ReferenceRms final : public Result {
 public:
  ReferenceRms(std::string n, std::string p, double ts, double vs, double until,
               std::vector<std::pair<double, double>> ref)
      : Result(std::move(n)), p_(p), ts_(ts), vs_(vs), until_(until), ref_(std::move(ref)) {}
  double evaluate(const ProbeSeries& s) const override {
    if (s.t.empty()) return NAN;
    double sum = 0.0;
    int count = 0;
    for (const auto& [T, Z] : ref_) {
      if (T > until_ || T / ts_ > s.t.back() + 1e-12) continue;
      const double z = s.at(p_, T / ts_) * vs_;
      sum += (z - Z) * (z - Z) / (Z * Z);
      ++count;
    }
    return count ? std::sqrt(sum / count) : NAN;
  }

 private:
  std::string p_;
  double ts_, vs_, until_;
  std::vector<std::pair<double, double>> ref_;
};

}  // namespace

void register_results(ResultRegistry& r) {
  r.add(
      "difference",
      [](const Config& c, const std::vector<std::string>& probes) -> std::unique_ptr<Result> {
        const auto [n, a, b] = two_probes(c, probes);
        return std::make_unique<Difference>(n, a, b);
      },
      {ParamSpec::words("of", "two probes [a, b]")},
      "final value of probe a minus that of probe b");
  r.add(
      "ratio",
      [](const Config& c, const std::vector<std::string>& probes) -> std::unique_ptr<Result> {
        const auto [n, a, b] = two_probes(c, probes);
        return std::make_unique<Ratio>(n, a, b);
      },
      {ParamSpec::words("of", "two probes [a, b]")},
      "final value of probe a over that of probe b (an energy residual over the potential drop)");
  r.add(
      "relative_change",
      [](const Config& c, const std::vector<std::string>& probes) -> std::unique_ptr<Result> {
        const auto [n, p] = one_probe(c, probes);
        c.done();
        return std::make_unique<RelativeChange>(n, p);
      },
      {ParamSpec::word("probe", "the probe")}, "final / initial - 1 of a probe");
  r.add(
      "range",
      [](const Config& c, const std::vector<std::string>& probes) -> std::unique_ptr<Result> {
        const auto [n, p] = one_probe(c, probes);
        const double from = c.number("from", 0.0, geosph::Range::non_negative());
        c.done();
        return std::make_unique<ValueRange>(n, p, from);
      },
      {ParamSpec::word("probe", "the probe"), {"from", "s", 0.0, 0.0, 1e300, "from this time"}},
      "max - min of a probe for t >= from");
  r.add(
      "change",
      [](const Config& c, const std::vector<std::string>& probes) -> std::unique_ptr<Result> {
        const auto [n, p] = one_probe(c, probes);
        const double at = c.has("at") ? c.number("at", geosph::Range::non_negative()) : NAN;
        const double scale = c.number("scale", 1.0);
        c.done();
        return std::make_unique<ValueChange>(n, p, at, scale);
      },
      {ParamSpec::word("probe", "the probe"),
       {"at", "s", NAN, 0.0, 1e300, "at this time", false, "the end"},
       {"scale", "-", 1.0, -1e300, 1e300, "the change times this (100: m to cm)"}},
      "value of a probe at a time minus its first value, times scale");
  r.add(
      "first_time",
      [](const Config& c, const std::vector<std::string>& probes) -> std::unique_ptr<Result> {
        const auto [n, p] = one_probe(c, probes);
        const double value = c.number("reaches");
        const double scale = c.number("scale", 1.0, geosph::Range::positive());
        c.done();
        return std::make_unique<FirstTime>(n, p, value, scale);
      },
      {ParamSpec::word("probe", "the probe"),
       {"reaches", "-", NAN, -1e300, 1e300, "the value (in the probe's unit)"},
       {"scale", "-", 1.0, 0.0, 1e300, "the time times this (a time-scaled run's factor)", true}},
      "first time a probe reaches a value, times scale; NaN (null) if it never does");
  r.add(
      "maximum",
      [](const Config& c, const std::vector<std::string>& probes) -> std::unique_ptr<Result> {
        const auto [n, p] = one_probe(c, probes);
        const double from = c.number("from", 0.0, geosph::Range::non_negative());
        c.done();
        return std::make_unique<Maximum>(n, p, from);
      },
      {ParamSpec::word("probe", "the probe"), {"from", "s", 0.0, 0.0, 1e300, "from this time"}},
      "largest value of a probe for t >= from");
  r.add(
      "mean",
      [](const Config& c, const std::vector<std::string>& probes) -> std::unique_ptr<Result> {
        c.string("model");
        auto n = c.string("name");
        std::string a, b;
        if (c.has("of") == c.has("probe")) c.fail("probe", "give either probe or of: [a, b]");
        if (c.has("probe"))
          a = probe_name(c, "probe", probes);
        else
          std::tie(a, b) = probe_pair(c, probes);
        const double from = c.number("from", 0.0, geosph::Range::non_negative());
        const double to = c.number("to", 1e300, geosph::Range::non_negative());
        if (!(to > from)) c.fail("to", "must be after from");
        const double scale = c.number("scale", 1.0);
        c.done();
        return std::make_unique<TimeMean>(n, a, b, from, to, scale);
      },
      {ParamSpec::word("probe", "the probe (or of)", "none: of"),
       ParamSpec::words("of", "two probes [a, b]: the mean of a - b", "none: probe"),
       {"from", "s", 0.0, 0.0, 1e300, "from this time"},
       {"to", "s", 1e300, 0.0, 1e300, "to this time (default: the end)"},
       {"scale", "-", 1.0, -1e300, 1e300, "the mean times this (1 / distance: a gradient)"}},
      "time mean of a probe, or of the difference of two, over from..to, times scale");
  r.add(
      "reference_rms",
      [](const Config& c, const std::vector<std::string>& probes) -> std::unique_ptr<Result> {
        const auto [n, p] = one_probe(c, probes);
        const double ts = c.number("time_scale", 1.0, geosph::Range::positive());
        const double vs = c.number("value_scale", 1.0, geosph::Range::positive());
        const double until = c.number("until", 1e300);
        std::vector<std::pair<double, double>> ref;
        for (const auto& row : c.table("reference", 2)) {
          if (row[1] == 0.0) c.fail("reference", "reference values must be non-zero");
          ref.emplace_back(row[0], row[1]);
        }
        c.done();
        return std::make_unique<ReferenceRms>(n, p, ts, vs, until, ref);
      },
      {ParamSpec::word("probe", "the probe"),
       {"time_scale", "-", 1.0, 0.0, 1e300, "T = t x time_scale", true},
       {"value_scale", "-", 1.0, 0.0, 1e300, "Z = value / value_scale", true},
       {"until", "-", 1e300, -1e300, 1e300, "only T <= until"},
       ParamSpec::table("reference", "rows [T, Z] of the reference curve")},
      "RMS relative error against a reference table");
}

}  // namespace geosph
