#include "engine/communicator.hpp"

#include <algorithm>
#include <climits>
#include <stdexcept>
#include <string>
#include <type_traits>

#ifdef SPH_WITH_MPI
#include <mpi.h>
#endif

namespace sph {

namespace {

void checkRank(int rank, int size) {
  if (rank < 0 || rank >= size)
    throw std::invalid_argument("Communicator::exchange: rank " + std::to_string(rank) + " of " + std::to_string(size));
}

#ifdef SPH_WITH_MPI

constexpr int kExchangeTag = 2001;

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) {
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(code, text, &length);
    throw std::runtime_error(std::string(what) + ": " + std::string(text, static_cast<std::size_t>(length)));
  }
}

#endif

enum class Reduction { Max, Min, Sum, Or };

// One value reduced over the ranks of a distributed communicator (the exact, order-independent
// reductions: integer sums, maxima, minima, or); the single process's own value otherwise.
template <class T>
T allReduce([[maybe_unused]] bool distributed, [[maybe_unused]] int handle, T value, [[maybe_unused]] Reduction reduction) {
#ifdef SPH_WITH_MPI
  if (distributed) {
    const MPI_Datatype type = std::is_same_v<T, double> ? MPI_DOUBLE : std::is_same_v<T, int> ? MPI_INT : MPI_INT64_T;
    const MPI_Op op = reduction == Reduction::Max ? MPI_MAX
                      : reduction == Reduction::Min ? MPI_MIN
                      : reduction == Reduction::Sum ? MPI_SUM
                                                    : MPI_LOR;
    T result{};
    check(MPI_Allreduce(&value, &result, 1, type, op, MPI_Comm_f2c(handle)), "MPI_Allreduce");
    return result;
  }
#endif
  return value;
}

}  // namespace

#ifdef SPH_WITH_MPI

MpiSession::MpiSession(int& argc, char**& argv) {
  int provided = MPI_THREAD_SINGLE;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("MPI gives no MPI_THREAD_FUNNELED support, which the OpenMP passes need");
  }
  // Errors come back as codes (turned into exceptions) rather than aborting every rank at once.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

bool MpiSession::builtWithMpi() { return true; }

#else

MpiSession::MpiSession(int&, char**&) {}

MpiSession::~MpiSession() = default;

bool MpiSession::builtWithMpi() { return false; }

#endif

Communicator Communicator::world() {
#ifdef SPH_WITH_MPI
  int started = 0, finished = 0;
  MPI_Initialized(&started);
  MPI_Finalized(&finished);
  if (started && !finished) {
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    return Communicator{static_cast<int>(MPI_Comm_c2f(MPI_COMM_WORLD)), rank, size};
  }
#endif
  return Communicator{};
}

double Communicator::max(double value) const { return allReduce(distributed_, handle_, value, Reduction::Max); }
double Communicator::min(double value) const { return allReduce(distributed_, handle_, value, Reduction::Min); }
std::int64_t Communicator::max(std::int64_t value) const { return allReduce(distributed_, handle_, value, Reduction::Max); }
std::int64_t Communicator::min(std::int64_t value) const { return allReduce(distributed_, handle_, value, Reduction::Min); }

double Communicator::sum(double value) const {
#ifdef SPH_WITH_MPI
  if (distributed_) {
    // MPI_Allreduce may add in any order (and differently on different ranks); every rank instead
    // takes all the partials and adds them in rank order, left to right, so all get the same bits.
    std::vector<double> partials(static_cast<std::size_t>(size_));
    check(MPI_Allgather(&value, 1, MPI_DOUBLE, partials.data(), 1, MPI_DOUBLE, MPI_Comm_f2c(handle_)), "MPI_Allgather");
    double total = 0.0;
    for (const double p : partials) total += p;
    return total;
  }
#endif
  return value;
}

std::int64_t Communicator::sum(std::int64_t value) const { return allReduce(distributed_, handle_, value, Reduction::Sum); }

bool Communicator::anyOf(bool flag) const { return allReduce(distributed_, handle_, flag ? 1 : 0, Reduction::Or) != 0; }

std::string Communicator::broadcastFromRoot(const std::string& text) const {
#ifdef SPH_WITH_MPI
  if (distributed_) {
    const MPI_Comm comm = MPI_Comm_f2c(handle_);
    std::int64_t length = isRoot() ? static_cast<std::int64_t>(text.size()) : 0;
    check(MPI_Bcast(&length, 1, MPI_INT64_T, 0, comm), "MPI_Bcast");
    if (length > INT_MAX) throw std::length_error("Communicator::broadcastFromRoot: text over 2 GiB");
    std::string result = isRoot() ? text : std::string(static_cast<std::size_t>(length), '\0');
    check(MPI_Bcast(result.data(), static_cast<int>(length), MPI_CHAR, 0, comm), "MPI_Bcast");
    return result;
  }
#endif
  return text;
}

std::vector<std::int64_t> Communicator::allGather(std::int64_t count) const {
#ifdef SPH_WITH_MPI
  if (distributed_) {
    std::vector<std::int64_t> counts(static_cast<std::size_t>(size_));
    check(MPI_Allgather(&count, 1, MPI_INT64_T, counts.data(), 1, MPI_INT64_T, MPI_Comm_f2c(handle_)), "MPI_Allgather");
    return counts;
  }
#endif
  return {count};
}

std::vector<RankBuffer> Communicator::exchange(std::span<const RankBuffer> outgoing, std::span<const int> sources) const {
  for (const RankBuffer& b : outgoing) checkRank(b.rank, size_);
  for (const int source : sources) checkRank(source, size_);
#ifdef SPH_WITH_MPI
  if (distributed_) {
    const MPI_Comm comm = MPI_Comm_f2c(handle_);
    std::vector<MPI_Request> sends(outgoing.size());
    for (std::size_t k = 0; k < outgoing.size(); ++k) {
      const RankBuffer& b = outgoing[k];
      if (b.bytes.size() > static_cast<std::size_t>(INT_MAX))
        throw std::length_error("Communicator::exchange: a buffer over 2 GiB");
      check(MPI_Isend(b.bytes.data(), static_cast<int>(b.bytes.size()), MPI_BYTE, b.rank, kExchangeTag, comm, &sends[k]),
            "MPI_Isend");
    }
    // A matched probe (MPI_Mprobe/MPI_Mrecv) per source gives the size without a size message and
    // hands that very message to the receive; MPI's non-overtaking order between a pair of ranks
    // keeps successive exchanges apart.
    std::vector<RankBuffer> received;
    received.reserve(sources.size());
    for (const int source : sources) {
      MPI_Message message;
      MPI_Status status;
      check(MPI_Mprobe(source, kExchangeTag, comm, &message, &status), "MPI_Mprobe");
      int count = 0;
      check(MPI_Get_count(&status, MPI_BYTE, &count), "MPI_Get_count");
      RankBuffer& in = received.emplace_back(RankBuffer{source, std::vector<std::byte>(static_cast<std::size_t>(count))});
      check(MPI_Mrecv(in.bytes.data(), count, MPI_BYTE, &message, MPI_STATUS_IGNORE), "MPI_Mrecv");
    }
    check(MPI_Waitall(static_cast<int>(sends.size()), sends.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
    return received;
  }
#endif
  // One process: what it sends to itself is what it receives.
  std::vector<RankBuffer> received;
  for (const int source : sources) {
    const auto sent = std::find_if(outgoing.begin(), outgoing.end(), [](const RankBuffer& b) { return b.rank == 0; });
    if (sent == outgoing.end())
      throw std::invalid_argument("Communicator::exchange: rank 0 receives from itself but sends nothing");
    received.push_back(RankBuffer{source, sent->bytes});
  }
  return received;
}

}  // namespace sph
