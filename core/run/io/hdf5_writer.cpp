#include "core/run/io/hdf5_writer.hpp"

#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "core/run/io/atomic_file.hpp"
#include "core/run/io/hdf5_helpers.hpp"

namespace geosph {

namespace {
std::string part_name(const std::string& p) {
  return p + ".part";
}

// False where HDF5 failed (a full disk, say): the caller names the file.
bool dataset(hid_t group, const std::string& name, hid_t type, const void* data, hsize_t rows,
             hsize_t cols, const std::string& units) {
  hsize_t dims[2] = {rows, cols};
  hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
  hid_t ds = H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  bool ok = ds >= 0;
  if (ok && rows > 0) ok = H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
  if (ok) hdf5::string_attribute(ds, "units", units);
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(space);
  return ok;
}

// Units of the named fields geosph declares; a law's or a plugin's own fields stay "-".
std::string field_units(const std::string& key) {
  const std::string rate = "_rate";
  if (key.size() > rate.size() && key.compare(key.size() - rate.size(), rate.size(), rate) == 0) {
    const std::string of = field_units(key.substr(0, key.size() - rate.size()));
    return of == "-" ? "-" : of + "/s";
  }
  if (key.rfind("stress", 0) == 0 || key == "pore_pressure") return "Pa";
  if (key == "displacement") return "m";
  if (key == "xsph_velocity" || key == "velocity_previous") return "m/s";
  if (key == "density_previous") return "kg/m^3";
  return "-";
}

}  // namespace

Hdf5Writer::Hdf5Writer(std::string path, const std::string& case_text,
                       const std::string& resolved_case, int dimension)
    : path_(std::move(path)) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  errno = 0;
  file_ = H5Fcreate(part_name(path_).c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw WriteError("cannot create " + part_name(path_) + ": " + os_error());
  hdf5::string_attribute(file_, "case", case_text);
  hdf5::string_attribute(file_, "resolved_case", resolved_case);
  hdf5::string_attribute(file_, "sign_convention",
                         "tension positive; pressure positive in compression");
  hdf5::double_attribute(file_, "dimension", dimension);
  frames_ = H5Gcreate2(file_, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
}

std::unique_ptr<Hdf5Writer> Hdf5Writer::resume(std::string path, const std::string& case_text,
                                               const std::string& resolved_case, int dimension,
                                               int first_frame) {
  namespace fs = std::filesystem;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::error_code ec;
  if (fs::exists(path) && !fs::exists(part_name(path))) fs::rename(path, part_name(path), ec);
  if (!fs::exists(part_name(path)) || H5Fis_hdf5(part_name(path).c_str()) <= 0)
    return std::make_unique<Hdf5Writer>(path, case_text, resolved_case, dimension);
  std::unique_ptr<Hdf5Writer> w(new Hdf5Writer());
  w->path_ = path;
  w->file_ = H5Fopen(part_name(path).c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (w->file_ < 0) throw std::runtime_error("cannot reopen " + part_name(path));
  w->frames_ = H5Gopen2(w->file_, "frames", H5P_DEFAULT);
  if (w->frames_ < 0) throw std::runtime_error(part_name(path) + " has no frames group");
  for (int f = first_frame;; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d", f);
    if (H5Lexists(w->frames_, name, H5P_DEFAULT) <= 0) break;
    H5Ldelete(w->frames_, name, H5P_DEFAULT);
  }
  return w;
}

Hdf5Writer::~Hdf5Writer() {
  try {
    close();
  } catch (...) {
  }
}

// Renamed into place only when it closed cleanly: a file that failed stays <name>.part.
void Hdf5Writer::close() {
  if (file_ < 0) return;
  errno = 0;
  const bool group_closed = H5Gclose(frames_) >= 0;
  const bool file_closed = H5Fclose(file_) >= 0;  // whatever the group did: never left open
  const bool ok = !failed_ && group_closed && file_closed;
  file_ = -1;
  if (!ok) throw WriteError("cannot finish " + part_name(path_) + ": " + os_error());
  std::error_code ec;
  std::filesystem::rename(part_name(path_), path_, ec);
  if (ec)
    throw WriteError("cannot move " + part_name(path_) + " to " + path_ + ": " + ec.message());
}

template <int D>
void Hdf5Writer::write_frame(const World<D>& w, int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d", frame);
  if (file_ < 0 || failed_) return;
  errno = 0;
  bool ok = true;
  hid_t g = H5Gcreate2(frames_, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) {
    failed_ = true;
    throw WriteError("cannot write frame " + std::string(name) + " to " + part_name(path_) + ": " +
                     os_error());
  }
  hdf5::double_attribute(g, "time", w.t);
  hdf5::double_attribute(g, "step", static_cast<double>(w.step));
  for (const auto& L : w.layers) {
    hid_t lg = H5Gcreate2(g, L.name().c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t n = L.size();
    ok = ok && lg >= 0;
    ok = ok && dataset(lg, "x", H5T_NATIVE_DOUBLE, hdf5::flatten<D>(L.x).data(), n, D, "m");
    ok = ok && dataset(lg, "v", H5T_NATIVE_DOUBLE, hdf5::flatten<D>(L.v).data(), n, D, "m/s");
    ok = ok && dataset(lg, "p", H5T_NATIVE_DOUBLE, L.p.data(), n, 1, "Pa");
    ok = ok && dataset(lg, "rho", H5T_NATIVE_DOUBLE, L.rho.data(), n, 1, "kg/m^3");
    ok = ok && dataset(lg, "m", H5T_NATIVE_DOUBLE, L.m.data(), n, 1, "kg");
    ok = ok && dataset(lg, "id", H5T_NATIVE_INT64, L.id.data(), n, 1, "-");
    for (const auto& [key, f] : L.scalars())
      ok = ok && dataset(lg, key, H5T_NATIVE_DOUBLE, f.data(), n, 1, field_units(key));
    for (const auto& [key, f] : L.vectors())
      ok = ok &&
           dataset(lg, key, H5T_NATIVE_DOUBLE, hdf5::flatten<D>(f).data(), n, D, field_units(key));
    // Tensors as N x 9, row-major (xx, xy, xz, yx, ...); stress in Pa, tension positive.
    for (const auto& [key, f] : L.tensors()) {
      std::vector<double> flat;
      flat.reserve(f.size() * 9);
      for (const auto& t : f)
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) flat.push_back(t(a, b));
      ok = ok && dataset(lg, key, H5T_NATIVE_DOUBLE, flat.data(), n, 9, field_units(key));
    }
    if (lg >= 0) H5Gclose(lg);
  }
  H5Gclose(g);
  ok = ok && H5Fflush(file_, H5F_SCOPE_GLOBAL) >= 0;
  if (!ok) {
    failed_ = true;
    throw WriteError("cannot write frame " + std::string(name) + " to " + part_name(path_) + ": " +
                     os_error());
  }
}

template void Hdf5Writer::write_frame<2>(const World<2>&, int);
template void Hdf5Writer::write_frame<3>(const World<3>&, int);

}  // namespace geosph
