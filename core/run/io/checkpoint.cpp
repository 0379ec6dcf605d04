#include "core/run/io/checkpoint.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/run/io/atomic_file.hpp"
#include "core/run/io/hdf5_helpers.hpp"

namespace geosph {

namespace {

struct H5Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr double kFormat = 2;

// Chunked with a Fletcher-32 checksum per chunk: a flipped byte fails the read.
void write_doubles(hid_t g, const std::string& name, const double* data, hsize_t rows,
                   hsize_t cols) {
  hsize_t dims[2] = {rows, cols};
  hid_t space = H5Screate_simple(2, dims, nullptr);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (rows * cols > 0) {
    hsize_t chunk[2] = {std::min<hsize_t>(rows, 65536), cols};
    H5Pset_chunk(dcpl, 2, chunk);
    H5Pset_fletcher32(dcpl);
  }
  hid_t ds = H5Dcreate2(g, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  if (ds < 0) throw H5Error("cannot create dataset " + name);
  if (rows * cols > 0 && H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw H5Error("cannot write dataset " + name);
  H5Dclose(ds);
  H5Sclose(space);
}

std::vector<double> read_doubles(hid_t g, const std::string& name, hsize_t& rows, hsize_t& cols) {
  hid_t ds = H5Dopen2(g, name.c_str(), H5P_DEFAULT);
  if (ds < 0) throw H5Error("no dataset " + name);
  hid_t space = H5Dget_space(ds);
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  rows = dims[0];
  cols = dims[1];
  if (H5Sget_simple_extent_ndims(space) != 2 || dims[0] > (hsize_t{1} << 32) || dims[1] > 9) {
    H5Sclose(space);
    H5Dclose(ds);
    throw H5Error("dataset " + name + " has an impossible shape");
  }
  std::vector<double> out(rows * cols);
  if (!out.empty() && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    throw H5Error("cannot read dataset " + name + " (damaged: its checksum fails)");
  H5Sclose(space);
  H5Dclose(ds);
  return out;
}

template <class V, int N>
void unflatten(const std::vector<double>& f, std::vector<V>& v, hsize_t rows, hsize_t cols,
               const std::string& name) {
  if (cols != static_cast<hsize_t>(N)) throw H5Error("dataset " + name + " has the wrong width");
  v.resize(rows);
  for (hsize_t i = 0; i < rows; ++i)
    for (int k = 0; k < N; ++k) v[i].data()[k] = f[i * N + k];
}

double read_attr(hid_t obj, const char* name) {
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) throw H5Error(std::string("no attribute ") + name);
  double v = 0;
  const herr_t ok = H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  if (ok < 0 || !std::isfinite(v)) throw H5Error(std::string("attribute ") + name + " unreadable");
  return v;
}

// A count kept as a double: a whole number from 0 to `largest`.
std::size_t read_count(hid_t obj, const char* name, double largest) {
  const double v = read_attr(obj, name);
  if (!(v >= 0.0 && v <= largest && v == std::floor(v)))
    throw H5Error(std::string("attribute ") + name + " = " + std::to_string(v) +
                  " is not a count from 0 to " + std::to_string(largest));
  return static_cast<std::size_t>(v);
}

std::string read_string_attr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return {};
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  hid_t type = H5Aget_type(a);
  const std::size_t size = H5Tget_size(type);
  std::string out(size, '\0');
  hid_t mem = H5Tcopy(H5T_C_S1);
  H5Tset_size(mem, size);
  const herr_t ok = H5Aread(a, mem, out.data());
  H5Tclose(mem);
  H5Tclose(type);
  H5Aclose(a);
  if (ok < 0) throw H5Error(std::string("attribute ") + name + " unreadable");
  out.resize(std::strlen(out.c_str()));
  return out;
}

// "key: value" lines by key.
std::map<std::string, std::string> by_key(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(": ");
    if (colon != std::string::npos) out[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return out;
}

// The keys whose values differ, as "key: now (checkpoint: then)", at most a few.
std::string differences(const std::string& now, const std::string& then) {
  const auto a = by_key(now), b = by_key(then);
  std::vector<std::string> out;
  auto value = [](const std::map<std::string, std::string>& m, const std::string& k) {
    const auto it = m.find(k);
    return it == m.end() ? std::string("absent") : it->second;
  };
  std::set<std::string> keys;
  for (const auto& [k, v] : a) keys.insert(k);
  for (const auto& [k, v] : b) keys.insert(k);
  for (const auto& k : keys)
    if (value(a, k) != value(b, k))
      out.push_back(k + ": " + value(a, k) + " (checkpoint: " + value(b, k) + ")");
  std::string text;
  for (std::size_t k = 0; k < out.size() && k < 5; ++k) text += (k ? "; " : "") + out[k];
  if (out.size() > 5) text += "; and " + std::to_string(out.size() - 5) + " more";
  return text;
}

std::vector<std::string> children(hid_t g) {
  std::vector<std::string> names;
  H5Literate(
      g, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->push_back(name);
        return 0;
      },
      &names);
  return names;
}

}  // namespace

std::string physics_of(const std::string& resolved_text) {
  std::string out;
  std::istringstream in(resolved_text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("time.end:", 0) == 0 || line.rfind("output.", 0) == 0 ||
        line.rfind("probes.", 0) == 0 || line.rfind("description:", 0) == 0)
      continue;
    const auto comment = line.find("  # default");
    out += (comment == std::string::npos ? line : line.substr(0, comment)) + "\n";
  }
  return out;
}

template <int D>
void write_checkpoint(const std::string& path, const World<D>& w, const StateMap& state,
                      const std::string& case_text, const std::string& physics,
                      const std::string& run_id) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string tmp = temporary_name(path);
  errno = 0;
  hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) discard_failed_write(tmp, "cannot create checkpoint " + tmp);
  try {
    hdf5::double_attribute(f, "format", kFormat);
    hdf5::double_attribute(f, "dimension", D);
    hdf5::double_attribute(f, "t", w.t);
    hdf5::double_attribute(f, "dt", w.dt);
    hdf5::double_attribute(f, "step", static_cast<double>(w.step));
    hdf5::string_attribute(f, "case", case_text);
    hdf5::string_attribute(f, "physics", physics);
    if (!run_id.empty()) hdf5::string_attribute(f, "run_id", run_id);
    hid_t layers = H5Gcreate2(f, "layers", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (const auto& L : w.layers) {
      hid_t g = H5Gcreate2(layers, L.name().c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      const hsize_t n = L.size();
      hdf5::double_attribute(g, "halo_count", static_cast<double>(L.halo_count));
      hdf5::double_attribute(g, "next_id", static_cast<double>(L.next_id()));  // exact below 2^53
      write_doubles(g, "x", hdf5::flatten<D>(L.x).data(), n, D);
      write_doubles(g, "v", hdf5::flatten<D>(L.v).data(), n, D);
      write_doubles(g, "a", hdf5::flatten<D>(L.a).data(), n, D);
      write_doubles(g, "m", L.m.data(), n, 1);
      write_doubles(g, "rho", L.rho.data(), n, 1);
      write_doubles(g, "drho", L.drho.data(), n, 1);
      write_doubles(g, "p", L.p.data(), n, 1);
      std::vector<double> ids(L.id.begin(), L.id.end());  // exact below 2^53
      write_doubles(g, "id", ids.data(), n, 1);
      hid_t s = H5Gcreate2(g, "scalars", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      for (const auto& [k, v] : L.scalars()) write_doubles(s, k, v.data(), n, 1);
      H5Gclose(s);
      hid_t vv = H5Gcreate2(g, "vectors", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      for (const auto& [k, v] : L.vectors()) write_doubles(vv, k, hdf5::flatten<D>(v).data(), n, D);
      H5Gclose(vv);
      hid_t t = H5Gcreate2(g, "tensors", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      for (const auto& [k, v] : L.tensors()) write_doubles(t, k, hdf5::flatten<9>(v).data(), n, 9);
      H5Gclose(t);
      H5Gclose(g);
    }
    H5Gclose(layers);
    hid_t st = H5Gcreate2(f, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (const auto& [k, v] : state) write_doubles(st, k, v.data(), v.size(), 1);
    H5Gclose(st);
  } catch (const H5Error& e) {
    const std::string why = os_error();
    H5Fclose(f);
    discard_failed_write(tmp, "checkpoint " + tmp + ": " + e.what(), why);
  }
  if (H5Fclose(f) < 0) discard_failed_write(tmp, "cannot finish checkpoint " + tmp);
  commit_file(path);
}

template <int D>
std::string read_checkpoint(const std::string& path, World<D>& w, StateMap& state,
                            const std::string& physics, bool force) {
  std::string forced;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw std::runtime_error(path + ": not a readable HDF5 checkpoint");
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error(path + ": cannot open the checkpoint");
  try {
    const double format = H5Aexists(f, "format") > 0 ? read_attr(f, "format") : 1.0;
    if (format > kFormat)
      throw H5Error("it has format " + std::to_string(static_cast<int>(format)) +
                    ", newer than this geosph reads (" + std::to_string(static_cast<int>(kFormat)) +
                    ")");
    if (static_cast<int>(read_attr(f, "dimension")) != D)
      throw H5Error("it was written by a " +
                    std::to_string(static_cast<int>(read_attr(f, "dimension"))) + "D case");
    const double t = read_attr(f, "t"), dt = read_attr(f, "dt");
    if (!(t >= 0.0 && t < 1e12))
      throw H5Error("its time t = " + std::to_string(t) + " s is not a time");
    if (!(dt > 0.0 && dt < 1e6))
      throw H5Error("its time step " + std::to_string(dt) + " s is not one");
    const std::size_t step = read_count(f, "step", 9007199254740992.0);
    const std::string then = read_string_attr(f, "physics");
    if (!physics.empty() && !then.empty() && physics != then) {
      const std::string diff = differences(physics, then);
      if (!force)
        throw H5Error("the case differs from the one it was written by: " + diff +
                      " (continue anyway with --force)");
      forced = diff;
    }
    hid_t layers = H5Gopen2(f, "layers", H5P_DEFAULT);
    if (layers < 0) throw H5Error("no layers group");
    const auto names = children(layers);
    for (const auto& n : names)
      if (!w.has_layer(n)) throw H5Error("layer '" + n + "' is not in this case");
    for (auto& L : w.layers) {
      if (H5Lexists(layers, L.name().c_str(), H5P_DEFAULT) <= 0)
        throw H5Error("layer '" + L.name() + "' of this case is not in the checkpoint");
      hid_t g = H5Gopen2(layers, L.name().c_str(), H5P_DEFAULT);
      hsize_t rows = 0, cols = 0;
      auto x = read_doubles(g, "x", rows, cols);
      L.resize(rows);
      unflatten<Vec<D>, D>(x, L.x, rows, cols, "x");
      const hsize_t n = L.x.size();
      // Every array of the layer one row per particle: a short one would be read past its end.
      auto column = [&](hid_t grp, const std::string& name, hsize_t width) {
        hsize_t r = 0, c = 0;
        auto data = read_doubles(grp, name, r, c);
        if (r != n || c != width)
          throw H5Error("layer '" + L.name() + "': " + name + " has " + std::to_string(r) + " x " +
                        std::to_string(c) + " numbers, not " + std::to_string(n) + " x " +
                        std::to_string(width));
        return data;
      };
      unflatten<Vec<D>, D>(column(g, "v", D), L.v, n, D, "v");
      unflatten<Vec<D>, D>(column(g, "a", D), L.a, n, D, "a");
      L.m = column(g, "m", 1);
      L.rho = column(g, "rho", 1);
      L.drho = column(g, "drho", 1);
      L.p = column(g, "p", 1);
      const auto ids = column(g, "id", 1);
      L.id.assign(ids.begin(), ids.end());
      L.halo_count = read_count(g, "halo_count", static_cast<double>(n));
      if (H5Aexists(g, "next_id") > 0) {
        L.set_next_id(static_cast<std::int64_t>(read_attr(g, "next_id")));
      } else {  // written before ids were kept: the next after the largest
        std::int64_t next = 0;
        for (const auto i : L.id) next = std::max(next, i + 1);
        L.set_next_id(next);
      }
      hid_t s = H5Gopen2(g, "scalars", H5P_DEFAULT);
      for (const auto& k : children(s)) {
        L.add_scalar(k);
        L.scalar(k) = column(s, k, 1);
      }
      H5Gclose(s);
      hid_t vv = H5Gopen2(g, "vectors", H5P_DEFAULT);
      for (const auto& k : children(vv)) {
        L.add_vector(k);
        unflatten<Vec<D>, D>(column(vv, k, D), L.vector(k), n, D, k);
      }
      H5Gclose(vv);
      hid_t t = H5Gopen2(g, "tensors", H5P_DEFAULT);
      for (const auto& k : children(t)) {
        L.add_tensor(k);
        unflatten<Mat3, 9>(column(t, k, 9), L.tensor(k), n, 9, k);
      }
      H5Gclose(t);
      H5Gclose(g);
    }
    H5Gclose(layers);
    w.t = t;
    w.dt = dt;
    w.step = step;
    state.clear();
    hid_t st = H5Gopen2(f, "state", H5P_DEFAULT);
    for (const auto& k : children(st)) {
      hsize_t rows = 0, cols = 0;
      state[k] = read_doubles(st, k, rows, cols);
    }
    H5Gclose(st);
  } catch (const H5Error& e) {
    H5Fclose(f);
    throw std::runtime_error(path + ": cannot restart from this checkpoint: " + e.what());
  }
  H5Fclose(f);
  return forced;
}

template void write_checkpoint<2>(const std::string&, const World<2>&, const StateMap&,
                                  const std::string&, const std::string&, const std::string&);
template void write_checkpoint<3>(const std::string&, const World<3>&, const StateMap&,
                                  const std::string&, const std::string&, const std::string&);
template std::string read_checkpoint<2>(const std::string&, World<2>&, StateMap&,
                                        const std::string&, bool);
template std::string read_checkpoint<3>(const std::string&, World<3>&, StateMap&,
                                        const std::string&, bool);

}  // namespace geosph
