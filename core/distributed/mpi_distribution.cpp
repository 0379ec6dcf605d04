#include "core/distributed/mpi_distribution.hpp"

#include <mpi.h>
#include <zoltan.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "core/config.hpp"
#include "core/simulation.hpp"
#include "core/world.hpp"

namespace geosph {

MpiSession::MpiSession(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  float version = 0.0f;
  Zoltan_Initialize(argc, argv, &version);
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

int MpiSession::rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int MpiSession::ranks() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

void MpiSession::abort_all(int code) {
  std::fflush(stderr);
  std::fflush(stdout);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // MPI_Abort does not return
}

void MpiSession::on_first_rank(const std::function<void()>& f) {
  std::string message;
  int head[2] = {0, 0};  // 0: done, 1: a ConfigError, 2: another error; the message's length
  if (rank() == 0) {
    try {
      f();
    } catch (const ConfigError& e) {
      message = e.what();
      head[0] = 1;
    } catch (const std::exception& e) {
      message = e.what();
      head[0] = 2;
    }
    head[1] = static_cast<int>(message.size());
  }
  MPI_Bcast(head, 2, MPI_INT, 0, MPI_COMM_WORLD);
  if (head[0] == 0) return;
  message.resize(static_cast<std::size_t>(head[1]));
  MPI_Bcast(message.data(), head[1], MPI_CHAR, 0, MPI_COMM_WORLD);
  if (head[0] == 1) throw ConfigError(message);
  throw std::runtime_error(message);
}

namespace {

// Every field of one layer, one particle at a time as a row of 8-byte words (the id's bits in
// one of them), in the order of the layer's field maps: the same on every rank.
template <int D>
struct Row {
  std::size_t words = 0;

  explicit Row(const ParticleSet<D>& L)
      : words(3 * D + 5 + L.scalars().size() + D * L.vectors().size() + 9 * L.tensors().size()) {}

  static void pack(const ParticleSet<D>& L, const std::vector<std::size_t>& which,
                   std::size_t words, const std::uint64_t* keys, std::vector<double>& out) {
    std::vector<const double*> s;
    std::vector<const Vec<D>*> v;
    std::vector<const Mat3*> t;
    for (const auto& [k, f] : L.scalars()) s.push_back(f.data());
    for (const auto& [k, f] : L.vectors()) v.push_back(f.data());
    for (const auto& [k, f] : L.tensors()) t.push_back(f.data());
    const std::size_t stride = words + (keys ? 1 : 0);
    const std::size_t base = out.size();
    out.resize(base + stride * which.size());
    double* o = out.data() + base;
    for (std::size_t i : which) {
      auto put = [&](const double* from, std::size_t n) {
        std::memcpy(o, from, n * sizeof(double));
        o += n;
      };
      put(L.x[i].data(), D);
      put(L.v[i].data(), D);
      put(L.a[i].data(), D);
      put(&L.m[i], 1);
      put(&L.rho[i], 1);
      put(&L.drho[i], 1);
      put(&L.p[i], 1);
      std::memcpy(o++, &L.id[i], sizeof(double));
      for (const double* f : s) put(f + i, 1);
      for (const Vec<D>* f : v) put(f[i].data(), D);
      for (const Mat3* f : t) put(f[i].data(), 9);
      if (keys) std::memcpy(o++, &keys[i], sizeof(double));
    }
  }

  // Rows [0, count) of `in` into particles first, first + 1, ... (the layer already that long).
  static void unpack(ParticleSet<D>& L, std::size_t first, std::size_t count, std::size_t words,
                     const double* in, std::uint64_t* keys) {
    std::vector<double*> s;
    std::vector<Vec<D>*> v;
    std::vector<Mat3*> t;
    for (const auto& [k, f] : L.scalars()) s.push_back(L.scalar(k).data());
    for (const auto& [k, f] : L.vectors()) v.push_back(L.vector(k).data());
    for (const auto& [k, f] : L.tensors()) t.push_back(L.tensor(k).data());
    (void)words;
    for (std::size_t i = first; i < first + count; ++i) {
      auto get = [&](double* to, std::size_t n) {
        std::memcpy(to, in, n * sizeof(double));
        in += n;
      };
      get(L.x[i].data(), D);
      get(L.v[i].data(), D);
      get(L.a[i].data(), D);
      get(&L.m[i], 1);
      get(&L.rho[i], 1);
      get(&L.drho[i], 1);
      get(&L.p[i], 1);
      std::memcpy(&L.id[i], in++, sizeof(double));
      for (double* f : s) get(f + i, 1);
      for (Vec<D>* f : v) get(f[i].data(), D);
      for (Mat3* f : t) get(f[i].data(), 9);
      if (keys) std::memcpy(&keys[i], in++, sizeof(double));
    }
  }
};

// send[r] to rank r, what came from each rank after one another (counts in words by rank).
std::vector<double> all_to_all(const std::vector<std::vector<double>>& send,
                               std::vector<int>& received) {
  const int ranks = static_cast<int>(send.size());
  std::vector<int> sent(ranks), sdispl(ranks), rdispl(ranks);
  received.assign(ranks, 0);
  for (int r = 0; r < ranks; ++r) sent[r] = static_cast<int>(send[r].size());
  MPI_Alltoall(sent.data(), 1, MPI_INT, received.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::vector<double> flat;
  for (int r = 0; r < ranks; ++r) {
    sdispl[r] = static_cast<int>(flat.size());
    flat.insert(flat.end(), send[r].begin(), send[r].end());
  }
  int total = 0;
  for (int r = 0; r < ranks; ++r) {
    rdispl[r] = total;
    total += received[r];
  }
  std::vector<double> in(static_cast<std::size_t>(total));
  MPI_Alltoallv(flat.data(), sent.data(), sdispl.data(), MPI_DOUBLE, in.data(), received.data(),
                rdispl.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  return in;
}

// send[r] to each rank r of `peers` (ascending, and each of them sends here), what came from
// each after one another: non-blocking point-to-point messages with the neighbouring ranks only.
// received[k]: the words from peers[k]; known beforehand (a refresh of the same copies) or
// exchanged first.
std::vector<double> with_peers(const std::vector<int>& peers,
                               const std::vector<std::vector<double>>& send,
                               std::vector<int>& received, bool counts_known) {
  const int n = static_cast<int>(peers.size());
  std::vector<MPI_Request> requests(static_cast<std::size_t>(2 * n));
  if (!counts_known) {
    received.assign(peers.size(), 0);
    std::vector<int> sent(peers.size());
    for (int k = 0; k < n; ++k) {
      sent[k] = static_cast<int>(send[peers[k]].size());
      MPI_Irecv(&received[k], 1, MPI_INT, peers[k], 1, MPI_COMM_WORLD, &requests[k]);
      MPI_Isend(&sent[k], 1, MPI_INT, peers[k], 1, MPI_COMM_WORLD, &requests[n + k]);
    }
    MPI_Waitall(2 * n, requests.data(), MPI_STATUSES_IGNORE);
  }
  std::size_t total = 0;
  for (int c : received) total += static_cast<std::size_t>(c);
  std::vector<double> in(total);
  std::size_t at = 0;
  for (int k = 0; k < n; ++k) {
    MPI_Irecv(in.data() + at, received[k], MPI_DOUBLE, peers[k], 2, MPI_COMM_WORLD, &requests[k]);
    at += static_cast<std::size_t>(received[k]);
    const auto& out = send[peers[k]];
    MPI_Isend(out.data(), static_cast<int>(out.size()), MPI_DOUBLE, peers[k], 2, MPI_COMM_WORLD,
              &requests[n + k]);
  }
  MPI_Waitall(2 * n, requests.data(), MPI_STATUSES_IGNORE);
  return in;
}

template <int D>
class MpiDistribution final : public Distribution<D> {
 public:
  explicit MpiDistribution(BalanceOptions options) : options_(options) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
    zz_ = Zoltan_Create(MPI_COMM_WORLD);
    Zoltan_Set_Param(zz_, "DEBUG_LEVEL", "0");
    Zoltan_Set_Param(zz_, "LB_METHOD", "RCB");
    Zoltan_Set_Param(zz_, "NUM_GID_ENTRIES", "2");  // layer, id
    Zoltan_Set_Param(zz_, "NUM_LID_ENTRIES", "1");  // index over the layers one after another
    Zoltan_Set_Param(zz_, "OBJ_WEIGHT_DIM", "1");
    Zoltan_Set_Param(zz_, "RETURN_LISTS", "EXPORT");
    Zoltan_Set_Param(zz_, "RCB_OUTPUT_LEVEL", "0");
    Zoltan_Set_Num_Obj_Fn(zz_, &MpiDistribution::object_count, this);
    Zoltan_Set_Obj_List_Fn(zz_, &MpiDistribution::object_list, this);
    Zoltan_Set_Num_Geom_Fn(zz_, &MpiDistribution::dimension, this);
    Zoltan_Set_Geom_Multi_Fn(zz_, &MpiDistribution::coordinates, this);
  }
  ~MpiDistribution() override { Zoltan_Destroy(&zz_); }
  MpiDistribution(const MpiDistribution&) = delete;
  MpiDistribution& operator=(const MpiDistribution&) = delete;

  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }
  double max(double v) const override {
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return v;
  }
  double sum(double v) const override {
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return v;
  }

  void sum_exactly(std::vector<ExactSum>& sums) const override {
    std::vector<std::int64_t> digits;
    std::vector<double> nonfinite;
    for (auto& s : sums) {
      s.carry();  // every digit below 2^32: the ranks' sum stays far below 2^63
      digits.insert(digits.end(), s.digits().begin(), s.digits().end());
      nonfinite.push_back(s.nonfinite());
    }
    MPI_Allreduce(MPI_IN_PLACE, digits.data(), static_cast<int>(digits.size()), MPI_INT64_T,
                  MPI_SUM, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, nonfinite.data(), static_cast<int>(nonfinite.size()), MPI_DOUBLE,
                  MPI_SUM, MPI_COMM_WORLD);
    for (std::size_t k = 0; k < sums.size(); ++k) {
      std::copy_n(digits.begin() + static_cast<long>(k * ExactSum::kDigits), ExactSum::kDigits,
                  sums[k].digits().begin());
      sums[k].nonfinite() = nonfinite[k];
      sums[k].carry();
    }
  }

  void bounds(const World<D>& w, Vec<D>& lo, Vec<D>& hi) const override {
    local_box(w, lo, hi);
    MPI_Allreduce(MPI_IN_PLACE, lo.data(), D, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, hi.data(), D, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  }

  void balance(World<D>& w) override {
    if (w.periodic.any())
      throw SimulationError(
          "a distributed run does not take periodic axes yet: run this case on one rank");
    const Clock clock(seconds_balance_);
    std::vector<float> weights = neighbour_counts(w);
    strip(w);
    bool partition = first_;
    if (first_) {
      split(w);
      weights.assign(owned_total(w), 1.0f);
      first_ = false;
    } else {
      const double load = std::accumulate(weights.begin(), weights.end(), 0.0);
      const double most = max(load), mean = sum(load) / ranks_;
      partition = mean > 0.0 && most > options_.imbalance * mean;
    }
    if (partition && ranks_ > 1) repartition(w, weights);
  }

  std::vector<std::pair<std::string, double>> statistics(const World<D>& w) const override {
    const double owned = static_cast<double>(owned_total(w));
    const double builds = halo_builds_ > 0 ? static_cast<double>(halo_builds_) : 1.0;
    return {{"ranks", static_cast<double>(ranks_)},
            {"partitions", static_cast<double>(partitions_)},
            {"particles_migrated", sum(migrated_)},
            {"load_imbalance", max(owned) / (sum(owned) / ranks_)},
            {"halo_copies_per_rank", sum(halo_copies_ / builds) / ranks_},
            {"halo_builds", static_cast<double>(halo_builds_)},
            {"seconds_halo_builds", max(seconds_halos_)},
            {"seconds_halo_refreshes", max(seconds_refresh_)},
            {"seconds_balancing", max(seconds_balance_)},
            {"seconds_gathering_outputs", max(seconds_gather_)}};
  }

  void sorted(const World<D>& w, std::size_t layer,
              const std::vector<std::size_t>& cells) override {
    keys_.resize(w.layers.size());
    keys_[layer].assign(cells.begin(), cells.end());
  }

  void make_halos(World<D>& w) override {
    const Clock clock(seconds_halos_);
    strip(w);
    Vec<D> lo, hi;
    local_box(w, lo, hi);
    std::vector<double> boxes(static_cast<std::size_t>(2 * D * ranks_));
    std::vector<double> mine(2 * D);
    for (int d = 0; d < D; ++d) {
      mine[d] = lo[d];
      mine[D + d] = hi[d];
    }
    MPI_Allgather(mine.data(), 2 * D, MPI_DOUBLE, boxes.data(), 2 * D, MPI_DOUBLE, MPI_COMM_WORLD);
    const double reach = kernel_support(w.kernel);
    // Only the ranks whose box comes within a support of this one's can need a copy.
    std::vector<int>& near_ranks = peers_;
    near_ranks.clear();
    for (int r = 0; r < ranks_; ++r) {
      const double* box = boxes.data() + 2 * D * r;
      bool near = r != rank_ && box[0] <= box[D];  // not a rank with no particles
      for (int d = 0; d < D && near; ++d)
        near = box[d] - reach < hi[d] && box[D + d] + reach > lo[d];
      if (near) near_ranks.push_back(r);
    }
    send_.assign(w.layers.size(), std::vector<std::vector<std::size_t>>(ranks_));
    halo_from_.assign(w.layers.size(), {});
    for (std::size_t l = 0; l < w.layers.size(); ++l) {
      auto& L = w.layers[l];
      for (int r : near_ranks) {
        const double* box = boxes.data() + 2 * D * r;
        for (std::size_t i = 0; i < L.size(); ++i) {
          bool near = true;
          for (int d = 0; d < D && near; ++d)
            near = L.x[i][d] > box[d] - reach && L.x[i][d] < box[D + d] + reach;
          if (near) send_[l][r].push_back(i);
        }
      }
      const std::size_t owned = L.size();
      std::vector<int> counts;
      const std::vector<double> in = halo_rows(L, send_[l], counts, false);
      const Row<D> row(L);
      for (int c : counts) halo_from_[l].push_back(static_cast<std::size_t>(c) / row.words);
      const std::size_t n = in.size() / row.words;
      L.resize(owned + n);
      L.halo_count = n;
      Row<D>::unpack(L, owned, n, row.words, in.data(), nullptr);
      halo_copies_ += static_cast<double>(n);
    }
    ++halo_builds_;
  }

  void refresh_halos(World<D>& w, std::size_t layer) override {
    const Clock clock(seconds_refresh_);
    auto& L = w.layers[layer];
    const Row<D> row(L);  // a stage may have added a field since the copies were made
    std::vector<int> counts;
    for (std::size_t n : halo_from_[layer]) counts.push_back(static_cast<int>(n * row.words));
    const std::vector<double> in = halo_rows(L, send_[layer], counts, true);
    if (in.size() != row.words * L.halo_count)
      throw std::logic_error("halo refresh of layer '" + L.name() + "': the copies changed");
    Row<D>::unpack(L, L.owned(), L.halo_count, row.words, in.data(), nullptr);
  }

  World<D> gather(const World<D>& w) override {
    const Clock clock(seconds_gather_);
    World<D> g;
    g.integrated = w.integrated;
    g.kernel = w.kernel;
    g.gravity = w.gravity;
    g.periodic = w.periodic;
    g.dx = w.dx;
    g.placed = w.placed;
    g.t = w.t;
    g.dt = w.dt;
    g.step = w.step;
    g.energy = w.energy;
    for (std::size_t l = 0; l < w.layers.size(); ++l) {
      const auto& L = w.layers[l];
      ParticleSet<D> G(L.name());
      for (const auto& [k, f] : L.scalars()) G.add_scalar(k);
      for (const auto& [k, f] : L.vectors()) G.add_vector(k);
      for (const auto& [k, f] : L.tensors()) G.add_tensor(k);
      G.set_next_id(L.next_id());
      G.add_scratch_bytes(L.scratch_bytes());
      std::vector<std::size_t> all(L.owned());
      std::iota(all.begin(), all.end(), 0);
      std::vector<double> out;
      const Row<D> row(L);
      Row<D>::pack(L, all, row.words, keys_.at(l).data(), out);
      int count = static_cast<int>(out.size());
      std::vector<int> counts(ranks_), displ(ranks_);
      MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
      int total = 0;
      for (int r = 0; r < ranks_; ++r) {
        displ[r] = total;
        total += counts[r];
      }
      std::vector<double> in(rank_ == 0 ? static_cast<std::size_t>(total) : 0);
      MPI_Gatherv(out.data(), count, MPI_DOUBLE, in.data(), counts.data(), displ.data(), MPI_DOUBLE,
                  0, MPI_COMM_WORLD);
      if (rank_ == 0) {
        const std::size_t n = in.size() / (row.words + 1);
        G.resize(n);
        std::vector<std::uint64_t> keys(n);
        Row<D>::unpack(G, 0, n, row.words, in.data(), keys.data());
        // A serial run stores its particles by the cell they had at the last sort, then by id.
        std::vector<std::uint32_t> order(n);
        std::iota(order.begin(), order.end(), 0u);
        std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
          return keys[a] != keys[b] ? keys[a] < keys[b] : G.id[a] < G.id[b];
        });
        G.permute(order);
      }
      g.layers.push_back(std::move(G));
    }
    if (rank_ == 0) g.rebuild_neighbours();
    return g;
  }

 private:
  void local_box(const World<D>& w, Vec<D>& lo, Vec<D>& hi) const {
    lo.setConstant(std::numeric_limits<double>::max());
    hi.setConstant(std::numeric_limits<double>::lowest());
    for (const auto& L : w.layers)
      for (std::size_t i = 0; i < L.owned(); ++i) {
        lo = lo.cwiseMin(L.x[i]);
        hi = hi.cwiseMax(L.x[i]);
      }
  }

  static std::size_t owned_total(const World<D>& w) {
    std::size_t n = 0;
    for (const auto& L : w.layers) n += L.owned();
    return n;
  }

  void strip(World<D>& w) {
    for (auto& L : w.layers)
      if (L.halo_count > 0) {
        L.resize(L.owned());
        L.halo_count = 0;
      }
  }

  // The pair work of each owned particle: its neighbours in every layer (the last search's).
  std::vector<float> neighbour_counts(const World<D>& w) const {
    std::vector<float> out;
    if (first_) return out;
    for (std::size_t l = 0; l < w.layers.size(); ++l) {
      const auto& L = w.layers[l];
      for (std::size_t i = 0; i < L.owned(); ++i) {
        float n = 1.0f;
        for (std::size_t s = 0; s < w.layers.size(); ++s)
          w.neighbours.visit(L.x[i], s, w.layers[s].x,
                             [&](std::uint32_t, const Vec<D>&, double) { n += 1.0f; });
        out.push_back(n);
      }
    }
    return out;
  }

  // The first call: every rank built the whole world; each keeps an equal share of each
  // layer, in storage order (the partition follows), keyed by its place in that order.
  void split(World<D>& w) {
    keys_.assign(w.layers.size(), {});
    for (std::size_t l = 0; l < w.layers.size(); ++l) {
      auto& L = w.layers[l];
      const std::size_t n = L.size();
      const std::size_t from = n * rank_ / ranks_, to = n * (rank_ + 1) / ranks_;
      std::vector<bool> drop(n, true);
      for (std::size_t i = from; i < to; ++i) drop[i] = false;
      L.remove(drop);
      for (std::size_t i = from; i < to; ++i) keys_[l].push_back(i);
    }
  }

  // Rows of the particles `which[r]` to each neighbouring rank r; what they sent, in rank order.
  std::vector<double> halo_rows(const ParticleSet<D>& L,
                                const std::vector<std::vector<std::size_t>>& which,
                                std::vector<int>& counts, bool counts_known) const {
    const Row<D> row(L);
    std::vector<std::vector<double>> send(ranks_);
    for (int r : peers_) Row<D>::pack(L, which[r], row.words, nullptr, send[r]);
    return with_peers(peers_, send, counts, counts_known);
  }

  // Rows of the particles `which[r]` to each rank r; what the others sent, in rank order.
  std::vector<double> send_rows(const ParticleSet<D>& L,
                                const std::vector<std::vector<std::size_t>>& which,
                                std::vector<int>& counts, const std::uint64_t* keys) const {
    const Row<D> row(L);
    std::vector<std::vector<double>> send(ranks_);
    for (int r = 0; r < ranks_; ++r) Row<D>::pack(L, which[r], row.words, keys, send[r]);
    return all_to_all(send, counts);
  }

  void repartition(World<D>& w, const std::vector<float>& weights) {
    world_ = &w;
    weights_ = &weights;
    offsets_.assign(w.layers.size() + 1, 0);
    for (std::size_t l = 0; l < w.layers.size(); ++l)
      offsets_[l + 1] = offsets_[l] + w.layers[l].owned();
    int changes = 0, gid_entries = 0, lid_entries = 0, imports = 0, exports = 0;
    ZOLTAN_ID_PTR import_gids = nullptr, import_lids = nullptr, export_gids = nullptr,
                  export_lids = nullptr;
    int *import_procs = nullptr, *import_parts = nullptr, *export_procs = nullptr,
        *export_parts = nullptr;
    const int rc =
        Zoltan_LB_Partition(zz_, &changes, &gid_entries, &lid_entries, &imports, &import_gids,
                            &import_lids, &import_procs, &import_parts, &exports, &export_gids,
                            &export_lids, &export_procs, &export_parts);
    if (rc != ZOLTAN_OK)
      throw SimulationError("Zoltan could not partition the particles (rank " +
                            std::to_string(rank_) + ")");
    std::vector<std::vector<std::vector<std::size_t>>> leave(
        w.layers.size(), std::vector<std::vector<std::size_t>>(ranks_));
    for (int k = 0; k < exports; ++k) {
      const std::size_t flat = export_lids[k];
      const std::size_t l = static_cast<std::size_t>(
          std::upper_bound(offsets_.begin(), offsets_.end(), flat) - offsets_.begin() - 1);
      leave[l][export_procs[k]].push_back(flat - offsets_[l]);
    }
    Zoltan_LB_Free_Part(&import_gids, &import_lids, &import_procs, &import_parts);
    Zoltan_LB_Free_Part(&export_gids, &export_lids, &export_procs, &export_parts);
    for (std::size_t l = 0; l < w.layers.size(); ++l) migrate(w.layers[l], keys_[l], leave[l]);
    ++partitions_;
    migrated_ += exports;
  }

  // Particles leave[r] go to rank r with their keys; those sent here join the end.
  void migrate(ParticleSet<D>& L, std::vector<std::uint64_t>& keys,
               const std::vector<std::vector<std::size_t>>& leave) {
    std::vector<int> counts;
    const std::vector<double> in = send_rows(L, leave, counts, keys.data());
    std::vector<bool> drop(L.size(), false);
    for (const auto& list : leave)
      for (std::size_t i : list) drop[i] = true;
    std::vector<std::uint64_t> kept;
    for (std::size_t i = 0; i < L.size(); ++i)
      if (!drop[i]) kept.push_back(keys[i]);
    L.remove(drop);
    const Row<D> row(L);
    const std::size_t n = in.size() / (row.words + 1), first = L.size();
    L.resize(first + n);
    kept.resize(first + n);
    Row<D>::unpack(L, first, n, row.words, in.data(), kept.data());
    keys = std::move(kept);
  }

  static int object_count(void* data, int* ierr) {
    *ierr = ZOLTAN_OK;
    return static_cast<int>(static_cast<MpiDistribution*>(data)->offsets_.back());
  }
  static void object_list(void* data, int, int, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids, int,
                          float* weights, int* ierr) {
    auto* self = static_cast<MpiDistribution*>(data);
    std::size_t k = 0;
    for (std::size_t l = 0; l < self->world_->layers.size(); ++l) {
      const auto& L = self->world_->layers[l];
      for (std::size_t i = 0; i < L.owned(); ++i, ++k) {
        gids[2 * k] = static_cast<ZOLTAN_ID_TYPE>(l);
        gids[2 * k + 1] = static_cast<ZOLTAN_ID_TYPE>(L.id[i]);
        lids[k] = static_cast<ZOLTAN_ID_TYPE>(k);
        weights[k] = (*self->weights_)[k];
      }
    }
    *ierr = ZOLTAN_OK;
  }
  static int dimension(void*, int* ierr) {
    *ierr = ZOLTAN_OK;
    return D;
  }
  static void coordinates(void* data, int, int, int count, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int,
                          double* xyz, int* ierr) {
    auto* self = static_cast<MpiDistribution*>(data);
    for (int k = 0; k < count; ++k) {
      const std::size_t flat = lids[k];
      const std::size_t l = static_cast<std::size_t>(
          std::upper_bound(self->offsets_.begin(), self->offsets_.end(), flat) -
          self->offsets_.begin() - 1);
      const Vec<D>& x = self->world_->layers[l].x[flat - self->offsets_[l]];
      for (int d = 0; d < D; ++d) xyz[D * k + d] = x[d];
    }
    *ierr = ZOLTAN_OK;
  }

  // Adds the seconds of its scope to a counter.
  struct Clock {
    double& total;
    double start = MPI_Wtime();
    explicit Clock(double& t) : total(t) {}
    ~Clock() { total += MPI_Wtime() - start; }
    Clock(const Clock&) = delete;
    Clock& operator=(const Clock&) = delete;
  };

  BalanceOptions options_;
  double seconds_halos_ = 0.0, seconds_refresh_ = 0.0, seconds_balance_ = 0.0,
         seconds_gather_ = 0.0, halo_copies_ = 0.0, migrated_ = 0.0;
  std::size_t halo_builds_ = 0, partitions_ = 0;
  int rank_ = 0, ranks_ = 1;
  Zoltan_Struct* zz_ = nullptr;
  bool first_ = true;
  std::vector<std::vector<std::uint64_t>> keys_;  // by layer: each owned particle's order key
  std::vector<std::vector<std::vector<std::size_t>>> send_;  // by layer, by rank: halo sources
  std::vector<int> peers_;                           // the ranks whose boxes come within a support
  std::vector<std::vector<std::size_t>> halo_from_;  // by layer: the copies each peer sends
  // What Zoltan's callbacks read during one partition.
  World<D>* world_ = nullptr;
  const std::vector<float>* weights_ = nullptr;
  std::vector<std::size_t> offsets_{0};
};

}  // namespace

template <int D>
std::shared_ptr<Distribution<D>> make_mpi_distribution(BalanceOptions options) {
  return std::make_shared<MpiDistribution<D>>(options);
}

template std::shared_ptr<Distribution<2>> make_mpi_distribution<2>(BalanceOptions);
template std::shared_ptr<Distribution<3>> make_mpi_distribution<3>(BalanceOptions);

}  // namespace geosph
