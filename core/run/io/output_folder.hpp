// A run owns its output folder: a lock file naming the run (a second run into a busy folder is
// refused, naming the other), a run id for the files it writes, and a fresh folder unless the
// run continues an earlier one (--restart) or replaces it (--overwrite), so that two runs'
// files are never mixed.
#pragma once

#include <string>

namespace geosph {

enum class FolderUse { fresh, overwrite, resume };

class OutputFolder {
 public:
  // Creates the folder, takes its lock and checks (fresh) or clears (overwrite) what an earlier
  // run of `case_name` left there; throws ConfigError on a busy folder or an earlier run's files.
  OutputFolder(const std::string& dir, const std::string& case_name, FolderUse use);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& run_id() const { return run_id_; }

 private:
  std::string lock_, run_id_;
};

}  // namespace geosph
