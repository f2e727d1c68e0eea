#pragma once
/// @file communicator.hpp
/// @brief The one place that talks to MPI (issue 20): the ranks of a run, the collectives a
/// distributed run needs (global max/min/sum, a stop flag, the stop reason, per-rank counts) and
/// the point-to-point transport of byte buffers between neighbour ranks (halos, migration).
///
/// Only engine/communicator.cpp includes mpi.h. A build without MPI (SPH_MPI=OFF) or a process
/// not started by mpirun uses the single-process Communicator, which is size 1 and calls no MPI
/// function, so every caller is written once for both.
///
/// Every rank must call each collective in the same order (as with MPI itself); all are
/// blocking and called by one thread (the OpenMP master) only.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sph {

/// MPI_Init_thread on construction and MPI_Finalize on destruction: one, in the program's main,
/// created only when the launcher (mpirun) started the process, so a plain run never starts MPI.
/// Without MPI support built in it does nothing. Not copyable or movable: MPI starts once.
class MpiSession {
 public:
  /// Starts MPI with MPI_THREAD_FUNNELED (OpenMP threads run the passes, only the master thread
  /// calls MPI). Throws std::runtime_error if MPI gives less.
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  /// True when this binary was built with MPI (SPH_MPI=ON).
  static bool builtWithMpi();
};

/// A byte buffer bound for, or received from, one rank.
struct RankBuffer {
  int rank = 0;
  std::vector<std::byte> bytes;
};

/// A group of ranks: rank(), size() and the collectives over it. A value type (copies name the
/// same group); the default one is the single process, size 1, and calls no MPI function.
class Communicator {
 public:
  /// The single process: rank 0 of 1, no MPI.
  Communicator() = default;

  /// Every rank of the run (MPI_COMM_WORLD) when MPI has been started by an MpiSession, else the
  /// single process.
  static Communicator world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool isRoot() const { return rank_ == 0; }
  /// True when this communicator goes through MPI (possibly with size 1 under mpirun -np 1).
  bool distributed() const { return distributed_; }

  /// The largest / smallest value over the ranks (order-independent, so exact). A NaN on any rank
  /// gives an unspecified result: test for it with anyOf first.
  double max(double value) const;
  double min(double value) const;
  std::int64_t max(std::int64_t value) const;
  std::int64_t min(std::int64_t value) const;

  /// The sum over the ranks, added in rank order (r0 + r1 + ... left to right) from every rank's
  /// partial, so every rank gets the same bits and the result does not depend on MPI's reduction
  /// tree: the same on every run with the same partials.
  double sum(double value) const;
  /// The exact sum of integer counts over the ranks.
  std::int64_t sum(std::int64_t value) const;

  /// True on every rank if `flag` is true on any rank: every rank stops at the same step.
  bool anyOf(bool flag) const;

  /// Rank 0's `text` on every rank (the other ranks' argument is ignored): every rank stops with
  /// the same reason.
  std::string broadcastFromRoot(const std::string& text) const;

  /// Every rank's `count`, indexed by rank (e.g. the particles each rank holds, for the offsets
  /// of its global ids or its piece of an output file).
  std::vector<std::int64_t> allGather(std::int64_t count) const;

  /// Sends each buffer of `outgoing` to its rank and receives one buffer from each rank in
  /// `sources`, returned in the order of `sources`. Buffers may be empty; a rank may send to
  /// itself. Each rank appears at most once in either list, and the lists must match across the
  /// ranks (a sends to b exactly when b lists a as a source). Non-blocking sends, then a matched
  /// probe per source for the size: no size message and no deadlock whatever the order.
  std::vector<RankBuffer> exchange(std::span<const RankBuffer> outgoing, std::span<const int> sources) const;

 private:
  Communicator(int handle, int rank, int size) : distributed_(true), handle_(handle), rank_(rank), size_(size) {}

  bool distributed_ = false;
  int handle_ = 0;  // the MPI communicator as MPI_Comm_c2f gives it (no mpi.h in this header)
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace sph
