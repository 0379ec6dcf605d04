#include "apps/compare/compare.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "apps/case/run_case.hpp"
#include "core/config.hpp"
#include "core/run/io/atomic_file.hpp"
#include "core/run/io/json.hpp"

namespace geosph {

namespace fs = std::filesystem;

std::vector<std::string> split_values(const std::string& list) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char c : list) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur += c;
  }
  out.push_back(cur);
  return out;
}

namespace {

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

std::vector<Axis> parse_sets(const std::vector<std::string>& sets) {
  std::vector<Axis> axes;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError("--set '" + s + "': give KEY=V1,V2,...");
    Axis a{s.substr(0, eq), split_values(s.substr(eq + 1))};
    for (const auto& v : a.values)
      if (v.find_first_not_of(' ') == std::string::npos)
        throw ConfigError("--set '" + s + "': an empty value (two commas, or one at an end)");
    for (const auto& b : axes)
      if (b.key == a.key) throw ConfigError("--set: '" + a.key + "' is given twice");
    axes.push_back(std::move(a));
  }
  return axes;
}

// Every combination, the first key varying slowest.
std::vector<CompareVariant> combinations(const std::vector<Axis>& axes) {
  std::vector<CompareVariant> out{CompareVariant{}};
  for (const auto& a : axes) {
    std::vector<CompareVariant> next;
    for (const auto& v : out)
      for (const auto& value : a.values) {
        CompareVariant w = v;
        w.overrides.push_back(a.key + "=" + value);
        if (a.values.size() > 1) w.values.push_back(value);
        next.push_back(std::move(w));
      }
    out = std::move(next);
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    std::ostringstream os;
    os << "variant_" << std::setw(2) << std::setfill('0') << k + 1;
    out[k].folder = os.str();
  }
  return out;
}

// One `geosph run` in its own process, its output into <folder>.log.
pid_t start_run(const CompareRequest& rq, const std::string& out_dir, const CompareVariant& v) {
  std::vector<std::string> args{rq.geosph,
                                "run",
                                rq.file,
                                "--out",
                                out_dir + "/" + v.folder,
                                "--quiet",
                                "--threads",
                                std::to_string(rq.threads)};
  if (rq.overwrite) args.push_back("--overwrite");
  for (const auto& o : v.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  const std::string log = out_dir + "/" + v.folder + ".log";
  // Everything the child needs is made before the fork: it only opens, duplicates and execs.
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("compare: cannot start a run (fork failed)");
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

void run_all(const CompareRequest& rq, const std::string& out_dir,
             std::vector<CompareVariant>& variants) {
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  while (next < variants.size() || !running.empty()) {
    while (next < variants.size() && static_cast<int>(running.size()) < rq.jobs) {
      if (!rq.quiet) std::printf("compare: %s starts\n", variants[next].folder.c_str());
      running[start_run(rq, out_dir, variants[next])] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    CompareVariant& v = variants[it->second];
    v.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (!rq.quiet)
      std::printf("compare: %s %s\n", v.folder.c_str(),
                  v.exit_code == 0 ? "done"
                                   : ("failed (exit " + std::to_string(v.exit_code) + "; see " +
                                      v.folder + ".log)")
                                         .c_str());
    running.erase(it);
  }
}

// The cost and results of summary.json; results by their own names.
void read_summary(const std::string& path, CompareVariant& v) {
  if (!fs::exists(path)) return;
  const YAML::Node s = YAML::LoadFile(path);
  for (const char* key :
       {"particles", "steps", "wall_seconds", "particle_steps_per_second", "end_time", "threads"})
    if (s[key] && s[key].IsScalar()) v.numbers[key] = s[key].as<double>();
  if (v.numbers.count("wall_seconds") && v.numbers.count("end_time") && v.numbers["end_time"] > 0.0)
    v.numbers["wall_seconds_per_simulated_second"] =
        v.numbers["wall_seconds"] / v.numbers["end_time"];
  if (const YAML::Node r = s["results"]; r && r.IsMap())
    for (const auto& kv : r)
      if (kv.second.IsScalar() && kv.second.as<std::string>() != "null")
        v.numbers["results." + kv.first.as<std::string>()] = kv.second.as<double>();
}

// Full precision for the CSV; four figures for the Markdown table people read.
std::string cell(const CompareVariant& v, const std::string& key, bool short_form) {
  const auto it = v.numbers.find(key);
  if (it == v.numbers.end()) return "";
  if (!short_form) return JsonObject::number(it->second);
  std::ostringstream os;
  os << std::setprecision(4) << it->second;
  return os.str();
}

const std::vector<std::string> kCost{"particles", "steps", "wall_seconds",
                                     "particle_steps_per_second",
                                     "wall_seconds_per_simulated_second"};

// The chosen probes of every variant, one row per sample: variant, t, probes.
std::string probe_overlay(const std::string& out_dir, const std::vector<CompareVariant>& variants,
                          const std::vector<std::string>& probes) {
  std::ostringstream os;
  os << "variant,t";
  for (const auto& p : probes) os << "," << p;
  os << "\n";
  for (const auto& v : variants) {
    std::ifstream in(out_dir + "/" + v.folder + "/probes.csv");
    std::string line;
    if (!std::getline(in, line)) continue;
    std::vector<std::string> header = split_values(line);
    std::vector<std::size_t> column;
    for (const auto& p : probes) {
      std::size_t k = 0;
      while (k < header.size() && header[k] != p) ++k;
      if (k == header.size()) {
        std::string known;
        for (std::size_t j = 1; j < header.size(); ++j) known += (j > 1 ? ", " : "") + header[j];
        throw ConfigError("--probes: '" + p + "' is not a probe of the case (probes: " + known +
                          ")");
      }
      column.push_back(k);
    }
    while (std::getline(in, line)) {
      const auto values = split_values(line);
      if (values.size() != header.size()) continue;
      os << v.folder << "," << values[0];
      for (std::size_t k : column) os << "," << values[k];
      os << "\n";
    }
  }
  return os.str();
}

}  // namespace

CompareOutcome compare_case(const CompareRequest& rq) {
  if (rq.jobs < 1) throw ConfigError("--jobs must be at least 1");
  const std::vector<Axis> axes = parse_sets(rq.sets);
  CompareOutcome out;
  for (const auto& a : axes)
    if (a.values.size() > 1) out.varied.push_back(a.key);
  if (out.varied.empty())
    throw ConfigError("compare: give at least one --set KEY=V1,V2 with two or more values");
  out.variants = combinations(axes);
  // Every variant is checked before any runs: a bad value is found in seconds, not after hours.
  for (const auto& v : out.variants) {
    try {
      check_case(rq.file, v.overrides, true);
    } catch (const ConfigError& e) {
      std::string set;
      for (const auto& o : v.overrides) set += (set.empty() ? "" : " ") + o;
      throw ConfigError(std::string(e.what()) + " (in the variant " + set + ")");
    }
  }
  if (!rq.probes.empty()) {
    std::vector<std::string> known;
    for (const auto& p : YAML::LoadFile(rq.file)["probes"])
      if (p["name"]) known.push_back(p["name"].as<std::string>());
    for (const auto& p : rq.probes)
      if (std::find(known.begin(), known.end(), p) == known.end()) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        throw ConfigError("--probes: '" + p + "' is not a probe of " + rq.file +
                          " (probes: " + list + ")");
      }
  }
  out.out_dir =
      rq.out_dir.empty() ? "out/" + fs::path(rq.file).stem().string() + "_compare" : rq.out_dir;
  if (fs::exists(out.out_dir + "/compare.csv") && !rq.overwrite)
    throw ConfigError("compare: " + out.out_dir +
                      " holds an earlier comparison; give --overwrite to replace it");
  fs::create_directories(out.out_dir);
  run_all(rq, out.out_dir, out.variants);
  for (auto& v : out.variants) read_summary(out.out_dir + "/" + v.folder + "/summary.json", v);

  std::vector<std::string> results;
  for (const auto& r : rq.results) results.push_back("results." + r);
  if (results.empty())
    for (const auto& v : out.variants)
      for (const auto& [key, value] : v.numbers)
        if (key.rfind("results.", 0) == 0 &&
            std::find(results.begin(), results.end(), key) == results.end())
          results.push_back(key);
  for (const auto& r : rq.results) {
    bool anywhere = false;
    for (const auto& v : out.variants) anywhere = anywhere || v.numbers.count("results." + r);
    if (!anywhere) throw ConfigError("--results: '" + r + "' is in no variant's summary.json");
  }

  std::vector<std::string> columns{"variant"};
  columns.insert(columns.end(), out.varied.begin(), out.varied.end());
  columns.push_back("status");
  columns.insert(columns.end(), kCost.begin(), kCost.end());
  for (const auto& r : results) columns.push_back(r.substr(8));
  std::ostringstream csv, md;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    csv << (k ? "," : "") << columns[k];
    md << "| " << columns[k] << " ";
  }
  csv << "\n";
  md << "|\n";
  for (std::size_t k = 0; k < columns.size(); ++k) md << "|---";
  md << "|\n";
  for (const auto& v : out.variants) {
    for (const bool short_form : {false, true}) {
      std::vector<std::string> row{v.folder};
      row.insert(row.end(), v.values.begin(), v.values.end());
      row.push_back(v.exit_code == 0 ? "ok" : "failed (exit " + std::to_string(v.exit_code) + ")");
      for (const auto& c : kCost) row.push_back(cell(v, c, short_form));
      for (const auto& r : results) row.push_back(cell(v, r, short_form));
      for (std::size_t k = 0; k < row.size(); ++k) {
        if (short_form) {
          md << "| " << row[k] << " ";
          continue;
        }
        std::string field = row[k];
        if (field.find_first_of(",\"") != std::string::npos) {  // a list value: quoted
          std::string q = "\"";
          for (char c : field) q += c == '"' ? std::string("\"\"") : std::string(1, c);
          field = q + "\"";
        }
        csv << (k ? "," : "") << field;
      }
    }
    csv << "\n";
    md << "|\n";
  }
  out.markdown = md.str();
  write_text_atomically(out.out_dir + "/compare.csv", csv.str());
  std::string fixed;
  for (const auto& a : axes)
    if (a.values.size() == 1) fixed += (fixed.empty() ? "" : ", ") + a.key + "=" + a.values[0];
  write_text_atomically(out.out_dir + "/compare.md",
                        "# " + rq.file + ": " + std::to_string(out.variants.size()) + " variants" +
                            (fixed.empty() ? "" : " (every one with " + fixed + ")") + "\n\n" +
                            out.markdown);
  if (!rq.probes.empty())
    write_text_atomically(out.out_dir + "/compare_probes.csv",
                          probe_overlay(out.out_dir, out.variants, rq.probes));
  return out;
}

}  // namespace geosph
