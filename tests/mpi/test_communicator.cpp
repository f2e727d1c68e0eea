// The communicator's collectives and its byte exchange (engine/communicator.hpp), on any number of
// ranks. Registered twice: as a unit test without mpirun (the single process, no MPI call) and,
// with --mpi, under `mpirun -np 2` and `-np 3` (label mpi), where every rank checks what it got.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "engine/communicator.hpp"
#include "tests/support/mpi_main.hpp"

using namespace sph;

namespace {

/// The bits of x, so that "the same on every rank" can be checked through the integer min/max.
std::int64_t bitsOf(double x) { return std::bit_cast<std::int64_t>(x); }

/// The buffer rank `from` sends to rank `to` in exchange round `round`: its length depends on the
/// pair (and is 0 for a third of them), its bytes on the pair, the round and the position.
std::vector<std::byte> bufferFor(int from, int to, int round, std::size_t extra = 0) {
  const std::size_t length = (from + to + round) % 3 == 0 ? 0 : static_cast<std::size_t>(100 * from + to + 1) + extra;
  std::vector<std::byte> bytes(length);
  for (std::size_t k = 0; k < length; ++k) bytes[k] = static_cast<std::byte>((from * 31 + to * 7 + round * 3 + k) & 0xff);
  return bytes;
}

/// Each rank's neighbours in a ring: the next and the previous rank, each once (one rank: itself).
std::vector<int> ringOf(const Communicator& comm) {
  const std::set<int> ring{(comm.rank() + 1) % comm.size(), (comm.rank() + comm.size() - 1) % comm.size()};
  return {ring.begin(), ring.end()};
}

}  // namespace

TEST(Communicator, RankAndSize) {
  const Communicator comm = Communicator::world();
  EXPECT_GE(comm.size(), 1);
  EXPECT_GE(comm.rank(), 0);
  EXPECT_LT(comm.rank(), comm.size());
  EXPECT_EQ(comm.isRoot(), comm.rank() == 0);
  EXPECT_EQ(comm.sum(std::int64_t{1}), comm.size());
  const Communicator single;
  EXPECT_EQ(single.size(), 1);
  EXPECT_EQ(single.rank(), 0);
  EXPECT_FALSE(single.distributed());
}

TEST(Communicator, MaxAndMin) {
  const Communicator comm = Communicator::world();
  const int r = comm.rank(), n = comm.size();
  EXPECT_EQ(comm.max(r + 0.5), n - 0.5);
  EXPECT_EQ(comm.min(r + 0.5), 0.5);
  EXPECT_EQ(comm.max(-1e300 * (r + 1)), -1e300);
  EXPECT_EQ(comm.max(std::int64_t{10} * r), std::int64_t{10} * (n - 1));
  EXPECT_EQ(comm.min(std::int64_t{-r} - (std::int64_t{1} << 40)), -(n - 1) - (std::int64_t{1} << 40));
}

TEST(Communicator, SumIsInRankOrderAndTheSameOnEveryRank) {
  const Communicator comm = Communicator::world();
  const int r = comm.rank(), n = comm.size();
  // 1e16 + 1 rounds back to 1e16, so the order of the additions shows: in rank order every 1.0
  // after rank 0's 1e16 is lost; any other order keeps some of them.
  auto partial = [](int rank) { return rank == 0 ? 1e16 : 1.0; };
  auto irregular = [](int rank) { return std::sin(rank + 1.0) * 1e3 + 1e-7 * rank; };
  for (double (*value)(int) : std::array<double (*)(int), 2>{partial, irregular}) {
    double expected = 0.0;
    for (int k = 0; k < n; ++k) expected += value(k);
    const double s = comm.sum(value(r));
    EXPECT_EQ(bitsOf(s), bitsOf(expected));
    EXPECT_EQ(comm.max(bitsOf(s)), comm.min(bitsOf(s))) << "ranks got different sums";
  }
}

TEST(Communicator, IntegerSumIsExact) {
  const Communicator comm = Communicator::world();
  const std::int64_t big = std::int64_t{1} << 52;
  const std::int64_t n = comm.size();
  EXPECT_EQ(comm.sum(big + comm.rank() + 1), n * big + n * (n + 1) / 2);
}

TEST(Communicator, AnyOfStopsEveryRankTogether) {
  const Communicator comm = Communicator::world();
  EXPECT_FALSE(comm.anyOf(false));
  EXPECT_TRUE(comm.anyOf(true));
  EXPECT_TRUE(comm.anyOf(comm.rank() == comm.size() - 1));
  EXPECT_EQ(comm.anyOf(comm.rank() == 1), comm.size() > 1);
}

TEST(Communicator, BroadcastFromRootGivesEveryRankTheRootsText) {
  const Communicator comm = Communicator::world();
  const std::string reason = "the density of fluid particle 42 deviates by 12% at step 1000";
  EXPECT_EQ(comm.broadcastFromRoot(comm.isRoot() ? reason : "rank " + std::to_string(comm.rank())), reason);
  EXPECT_EQ(comm.broadcastFromRoot(comm.isRoot() ? "" : "not empty"), "");
  const std::string longText(100000, 'x');
  EXPECT_EQ(comm.broadcastFromRoot(comm.isRoot() ? longText : ""), longText);
}

TEST(Communicator, AllGatherGivesEveryRanksCountInRankOrder) {
  const Communicator comm = Communicator::world();
  const auto counts = comm.allGather(std::int64_t{comm.rank()} * comm.rank() + 1);
  ASSERT_EQ(counts.size(), static_cast<std::size_t>(comm.size()));
  for (int k = 0; k < comm.size(); ++k) EXPECT_EQ(counts[static_cast<std::size_t>(k)], std::int64_t{k} * k + 1);
}

TEST(Communicator, ExchangeWithARingOfNeighboursIncludingEmptyBuffers) {
  const Communicator comm = Communicator::world();
  const std::vector<int> ring = ringOf(comm);
  // Several rounds back to back: each round's messages must not be taken for another's.
  for (int round = 0; round < 5; ++round) {
    std::vector<RankBuffer> out;
    for (const int to : ring) out.push_back({to, bufferFor(comm.rank(), to, round)});
    // Receive in the reverse order of sending: the result follows `sources`.
    const std::vector<int> sources(ring.rbegin(), ring.rend());
    const std::vector<RankBuffer> in = comm.exchange(out, sources);
    ASSERT_EQ(in.size(), sources.size());
    for (std::size_t k = 0; k < in.size(); ++k) {
      EXPECT_EQ(in[k].rank, sources[k]);
      EXPECT_EQ(in[k].bytes, bufferFor(sources[k], comm.rank(), round)) << "round " << round << " from " << sources[k];
    }
  }
}

TEST(Communicator, ExchangeWithItselfLargeBuffersAndNoNeighbours) {
  const Communicator comm = Communicator::world();
  // Every rank to every rank, itself included, with buffers past MPI's eager limit (~1 MB).
  std::vector<RankBuffer> out;
  std::vector<int> all;
  for (int to = 0; to < comm.size(); ++to) {
    out.push_back({to, bufferFor(comm.rank(), to, 1, std::size_t{1} << 20)});
    all.push_back(to);
  }
  const std::vector<RankBuffer> in = comm.exchange(out, all);
  ASSERT_EQ(in.size(), all.size());
  for (int from = 0; from < comm.size(); ++from)
    EXPECT_EQ(in[static_cast<std::size_t>(from)].bytes, bufferFor(from, comm.rank(), 1, std::size_t{1} << 20));
  EXPECT_TRUE(comm.exchange({}, {}).empty());
  EXPECT_THROW(comm.exchange({}, std::vector<int>{comm.size()}), std::invalid_argument);
}

int main(int argc, char** argv) { return testing_mpi::runOnEveryRank(argc, argv); }
