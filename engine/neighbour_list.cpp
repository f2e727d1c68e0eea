#include "engine/neighbour_list.hpp"

#include <omp.h>

namespace sph {

template <int D>
void NeighbourList<D>::build(const ParticleStore<D>& store, const CellList<D>& cells) {
  const Index n = store.nFluid;
  first_.resize(static_cast<std::size_t>(n));
  count_.resize(static_cast<std::size_t>(n));
  const int threads = omp_get_max_threads();
  if (static_cast<int>(buffers_.size()) < threads) buffers_.resize(static_cast<std::size_t>(threads));
  const double cut2 = cells.cutoff() * cells.cutoff();
  const auto& grid = cells.gridSize();
  const std::int32_t* sorted = cells.sorted().data();
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    const Index begin = n * t / nt, end = n * (t + 1) / nt;
    std::vector<std::int32_t>& buf = buffers_[static_cast<std::size_t>(t)];
    std::size_t used = 0;
    for (Index i = begin; i < end; ++i) {
      const std::size_t before = used;
      std::array<double, D> xi;
      for (int d = 0; d < D; ++d) xi[d] = store.x[d][i];
      // The visitor's rows and candidates in its order, kept without a branch: every candidate
      // is written, and the count advances only for a neighbour (r < cutoff, j != i). The test
      // is the visitor's own (same r2 arithmetic), so the pairs are exactly its pairs.
      auto row = [&](Index centre) {
        const Index rowBegin = cells.cellStart(centre - 1), rowEnd = cells.cellStart(centre + 2);
        if (used + static_cast<std::size_t>(rowEnd - rowBegin) > buf.size())
          buf.resize(2 * buf.size() + static_cast<std::size_t>(rowEnd - rowBegin) + 1024);
        std::int32_t* out = buf.data();
        for (Index k = rowBegin; k < rowEnd; ++k) {
          const std::int32_t j = sorted[k];
          double r2 = 0.0;
          for (int d = 0; d < D; ++d) {
            const double xij = xi[d] - store.x[d][j];
            r2 += xij * xij;
          }
          out[used] = j;
          used += static_cast<std::size_t>((r2 < cut2) & (j != i));
        }
      };
      const Index c = cells.cellOf(store, i);
      if constexpr (D == 2) {
        for (Index dy = -1; dy <= 1; ++dy) row(c + dy * grid[0]);
      } else {
        for (Index dz = -1; dz <= 1; ++dz)
          for (Index dy = -1; dy <= 1; ++dy) row(c + dy * grid[0] + dz * grid[0] * grid[1]);
      }
      count_[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(used - before);
    }
    // Pointers only now: the buffer may have moved while it grew.
    const std::int32_t* next = buf.data();
    for (Index i = begin; i < end; ++i) {
      first_[static_cast<std::size_t>(i)] = next;
      next += count_[static_cast<std::size_t>(i)];
    }
  }
}

template <int D>
Eigen::Index NeighbourList<D>::pairs() const {
  Index total = 0;
  for (std::int32_t c : count_) total += c;
  return total;
}

template <int D>
std::size_t NeighbourList<D>::bytesAllocated() const {
  std::size_t bytes = first_.capacity() * sizeof(const std::int32_t*) + count_.capacity() * sizeof(std::int32_t);
  for (const auto& b : buffers_) bytes += b.capacity() * sizeof(std::int32_t);
  return bytes;
}

template class NeighbourList<2>;
template class NeighbourList<3>;

}  // namespace sph
