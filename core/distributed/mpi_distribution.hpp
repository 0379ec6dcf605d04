// The distributed run over MPI (built with GEOSPH_MPI): Zoltan's recursive coordinate bisection
// splits the particles of every layer, weighted by their neighbour counts; halo copies travel
// by all-to-all messages; rank 0 gathers the world for the outputs.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/distribution.hpp"

namespace geosph {

// MPI for the process's lifetime (from main): threads may run inside a rank, only the main one
// calls MPI.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  static int rank();
  static int ranks();
  // Stops every rank at once (a failure on one rank that the others would wait for).
  [[noreturn]] static void abort_all(int code);
  // Runs f on rank 0 only (a folder to create, a file to write); an exception there is thrown on
  // every rank, so no rank goes on alone.
  static void on_first_rank(const std::function<void()>& f);
};

struct BalanceOptions {
  double imbalance = 1.15;  // the largest rank's load over the mean that repartitions
};

template <int D>
std::shared_ptr<Distribution<D>> make_mpi_distribution(BalanceOptions options = {});

}  // namespace geosph
