// Files are written under a temporary name and renamed into place, so that a killed run never
// leaves a half-written frame, table or summary behind.
#pragma once

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace geosph {

inline std::string temporary_name(const std::string& path) {
  return path + ".tmp";
}

inline void commit_file(const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(temporary_name(path), path, ec);
  if (ec)
    throw std::runtime_error("cannot move " + temporary_name(path) + " to " + path + ": " +
                             ec.message());
}

inline void write_text_atomically(const std::string& path, const std::string& text) {
  {
    std::ofstream out(temporary_name(path), std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temporary_name(path));
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("write failed: " + temporary_name(path));
  }
  commit_file(path);
}

}  // namespace geosph
