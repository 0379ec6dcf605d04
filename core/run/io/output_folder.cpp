#include "core/run/io/output_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/config.hpp"

namespace geosph {

namespace fs = std::filesystem;

namespace {

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string new_run_id() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  return std::string(stamp) + "-" + host_name() + "-" + std::to_string(getpid());
}

// What a run of the case leaves in its folder (never anything else: --overwrite removes these).
std::vector<fs::path> earlier_outputs(const fs::path& dir, const std::string& case_name) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    const bool ours = n == "summary.json" || n == "probes.csv" || n == "checkpoints" ||
                      n == "strength_reduction.csv" || n == "probes.png" ||
                      n.rfind("snapshot_", 0) == 0 ||
                      (n.rfind(case_name + ".", 0) == 0 &&
                       (n.ends_with(".pvd") || n.ends_with(".h5") || n.ends_with(".h5.part") ||
                        n.ends_with(".resolved.yaml") || n.ends_with(".tmp"))) ||
                      (n.rfind(case_name + "_", 0) == 0 && n.ends_with(".vtp")) ||
                      (n.rfind("srf_", 0) == 0 && e.is_directory());
    if (ours) out.push_back(e.path());
  }
  return out;
}

// The pid of a lock's run while it still runs (a run on another machine cannot be asked, so it
// counts as running); 0 when the lock is stale.
pid_t running_owner(const std::string& lock, std::string& holder) {
  std::ifstream in(lock);
  pid_t pid = 0;
  std::string host, id;
  in >> pid >> host >> id;
  holder = id.empty() ? "an unknown run" : "run " + id;
  if (pid <= 0 || host.empty()) return 0;
  if (host != host_name()) return pid;
  return kill(pid, 0) == 0 || errno == EPERM ? pid : 0;
}

// Takes the lock `path` for this run (a killed run's lock is taken over); throws when a live run
// holds it.
void take_lock(const std::string& path, const std::string& dir, const std::string& run_id) {
  for (int attempt = 0;; ++attempt) {
    const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      const std::string text = std::to_string(getpid()) + " " + host_name() + " " + run_id + "\n";
      const bool ok = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
      const std::string why = std::strerror(errno);
      close(fd);
      if (ok) return;
      unlink(path.c_str());
      throw ConfigError(path + ": cannot write the output folder's lock: " + why);
    }
    if (errno != EEXIST || attempt > 0)
      throw ConfigError(path + ": cannot take the output folder's lock: " + std::strerror(errno));
    std::string holder;
    if (const pid_t pid = running_owner(path, holder); pid > 0)
      throw ConfigError(dir + ": the output folder is in use by " + holder + " (pid " +
                        std::to_string(pid) + "); give another --out or wait for it");
    unlink(path.c_str());  // a run that was killed left it
  }
}

// Refuses (fresh) or removes (overwrite) what an earlier run of the case left in the folder.
void clear_earlier_run(const std::string& dir, const std::string& case_name, FolderUse use) {
  if (use == FolderUse::resume) return;
  const auto earlier = earlier_outputs(dir, case_name);
  if (earlier.empty()) return;
  if (use == FolderUse::fresh) {
    std::string names;
    for (std::size_t k = 0; k < earlier.size() && k < 4; ++k)
      names += (k ? ", " : "") + earlier[k].filename().string();
    if (earlier.size() > 4) names += ", ...";
    throw ConfigError(dir + ": the output folder holds an earlier run (" + names +
                      "); give another --out, --overwrite to replace it, or --restart "
                      "CHECKPOINT to continue it");
  }
  for (const auto& p : earlier) {
    std::error_code ec;
    fs::remove_all(p, ec);
    if (ec)
      throw ConfigError(p.string() + ": cannot remove the earlier run's file: " + ec.message());
  }
}

}  // namespace

OutputFolder::OutputFolder(const std::string& dir, const std::string& case_name, FolderUse use)
    : lock_((fs::path(dir) / ".geosph.lock").string()), run_id_(new_run_id()) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError(dir + ": cannot create the output folder: " + ec.message());
  take_lock(lock_, dir, run_id_);
  try {
    clear_earlier_run(dir, case_name, use);
  } catch (...) {
    unlink(lock_.c_str());  // the destructor does not run for a constructor that throws
    throw;
  }
}

OutputFolder::~OutputFolder() {
  unlink(lock_.c_str());
}

}  // namespace geosph
