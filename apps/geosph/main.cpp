// geosph command line: run, check, models.
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "apps/case/run_case.hpp"
#include "core/config.hpp"
#include "core/run/runner.hpp"
#include "core/simulation.hpp"

namespace {

int usage(int code) {
  std::fprintf(
      code ? stderr : stdout,
      "usage:\n"
      "  geosph run CASE.yaml [--out DIR] [--threads N] [--quiet] [--set KEY=VALUE ...]\n"
      "                       [--overwrite | --restart CHECKPOINT.h5 [--force]]\n"
      "  geosph check CASE.yaml [--stages] [--load-plugins] [--set KEY=VALUE ...]\n"
      "  geosph models [--plugin LIBRARY.so ...]\n"
      "  geosph plot DIR [--field pressure|density|speed|NAME] [--frames last|all|K,...]\n");
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  // HDF5 closes what is still open at exit; after a failed write (a full disk) that crashed
  // (exit 139). Every file geosph writes is closed before it exits.
  H5dont_atexit();
  if (argc < 2) return usage(2);
  const std::string cmd = argv[1];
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
  if (cmd != "run" && cmd != "check") {
    std::fprintf(stderr, "geosph: unknown command '%s'\n", cmd.c_str());
    return usage(2);
  }
  geosph::CaseRequest rq;
  bool stages = false, load_plugins = false;
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&](const char* flag) -> std::string {
      if (k + 1 >= argc) {
        std::fprintf(stderr, "geosph: %s needs a value\n", flag);
        std::exit(2);
      }
      return argv[++k];
    };
    if (a == "--out") {
      rq.out_dir = value("--out");
    } else if (a == "--threads") {
      const std::string v = value("--threads");
      // A whole number from 1 to 4096: "1.5" or "4x" is refused, not read as 1 or 4.
      const bool digits =
          !v.empty() && v.size() <= 4 &&
          std::all_of(v.begin(), v.end(), [](unsigned char c) { return std::isdigit(c); });
      rq.threads = digits ? std::stoi(v) : 0;
      if (rq.threads < 1 || rq.threads > 4096) {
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
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "geosph: unknown option '%s'\n", a.c_str());
      return usage(2);
    } else if (rq.file.empty()) {
      rq.file = a;
    } else {
      std::fprintf(stderr, "geosph: more than one case file given ('%s')\n", a.c_str());
      return 2;
    }
  }
  if (rq.file.empty()) {
    std::fprintf(stderr, "geosph: no case file given\n");
    return usage(2);
  }
  try {
    if (cmd == "check") {
      const std::string list = geosph::check_case(rq.file, rq.overrides, load_plugins);
      if (stages)
        std::printf("%s: ok; the stages of one step, in run order:\n%s", rq.file.c_str(),
                    list.c_str());
      else
        std::printf("%s: ok\n", rq.file.c_str());
      return 0;
    }
    const auto out = geosph::run_case(rq);
    if (!rq.quiet) std::printf("wrote %s\n%s\n", out.out_dir.c_str(), out.summary.str().c_str());
    return 0;
  } catch (const geosph::ConfigError& e) {
    std::fprintf(stderr, "geosph: %s\n", e.what());
    return 2;
  } catch (const geosph::Interrupted& e) {
    std::fprintf(stderr, "\ngeosph: %s\n", e.what());
    return 130;
  } catch (const geosph::SimulationError& e) {
    std::fprintf(stderr, "geosph: run stopped: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "geosph: error: %s\n", e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr,
                 "geosph: error: an exception that is not a std::exception (thrown by a "
                 "plugin?)\n");
    return 1;
  }
}
