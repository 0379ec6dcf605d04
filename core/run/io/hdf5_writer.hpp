// All fields of every layer per frame, with units, and the resolved case as attributes.
// The file grows under <name>.part during the run and is renamed when the run ends.
#pragma once

#include <memory>
#include <string>

#include "core/world.hpp"

namespace geosph {

class Hdf5Writer {
 public:
  Hdf5Writer(std::string path, const std::string& case_text, const std::string& resolved_case,
             int dimension);
  // Reopens the file of an earlier run (finished or not) and drops its frames from `first_frame`
  // on, so a restart appends where its checkpoint was taken. Starts a new file when none exists.
  static std::unique_ptr<Hdf5Writer> resume(std::string path, const std::string& case_text,
                                            const std::string& resolved_case, int dimension,
                                            int first_frame);
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  template <int D>
  void write_frame(const World<D>& w, int frame);
  void close();  // flushes and renames into place

 private:
  Hdf5Writer() = default;
  std::string path_;
  long file_ = -1;
  long frames_ = -1;
  bool failed_ = false;  // a write failed: no more frames, and never renamed into place
};

}  // namespace geosph
