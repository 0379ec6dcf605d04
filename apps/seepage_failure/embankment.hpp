// The seepage-failure app on an embankment: a case whose `seepage_failure` section holds an
// `embankment` table (stations across the section) runs as usual, with a probe of its own at each
// station on the pore water's free surface (the phreatic line) and one on the discharge under the
// crest; the app sets the line and the discharge the run ends with beside those of the steady
// flow net of the same section with a free surface (apps/seepage_failure/phreatic_line.hpp),
// and says when the run's line became steady.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "apps/case/run_case.hpp"
#include "apps/seepage_failure/phreatic_line.hpp"
#include "core/config.hpp"

namespace geosph {

struct EmbankmentSpec {
  std::string soil, water;       // the layers
  EmbankmentSection section;     // the soil's block profile, the reservoir's and tailwater's levels
  std::vector<double> stations;  // x where the phreatic line is read
  double band = 0.0;             // m: each station's level averaged across it
  double time_scale = 1.0;       // lambda: a run at lambda k stands for times lambda as long
  double steady_band = 0.0;      // m: steady once every station stays this close to its end
  double final_window = 0.0;     // s: the end's line is the mean over this last part of the run
  double flow_net_spacing = 0.0;  // m
  double dx = 0.0;
  double conductivity = NAN;  // m/s: the coupling's Darcy k, for the flow net's discharge
};

// The section of a case that has `seepage_failure.embankment`.
EmbankmentSpec read_embankment(const Config& root);

// The mean of a probe series over its last `window` seconds (NaN without samples).
double final_mean(const std::vector<double>& t, const std::vector<double>& v, double window);

// From the probe series of the stations (one per station, in order): the line at the end (each
// station's mean over the final window) and the first time from which every station stayed
// within the band of it (NaN where a station never did, or read no water at the end).
struct SteadyLine {
  std::vector<double> line;
  double steady_time = 0.0;
};
SteadyLine steady_line(const std::vector<double>& t, const std::vector<std::vector<double>>& at,
                       double final_window, double band);

void check_embankment(const Config& root);

// Runs the case and writes, beside the run's outputs, flow_net.csv (the head of the classical
// solve), phreatic_line.csv (the two lines at the stations) and summary.json's
// `seepage_failure` results; where the run stops, those from the probes up to the stop, and the
// error goes on.
CaseOutcome run_embankment(const CaseRequest& request, const Config& root);

}  // namespace geosph
