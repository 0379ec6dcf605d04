// Structure-of-arrays storage of one particle layer, with named extra fields.
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace geosph {

// The XSPH velocity correction: the drift is x += dt (v + this) where a layer carries it.
inline const std::string kXsphVelocity = "xsph_velocity";
// Volume fraction of pores (1 in free fluid): a fluid layer in a porous medium carries its partial
// density rho = n rho_intrinsic where it carries this field.
inline const std::string kPorosity = "porosity";
// Pore water's volume flux n v_w and the porosity's rate at a fixed point, dn/dt = div((1 - n)
// v_s), at each water particle: set by a coupling where the water's continuity takes the
// divergence of the mixture's volume flux, n v_w + (1 - n) v_s.
inline const std::string kWaterFlux = "water_flux";
inline const std::string kPorosityRate = "porosity_rate";
// The share of the pores that water fills (Richards' soil, an unsaturated pore water).
inline const std::string kSaturation = "saturation";
// A pore fluid's pressure beyond its equation of state's, set by a coupling: the capillary
// pressure (-suction) of an unsaturated pore water, 0 where it is saturated.
inline const std::string kCapillaryPressure = "capillary_pressure";

template <int D>
class ParticleSet {
 public:
  explicit ParticleSet(std::string name = {}) : name_(std::move(name)) {}

  const std::string& name() const { return name_; }
  std::size_t size() const { return x.size(); }
  // Particles [0, owned) are integrated here; [owned, size) are halo copies (MPI, later).
  std::size_t owned() const { return size() - halo_count; }

  // Core fields every layer carries. (The XSPH drift correction is the named vector
  // kXsphVelocity, carried only by layers that use it.)
  std::vector<Vec<D>> x, v, a;          // position, velocity, acceleration
  std::vector<double> m, rho, drho, p;  // mass, density, its rate, pressure
  std::vector<std::int64_t> id;         // unique in the layer for the whole run: never reused
  std::size_t halo_count = 0;

  // The id the next appended particle gets (kept through checkpoints).
  std::int64_t next_id() const { return next_id_; }
  void set_next_id(std::int64_t n) { next_id_ = n; }

  // Named extra fields a law or a boundary declares; look them up once, outside pair loops.
  std::vector<double>& scalar(const std::string& key) { return get(scalars_, key); }
  std::vector<Vec<D>>& vector(const std::string& key) { return get(vectors_, key); }
  std::vector<Mat3>& tensor(const std::string& key) { return get(tensors_, key); }
  const std::vector<double>& scalar(const std::string& key) const { return get(scalars_, key); }
  const std::vector<Vec<D>>& vector(const std::string& key) const { return get(vectors_, key); }
  const std::vector<Mat3>& tensor(const std::string& key) const { return get(tensors_, key); }
  bool has_scalar(const std::string& key) const { return scalars_.count(key) > 0; }
  bool has_vector(const std::string& key) const { return vectors_.count(key) > 0; }
  bool has_tensor(const std::string& key) const { return tensors_.count(key) > 0; }
  // An optional field: null when the layer does not carry it (one lookup, outside pair loops).
  std::vector<Vec<D>>* find_vector(const std::string& key) {
    const auto it = vectors_.find(key);
    return it == vectors_.end() ? nullptr : &it->second;
  }

  void add_scalar(const std::string& key, double init = 0.0) {
    scalars_.try_emplace(key, size(), init);
  }
  void add_vector(const std::string& key) { vectors_.try_emplace(key, size(), Vec<D>::Zero()); }
  void add_tensor(const std::string& key) { tensors_.try_emplace(key, size(), Mat3::Zero()); }

  // Bytes a particle takes in a phase's scratch beyond its fields (for the memory estimate).
  void add_scratch_bytes(double bytes) { scratch_bytes_ += bytes; }
  double scratch_bytes() const { return scratch_bytes_; }

  const std::map<std::string, std::vector<double>>& scalars() const { return scalars_; }
  const std::map<std::string, std::vector<Vec<D>>>& vectors() const { return vectors_; }
  const std::map<std::string, std::vector<Mat3>>& tensors() const { return tensors_; }

  // Appends one particle; every field grows together, extra fields get zeros.
  void push_back(const Vec<D>& pos, const Vec<D>& vel, double mass, double density) {
    x.push_back(pos);
    v.push_back(vel);
    a.push_back(Vec<D>::Zero());
    m.push_back(mass);
    rho.push_back(density);
    drho.push_back(0.0);
    p.push_back(0.0);
    id.push_back(next_id_++);
    for (auto& [k, f] : scalars_) f.push_back(0.0);
    for (auto& [k, f] : vectors_) f.push_back(Vec<D>::Zero());
    for (auto& [k, f] : tensors_) f.push_back(Mat3::Zero());
  }

  // Applies new_index -> old_index to every field at once (used to sort by cell).
  void permute(const std::vector<std::uint32_t>& order) {
    if (order.size() != size()) throw std::logic_error("permute: order has the wrong length");
    apply(order);
  }

  // Removes the particles whose flag is true, in all fields, keeping the order of the rest.
  void remove(const std::vector<bool>& drop) {
    std::vector<std::size_t> keep;
    keep.reserve(size());
    for (std::size_t i = 0; i < size(); ++i)
      if (!drop[i]) keep.push_back(i);
    apply(keep);
  }

  // Room for n particles in every field, so that building a layer does not double its arrays.
  void reserve(std::size_t n) {
    x.reserve(n);
    v.reserve(n);
    a.reserve(n);
    m.reserve(n);
    rho.reserve(n);
    drho.reserve(n);
    p.reserve(n);
    id.reserve(n);
    for (auto& [k, f] : scalars_) f.reserve(n);
    for (auto& [k, f] : vectors_) f.reserve(n);
    for (auto& [k, f] : tensors_) f.reserve(n);
  }

  void resize(std::size_t n) {
    x.resize(n, Vec<D>::Zero());
    v.resize(n, Vec<D>::Zero());
    a.resize(n, Vec<D>::Zero());
    m.resize(n, 0.0);
    rho.resize(n, 0.0);
    drho.resize(n, 0.0);
    p.resize(n, 0.0);
    id.resize(n, -1);
    for (auto& [k, f] : scalars_) f.resize(n, 0.0);
    for (auto& [k, f] : vectors_) f.resize(n, Vec<D>::Zero());
    for (auto& [k, f] : tensors_) f.resize(n, Mat3::Zero());
  }

 private:
  // In place, one 8-byte word of the element at a time through a word-sized scratch: the extra
  // memory of a reorder is 8 bytes per particle, not one copy of the largest field (a 3x3 tensor).
  template <class T, class Index>
  void gather(std::vector<T>& f, const std::vector<Index>& idx) {
    static_assert(sizeof(T) % sizeof(std::uint64_t) == 0, "fields are made of 8-byte words");
    constexpr std::size_t words = sizeof(T) / sizeof(std::uint64_t);
    const long n = static_cast<long>(idx.size());
    if (scratch_.size() < idx.size()) scratch_.resize(idx.size());
    auto* base = reinterpret_cast<unsigned char*>(f.data());
    std::uint64_t* tmp = scratch_.data();
    for (std::size_t w = 0; w < words; ++w) {
      const std::size_t offset = w * sizeof(std::uint64_t);
#pragma omp parallel for schedule(static)
      for (long k = 0; k < n; ++k)
        std::memcpy(tmp + k, base + static_cast<std::size_t>(idx[k]) * sizeof(T) + offset,
                    sizeof(std::uint64_t));
#pragma omp parallel for schedule(static)
      for (long k = 0; k < n; ++k)
        std::memcpy(base + static_cast<std::size_t>(k) * sizeof(T) + offset, tmp + k,
                    sizeof(std::uint64_t));
    }
    f.resize(idx.size());
  }
  template <class Index>
  void apply(const std::vector<Index>& idx) {
    gather(x, idx);
    gather(v, idx);
    gather(a, idx);
    gather(m, idx);
    gather(rho, idx);
    gather(drho, idx);
    gather(p, idx);
    gather(id, idx);
    for (auto& [k, f] : scalars_) gather(f, idx);
    for (auto& [k, f] : vectors_) gather(f, idx);
    for (auto& [k, f] : tensors_) gather(f, idx);
  }
  template <class M>
  static auto& get(M& map, const std::string& key) {
    auto it = map.find(key);
    if (it == map.end()) throw std::out_of_range("no particle field named '" + key + "'");
    return it->second;
  }

  std::string name_;
  std::map<std::string, std::vector<double>> scalars_;
  std::map<std::string, std::vector<Vec<D>>> vectors_;
  std::map<std::string, std::vector<Mat3>> tensors_;
  std::vector<std::uint64_t> scratch_;  // one word per particle, reused by every reorder
  double scratch_bytes_ = 0.0;
  std::int64_t next_id_ = 0;
};

}  // namespace geosph
