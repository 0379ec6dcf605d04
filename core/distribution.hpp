// A run spread over several processes (ranks): what the step loop and the outputs ask of it. Core
// knows no transport; the MPI implementation (core/distributed/) is built with GEOSPH_MPI only.
// Each rank integrates the particles it owns, [0, owned) of every layer, and keeps halo copies,
// [owned, size), of the other ranks' particles within a kernel support of its own.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/exact_sum.hpp"
#include "core/vec.hpp"

namespace geosph {

template <int D>
struct World;

template <int D>
class Distribution {
 public:
  virtual ~Distribution() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;

  // Collective: the same number on every rank.
  virtual double max(double v) const = 0;
  virtual double sum(double v) const = 0;  // exact for whole numbers (counts) only
  // Every rank's exact sums added, in place: the same on every rank, whatever the partition.
  virtual void sum_exactly(std::vector<ExactSum>& sums) const = 0;

  // Collective. Drops the halo copies and moves particles to the ranks of a new partition where
  // the load asks for it (always on the first call, which also splits the whole world that every
  // rank built). Leaves no halo copies.
  virtual void balance(World<D>& w) = 0;
  // Collective: the bounding box of every rank's owned particles.
  virtual void bounds(const World<D>& w, Vec<D>& lo, Vec<D>& hi) const = 0;
  // The owned particles were just sorted by cell (cell index of each in `cells`, by layer): the
  // key that gather() orders them by, so that it gives a serial run's storage order.
  virtual void sorted(const World<D>& w, std::size_t layer,
                      const std::vector<std::size_t>& cells) = 0;
  // Collective. Drops the halo copies and gathers new ones: every particle of another rank within
  // a kernel support of this rank's owned ones, with all its fields.
  virtual void make_halos(World<D>& w) = 0;
  // Collective: the halo copies of `layer` take their owners' current fields again.
  virtual void refresh_halos(World<D>& w, std::size_t layer) = 0;
  // Collective. On rank 0 the whole world, each layer in the order a serial run of the same case
  // stores it (outputs, probes and checkpoints read it); elsewhere empty layers.
  virtual World<D> gather(const World<D>& w) = 0;
  // Collective: what the distribution cost over the run, by name (seconds in each kind of
  // exchange, the largest rank's; halo copies a rank held on average; partitions, migrations).
  virtual std::vector<std::pair<std::string, double>> statistics(const World<D>& w) const = 0;
};

}  // namespace geosph
