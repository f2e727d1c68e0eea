#pragma once
// The main of a test executable that runs on any number of ranks: without --mpi the single
// process (MPI never started), with --mpi (under mpirun) every rank; only rank 0 prints the
// results, the others only their failures, and every rank exits with the same code.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <optional>

#include "engine/communicator.hpp"

namespace sph::testing_mpi {

/// Prints a failed assertion with the rank that saw it.
class RankFailurePrinter : public testing::EmptyTestEventListener {
 public:
  explicit RankFailurePrinter(int rank) : rank_(rank) {}
  void OnTestPartResult(const testing::TestPartResult& result) override {
    if (result.failed())
      std::fprintf(stderr, "rank %d: %s:%d: %s\n", rank_, result.file_name() ? result.file_name() : "?",
                   result.line_number(), result.summary());
  }

 private:
  int rank_;
};

inline int runOnEveryRank(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const bool underMpi = argc > 1 && std::strcmp(argv[1], "--mpi") == 0;
  std::optional<MpiSession> mpi;
  if (underMpi) mpi.emplace(argc, argv);
  const Communicator comm = Communicator::world();
  if (underMpi && !comm.distributed()) {
    std::fprintf(stderr, "--mpi, but MPI did not start (a build without MPI?)\n");
    return 1;
  }
  if (!comm.isRoot()) {
    testing::TestEventListeners& listeners = testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new RankFailurePrinter(comm.rank()));
  }
  const bool failed = RUN_ALL_TESTS() != 0;
  // The same code on every rank, so that mpirun's and ctest's verdict does not depend on which
  // rank failed.
  return comm.anyOf(failed) ? 1 : 0;
}

}  // namespace sph::testing_mpi
