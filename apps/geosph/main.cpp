// geosph command line: run, seepage-failure, rainfall-slope, check, compare, models, plot.
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/case/run_case.hpp"
#include "apps/case/wait_policy.hpp"
#include "apps/compare/compare.hpp"
#include "apps/rainfall_slope/rainfall_slope.hpp"
#include "core/config.hpp"
#include "core/run/runner.hpp"
#include "core/simulation.hpp"
#ifdef GEOSPH_MPI
#include "core/distributed/mpi_distribution.hpp"
#endif

namespace {

int usage(int code) {
  std::fprintf(
      code ? stderr : stdout,
      "usage:\n"
      "  geosph run CASE.yaml [--out DIR] [--threads N] [--quiet] [--set KEY=VALUE ...]\n"
      "                       [--overwrite | --restart CHECKPOINT.h5 [--force]]\n"
      "  geosph seepage-failure CASE.yaml [the options of run]\n"
      "  geosph rainfall-slope CASE.yaml [--states dry,saturated,unsaturated] [the options of "
      "run]\n"
      "  geosph check CASE.yaml [--stages] [--load-plugins] [--set KEY=VALUE ...]\n"
      "  geosph compare CASE.yaml --set KEY=V1,V2,... [--set KEY2=...] [--out DIR] [--jobs N]\n"
      "                       [--threads N] [--results A,B] [--probes P,Q] [--overwrite] "
      "[--quiet]\n"
      "  geosph models [--plugin LIBRARY.so ...]\n"
      "  geosph plot DIR [--field pressure|density|speed|NAME] [--frames last|all|K,...]\n");
  return code;
}

// Runs a plotting script of apps/scripts on a run's folder with Debian's python3 (it carries
// matplotlib and h5py); where that fails, a warning saying what is left.
void plot_script(const char* script, const std::string& dir, bool quiet, const char* without) {
  const std::string command = std::string("/usr/bin/python3 " GEOSPH_SCRIPT_DIR "/") + script +
                              " '" + dir + "'" + (quiet ? " > /dev/null" : "");
  if (std::system(command.c_str()) != 0) std::fprintf(stderr, "geosph: warning: %s\n", without);
}

// A whole number from 1 to 4096, or 0 ("1.5" or "4x" is refused, not read as 1 or 4).
int count_argument(const std::string& v) {
  const bool digits =
      !v.empty() && v.size() <= 4 &&
      std::all_of(v.begin(), v.end(), [](unsigned char c) { return std::isdigit(c); });
  const int n = digits ? std::stoi(v) : 0;
  return n >= 1 && n <= 4096 ? n : 0;
}

// The value after a flag, or exit 2 naming the flag.
std::string option_value(int& k, int argc, char** argv, const char* flag) {
  if (k + 1 >= argc) {
    std::fprintf(stderr, "geosph: %s needs a value\n", flag);
    std::exit(2);
  }
  return argv[++k];
}

// An argument that is not an option of the command: the case file, once. 0, or the exit code.
int case_file_argument(const std::string& a, std::string& file) {
  if (!a.empty() && a[0] == '-') {
    std::fprintf(stderr, "geosph: unknown option '%s'\n", a.c_str());
    return usage(2);
  }
  if (!file.empty()) {
    std::fprintf(stderr, "geosph: more than one case file given ('%s')\n", a.c_str());
    return 2;
  }
  file = a;
  return 0;
}

int compare_command(int argc, char** argv) {
  geosph::CompareRequest rq;
  rq.geosph = "/proc/self/exe";
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&](const char* flag) { return option_value(k, argc, argv, flag); };
    if (a == "--set") {
      rq.sets.push_back(value("--set"));
    } else if (a == "--out") {
      rq.out_dir = value("--out");
    } else if (a == "--jobs" || a == "--threads") {
      const std::string v = value(a.c_str());
      const int n = count_argument(v);
      if (n == 0) {
        std::fprintf(stderr, "geosph: %s expects a whole number from 1 to 4096, got '%s'\n",
                     a.c_str(), v.c_str());
        return 2;
      }
      (a == "--jobs" ? rq.jobs : rq.threads) = n;
    } else if (a == "--results" || a == "--probes") {
      for (const auto& name : geosph::split_values(value(a.c_str())))
        (a == "--results" ? rq.results : rq.probes).push_back(name);
    } else if (a == "--overwrite") {
      rq.overwrite = true;
    } else if (a == "--quiet") {
      rq.quiet = true;
    } else if (const int code = case_file_argument(a, rq.file)) {
      return code;
    }
  }
  if (rq.file.empty()) {
    std::fprintf(stderr, "geosph: no case file given\n");
    return usage(2);
  }
  try {
    const auto out = geosph::compare_case(rq);
    if (!rq.probes.empty()) {
      plot_script("geosph_compare_plot.py", out.out_dir, false,
                  "no overlay plots (python3 with matplotlib); the probes are in "
                  "compare_probes.csv");
    }
    std::printf("wrote %s/compare.csv and compare.md\n\n%s", out.out_dir.c_str(),
                out.markdown.c_str());
    for (const auto& v : out.variants)
      if (v.exit_code != 0) return 1;
    return 0;
  } catch (const geosph::ConfigError& e) {
    std::fprintf(stderr, "geosph: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "geosph: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace

namespace {
// A run-time failure: on a distributed run every rank stops at once, the message naming the rank
// where it happened (the others may be waiting for it in an exchange).
int failed(int code, const char* what, const char* message) {
#ifdef GEOSPH_MPI
  if (geosph::MpiSession::ranks() > 1) {
    std::fprintf(stderr, "geosph: rank %d of %d: %s%s\n", geosph::MpiSession::rank(),
                 geosph::MpiSession::ranks(), what, message);
    geosph::MpiSession::abort_all(code);
  }
#endif
  std::fprintf(stderr, "geosph: %s%s\n", what, message);
  return code;
}
}  // namespace

int main(int argc, char** argv) {
  geosph::start_with_passive_waits(argv);
#ifdef GEOSPH_MPI
  const geosph::MpiSession mpi(argc, argv);
  if (geosph::MpiSession::ranks() > 1 && (argc < 2 || std::strcmp(argv[1], "run") != 0)) {
    if (geosph::MpiSession::rank() == 0)
      std::fprintf(stderr, "geosph: only 'geosph run' runs on several ranks (mpirun -np N)\n");
    return 2;
  }
#endif
  // HDF5 closes what is still open at exit; after a failed write (a full disk) that crashed
  // (exit 139). Every file geosph writes is closed before it exits.
  H5dont_atexit();
  if (argc < 2) return usage(2);
  std::string cmd = argv[1];
  if (cmd == "-h" || cmd == "--help" || cmd == "help") return usage(0);
  if (cmd == "models") {
    std::vector<std::string> plugins;
    for (int k = 2; k < argc; ++k) {
      if (std::strcmp(argv[k], "--plugin") != 0 || k + 1 >= argc) {
        std::fprintf(stderr, "geosph: models takes only --plugin LIBRARY.so\n");
        return 2;
      }
      plugins.push_back(argv[++k]);
    }
    try {
      std::cout << geosph::describe_models(plugins);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "geosph: plugin %s\n", e.what());
      return 1;
    }
    return 0;
  }
  if (cmd == "plot") {
    // Debian's python3 carries matplotlib and h5py; prefer it over one earlier on PATH.
    const char* python = access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
    std::vector<char*> args{const_cast<char*>(python),
                            const_cast<char*>(GEOSPH_SCRIPT_DIR "/geosph_plot.py")};
    for (int k = 2; k < argc; ++k) args.push_back(argv[k]);
    args.push_back(nullptr);
    execvp(python, args.data());
    std::fprintf(stderr, "geosph: cannot start %s for plotting\n", python);
    return 1;
  }
  if (cmd == "compare") return compare_command(argc, argv);
  const bool seepage_failure = cmd == "seepage-failure";
  const bool rainfall_slope = cmd == "rainfall-slope";
  if (seepage_failure || rainfall_slope) cmd = "run";
  if (cmd != "run" && cmd != "check") {
    std::fprintf(stderr, "geosph: unknown command '%s'\n", cmd.c_str());
    return usage(2);
  }
  geosph::CaseRequest rq;
  rq.seepage_failure = seepage_failure;
  rq.rainfall_slope = rainfall_slope;
  std::vector<std::string> states;  // rainfall-slope --states
  bool stages = false, load_plugins = false;
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&](const char* flag) { return option_value(k, argc, argv, flag); };
    if (a == "--out") {
      rq.out_dir = value("--out");
    } else if (a == "--threads") {
      const std::string v = value("--threads");
      rq.threads = count_argument(v);
      if (rq.threads == 0) {
        std::fprintf(stderr, "geosph: --threads expects a whole number from 1 to 4096, got '%s'\n",
                     v.c_str());
        return 2;
      }
      const unsigned cores = std::thread::hardware_concurrency();
      if (cores > 0 && static_cast<unsigned>(rq.threads) > cores)
        std::fprintf(stderr,
                     "geosph: warning: --threads %d is more than this machine's %u cores; the "
                     "threads will share them and the run will be slower\n",
                     rq.threads, cores);
    } else if (a == "--states" && rainfall_slope) {
      std::stringstream list(value("--states"));
      for (std::string st; std::getline(list, st, ',');) states.push_back(st);
      if (states.empty()) {
        std::fprintf(stderr, "geosph: --states expects a list such as dry,saturated,unsaturated\n");
        return 2;
      }
    } else if (a == "--restart") {
      rq.restart = value("--restart");
    } else if (a == "--force" && cmd == "run") {
      rq.force = true;
    } else if (a == "--overwrite" && cmd == "run") {
      rq.overwrite = true;
    } else if (a == "--stages" && cmd == "check") {
      stages = true;
    } else if (a == "--load-plugins" && cmd == "check") {
      load_plugins = true;
    } else if (a == "--quiet") {
      rq.quiet = true;
    } else if (a == "--set") {
      rq.overrides.push_back(value("--set"));
    } else if (a.rfind("--set=", 0) == 0) {
      rq.overrides.push_back(a.substr(6));
    } else if (const int code = case_file_argument(a, rq.file)) {
      return code;
    }
  }
  if (rq.file.empty()) {
    std::fprintf(stderr, "geosph: no case file given\n");
    return usage(2);
  }
  try {
    if (cmd == "check") {
      const auto report = geosph::check_case(rq.file, rq.overrides, load_plugins);
      std::printf("%s: ok: %s\n", rq.file.c_str(), report.size.c_str());
      if (stages) std::printf("the stages of one step, in run order:\n%s", report.stages.c_str());
      return 0;
    }
    const auto out =
        states.empty() ? geosph::run_case(rq) : geosph::run_rainfall_slope_states(rq, states);
#ifdef GEOSPH_MPI
    if (geosph::MpiSession::rank() > 0) return 0;
#endif
    if (!rq.quiet) std::printf("wrote %s\n%s\n", out.out_dir.c_str(), out.summary.str().c_str());
    if (out.results.count("rainfall_slope.time_to_failure") || !states.empty()) {
      plot_script("geosph_rainfall_plot.py", out.out_dir, rq.quiet,
                  "no rainfall-slope plots (python3 with matplotlib); the results are in "
                  "summary.json");
    }
    if (out.results.count("seepage_failure.critical_head")) {
      plot_script("geosph_heave_plot.py", out.out_dir, rq.quiet,
                  "no heave plots (python3 with matplotlib and h5py); the results are in "
                  "summary.json");
    }
    return 0;
  } catch (const geosph::ConfigError& e) {
    // Every rank read the same case and stops at the same error: the first says it.
#ifdef GEOSPH_MPI
    if (geosph::MpiSession::rank() > 0) return 2;
#endif
    std::fprintf(stderr, "geosph: %s\n", e.what());
    return 2;
  } catch (const geosph::Interrupted& e) {
#ifdef GEOSPH_MPI
    if (geosph::MpiSession::rank() > 0) return 130;
#endif
    std::fprintf(stderr, "\ngeosph: %s\n", e.what());
    return 130;
  } catch (const geosph::SimulationError& e) {
    return failed(1, "run stopped: ", e.what());
  } catch (const std::exception& e) {
    return failed(1, "error: ", e.what());
  } catch (...) {
    return failed(1, "error: ", "an exception that is not a std::exception (thrown by a plugin?)");
  }
}
