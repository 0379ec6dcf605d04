// Faults while a run writes (a full disk, a failing device, a refused rename), injected at
// chosen points by a preloaded library (tests/fault/fault_injection.c): the run stops with exit
// 1 naming the file, the system's reason and the last good checkpoint, leaves no partial file
// under a final name, and restarted from that checkpoint ends bit for bit as the run that met
// no fault.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/case/case_builder.hpp"
#include "core/run/io/checkpoint.hpp"
#include "tests/output_files.hpp"

using namespace geosph;
using testing_support::expect_same_state;
using testing_support::without_run_id;
namespace fs = std::filesystem;
using testing_support::checkpoints_in;
using testing_support::read_text;
using testing_support::sheet_pile;

namespace {
const std::string geosph_binary = GEOSPH_BINARY;
const std::string shim = FAULT_INJECTION_LIBRARY;
const std::string args =
    " --quiet --threads 1 --set particles.dx=0.04 --set time.end=0.4"
    " --set output.frame_interval=0.1 --set output.checkpoint_interval=0.1"
    " --set output.checkpoints_kept=10";

fs::path scratch(const std::string& name) {
  return fs::path(testing::TempDir()) / name;
}

// Runs geosph with `env` before it (the fault's settings); returns the exit code, and the output.
int geosph(const std::string& env, const std::string& extra, std::string& log,
           const std::string& tag) {
  const fs::path log_file = scratch("geosph_fault_" + tag + ".log");
  const std::string command = env + " " + geosph_binary + " run " + sheet_pile + args + extra +
                              " > " + log_file.string() + " 2>&1";
  const int status = std::system(command.c_str());
  log = read_text(log_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The particle state a checkpoint holds, every field.
World<2> state_of(const fs::path& checkpoint) {
  return testing_support::load_checkpoint(checkpoint, sheet_pile, {"particles.dx=0.04"});
}

// The run that meets no fault (one for each test: ctest runs them side by side).
fs::path whole_run(const std::string& tag) {
  const fs::path o = scratch("geosph_fault_whole_" + tag);
  fs::remove_all(o);
  std::string log;
  EXPECT_EQ(geosph("", " --out " + o.string(), log, tag), 0) << log;
  return o;
}

struct Fault {
  std::string name;
  std::string path;  // a part of the failing file's path; "<checkpoint 2>": the second one's .tmp
  std::string op;    // write or rename
  int call;          // the first matching call that fails
  std::string error, reason;
};

void PrintTo(const Fault& f, std::ostream* os) {
  *os << f.name << " (" << f.path << ")";
}

class FaultInjection : public testing::TestWithParam<Fault> {};

TEST_P(FaultInjection, StopsCleanlyAndRestartsBitForBit) {
  const Fault& f = GetParam();
  const fs::path whole = whole_run(f.name);
  std::string path = f.path;
  if (path == "<checkpoint 2>") {
    const auto cps = checkpoints_in(whole);
    ASSERT_GE(cps.size(), 3u);
    path = cps[1].filename().string() + ".tmp";
  }
  const fs::path out = scratch("geosph_fault_" + f.name);
  fs::remove_all(out);
  // A sanitizer's runtime must come first among the libraries, unless told to allow this one.
  const std::string asan = std::getenv("ASAN_OPTIONS") ? std::getenv("ASAN_OPTIONS") : "";
  const std::string env =
      "LD_PRELOAD=" + shim + " ASAN_OPTIONS=" + asan + (asan.empty() ? "" : ":") +
      "verify_asan_link_order=0" + " GEOSPH_FAULT_PATH=" + path + " GEOSPH_FAULT_OP=" + f.op +
      " GEOSPH_FAULT_CALL=" + std::to_string(f.call) + " GEOSPH_FAULT_ERRNO=" + f.error;
  std::string log;
  ASSERT_EQ(geosph(env, " --out " + out.string(), log, f.name), 1) << log;
  EXPECT_NE(log.find(path), std::string::npos) << log;
  EXPECT_NE(log.find(f.reason), std::string::npos) << log;
  EXPECT_EQ(log.find("Segmentation"), std::string::npos) << log;
  const auto at = log.find("the last good checkpoint is ");
  ASSERT_NE(at, std::string::npos) << log;
  const std::string last = log.substr(at + 28, log.find_first_of("\n;", at + 28) - at - 28);
  ASSERT_TRUE(fs::exists(last)) << last;
  EXPECT_NO_THROW(state_of(last)) << last;
  // Nothing half-written is left under a final name: partial files are removed or kept aside.
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path() << " was left behind";
  EXPECT_FALSE(fs::exists(out / "summary.json"));

  ASSERT_EQ(geosph("", " --out " + out.string() + " --restart " + last, log, f.name), 0) << log;
  EXPECT_EQ(read_text(whole / "probes.csv"), read_text(out / "probes.csv"));
  EXPECT_EQ(without_run_id(read_text(whole / "sheet_pile.pvd")),
            without_run_id(read_text(out / "sheet_pile.pvd")));
  expect_same_state(state_of(checkpoints_in(whole).back()), state_of(checkpoints_in(out).back()));
}

INSTANTIATE_TEST_SUITE_P(
    Faults, FaultInjection,
    testing::Values(
        Fault{"probes", "probes.csv", "write", 12, "ENOSPC", "No space left on device"},
        Fault{"checkpoint", "<checkpoint 2>", "write", 1, "EIO", "Input/output error"},
        Fault{"fields", "sheet_pile.h5.part", "write", 130, "ENOSPC", "No space left on device"},
        Fault{"frame", "sheet_pile_water_00002.vtp", "write", 1, "EDQUOT", "Disk quota exceeded"},
        Fault{"frame_rename", "sheet_pile_tank_00003.vtp", "rename", 1, "EIO",
              "Input/output error"},
        Fault{"collection", "sheet_pile.pvd", "write", 3, "ENOSPC", "No space left on device"},
        Fault{"summary", "summary.json", "write", 1, "ENOSPC", "No space left on device"}),
    [](const testing::TestParamInfo<Fault>& info) { return info.param.name; });

}  // namespace
