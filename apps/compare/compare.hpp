// geosph compare: runs the variants of one case (every combination of the values given to
// --set KEY=V1,V2,...), each as its own `geosph run`, and sets their results and cost side by
// side: compare.csv, compare.md and, for the chosen probes, compare_probes.csv.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace geosph {

struct CompareRequest {
  std::string file;
  std::vector<std::string> sets;  // "KEY=V1,V2,..." (one value: the same in every variant)
  std::string out_dir;            // empty: out/<case name>_compare
  std::string geosph;             // the binary that runs each variant
  std::vector<std::string> results, probes;  // the columns and overlays; no results: all of them
  int jobs = 1;                              // variants run at once
  int threads = 1;                           // OpenMP threads of each run
  bool overwrite = false;
  bool quiet = false;
};

struct CompareVariant {
  std::string folder;                     // under out_dir
  std::vector<std::string> overrides;     // KEY=VALUE, varied and fixed
  std::vector<std::string> values;        // of the varied keys, in their order
  int exit_code = 0;                      // of its geosph run
  std::map<std::string, double> numbers;  // summary.json: cost and "results.<name>"
};

struct CompareOutcome {
  std::string out_dir;
  std::vector<std::string> varied;  // the varied keys
  std::vector<CompareVariant> variants;
  std::string markdown;  // the table of compare.md
};

// Splits "V1,V2,..." at the commas outside brackets and quotes ("[0, 1],[1, 0]" is two values).
std::vector<std::string> split_values(const std::string& list);

// Checks every variant (throws ConfigError naming the variant), runs them, writes the tables.
CompareOutcome compare_case(const CompareRequest& request);

}  // namespace geosph
