// Files are written under a temporary name and renamed into place, so that a killed run never
// leaves a half-written frame, table or summary behind.
#pragma once

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace geosph {

// A failed write of an output: the run stops (exit 1) naming the file and the system's reason.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The reason of the last failed system call, e.g. "No space left on device".
inline std::string os_error() {
  return errno ? std::strerror(errno) : "unknown reason";
}

// A write that failed: the partial file is removed, never renamed into place, and the run stops
// naming it and the system's reason (`why`, taken before anything else can change errno).
[[noreturn]] inline void discard_failed_write(const std::string& partial, const std::string& what,
                                              const std::string& why = os_error()) {
  std::error_code ec;
  std::filesystem::remove(partial, ec);
  throw WriteError(what + ": " + why);
}

inline std::string temporary_name(const std::string& path) {
  return path + ".tmp";
}

// A file that cannot be moved into place is removed: nothing is left under a temporary name.
inline void commit_file(const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(temporary_name(path), path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary_name(path), ignored);
    throw WriteError("cannot move " + temporary_name(path) + " to " + path + ": " + ec.message());
  }
}

// Never renames a file that was not written whole: on a failed write the partial one is removed.
inline void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = temporary_name(path);
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw WriteError("cannot write " + tmp + ": " + os_error());
    out << text;
    out.flush();
    if (out) out.close();
    if (!out) discard_failed_write(tmp, "cannot write " + tmp);
  }
  commit_file(path);
}

}  // namespace geosph
