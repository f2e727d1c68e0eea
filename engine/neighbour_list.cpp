#include "engine/neighbour_list.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>

#if defined(__AVX512F__) && defined(__AVX512VL__) && !defined(SPH_SCALAR_LIST_CHECK)
#include <immintrin.h>
#define SPH_NEIGHBOUR_LIST_AVX512 1
#endif

namespace sph {

template <int D>
typename NeighbourList<D>::Word* NeighbourList<D>::Blocks::reserve(std::size_t more) {
  if (blocks.empty()) blocks.emplace_back(kBlockEntries);
  if (used + more <= blocks[current].size()) return blocks[current].data();
  // Start the next block (reusing one from an earlier build if it is large enough).
  const std::size_t next = current + 1;
  if (next == blocks.size()) blocks.emplace_back(std::max(kBlockEntries, more));
  else if (blocks[next].size() < more) blocks[next].assign(std::max(kBlockEntries, more), 0);
  wordsUsed += used;
  current = next;
  used = 0;
  return blocks[current].data();
}

namespace {

/// 3D encoding (neighbour_list.hpp): js[1, found) as differences from the entry before (js[0] =
/// i), written at words[w...]; a difference outside +-32767 as the escape and the j itself.
/// Returns the new end of the words used.
std::size_t encodeDifferences(const std::int32_t* js, std::size_t found, std::int16_t* words, std::size_t w) {
  std::size_t k = 1;
#ifdef SPH_NEIGHBOUR_LIST_AVX512
  // Sixteen at a time while every difference fits in 16 bits (the usual case); from the first
  // chunk that does not, one by one.
  const __m512i maxDelta = _mm512_set1_epi32(32767), minDelta = _mm512_set1_epi32(-32767);
  for (; k < found; k += 16) {
    const std::size_t left = found - k;
    const __mmask16 lanes = left >= 16 ? __mmask16(0xffff) : static_cast<__mmask16>((1u << left) - 1);
    const __m512i delta = _mm512_sub_epi32(_mm512_maskz_loadu_epi32(lanes, js + k),
                                           _mm512_maskz_loadu_epi32(lanes, js + k - 1));
    if (_mm512_mask_cmpgt_epi32_mask(lanes, delta, maxDelta) | _mm512_mask_cmplt_epi32_mask(lanes, delta, minDelta))
      break;
    _mm512_mask_cvtepi32_storeu_epi16(words + w, lanes, delta);
    w += std::min<std::size_t>(16, left);
  }
#endif
  for (; k < found; ++k) {
    const std::int32_t j = js[k];
    const std::int64_t delta = static_cast<std::int64_t>(j) - js[k - 1];
    if (delta > -32768 && delta < 32768) [[likely]] {
      words[w++] = static_cast<std::int16_t>(delta);
    } else {
      const auto bits = static_cast<std::uint32_t>(j);
      words[w++] = kNeighbourEscape;
      words[w++] = static_cast<std::int16_t>(static_cast<std::uint16_t>(bits & 0xffffu));
      words[w++] = static_cast<std::int16_t>(static_cast<std::uint16_t>(bits >> 16));
    }
  }
  return w;
}

/// Sort [begin, end) ascending. By insertion: a particle's candidates come row of cells by row,
/// and the store is kept in cell order, so they are nearly sorted already.
void sortRun(std::int32_t* begin, std::int32_t* end) {
  for (std::int32_t* p = begin + 1; p < end; ++p) {
    const std::int32_t v = *p;
    std::int32_t* q = p;
    for (; q > begin && q[-1] > v; --q) *q = q[-1];
    *q = v;
  }
}

}  // namespace

template <int D>
void NeighbourList<D>::collect(const ParticleStore<D>& store, const CellList<D>& cells, Index i, Blocks& out,
                               bool sortByIndex) {
  // The scratch (3D, or any periodic axis): out.found[0] = i (what the first difference is taken
  // from), then i's neighbours. 2D without periodic axes writes to the block and never reads it.
  const bool scratch = kDelta || cells.anyPeriodic();
  if (scratch) {
    if (out.found.empty()) out.found.resize(64);
    out.found[0] = static_cast<std::int32_t>(i);
  }
  std::size_t found = 1;  // entries of out.found in use
  if (cells.anyPeriodic()) {
    // Periodic axes: the visitor itself (wrapped cells, minimum image) decides the pairs.
    cells.forEachNeighbor(store, i, [&](Index j, const std::array<double, D>&, double) {
      if (found == out.found.size()) out.found.resize(2 * found + 64);
      out.found[found++] = static_cast<std::int32_t>(j);
    });
    if (sortByIndex) sortRun(out.found.data() + 1, out.found.data() + found);
  } else {
    // The visitor's rows and candidates in its order, kept without a branch: every candidate is
    // written, and the count advances only for a neighbour (r < cutoff, j != i) by the visitor's
    // own test on the same r2 arithmetic, so the pairs are exactly its pairs.
    const double cut2 = cells.cutoff() * cells.cutoff();
    const auto& grid = cells.gridSize();
    const std::int32_t* sorted = cells.sorted().data();
    std::array<double, D> xi;
    for (int d = 0; d < D; ++d) xi[d] = store.x()[d][i];
    // The rows of cells around i's, and every candidate in them: room for all of them is made
    // first, so that they can be written straight to where they end up (2D: the list's block;
    // 3D: the scratch the differences are encoded from).
    const Index c = cells.cellOf(store, i);
    std::array<Index, D == 2 ? 3 : 9> centres;
    if constexpr (D == 2) {
      for (int dy = -1; dy <= 1; ++dy) centres[static_cast<std::size_t>(dy + 1)] = c + dy * grid[0];
    } else {
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          centres[static_cast<std::size_t>(3 * (dz + 1) + dy + 1)] = c + dy * grid[0] + dz * grid[0] * grid[1];
    }
    std::size_t candidates = 0;
    for (Index centre : centres) candidates += static_cast<std::size_t>(cells.cellStart(centre + 2) - cells.cellStart(centre - 1));
    std::int32_t* data;
    std::size_t used;
    if constexpr (kDelta) {
      if (out.found.size() < 1 + candidates) out.found.resize(2 * (1 + candidates));
      data = out.found.data();
      used = 1;
    } else {
      data = out.reserve(candidates);
      used = out.used;
    }
    const std::size_t base = used;
    for (Index centre : centres) {
      const Index rowBegin = cells.cellStart(centre - 1), rowEnd = cells.cellStart(centre + 2);
      Index k = rowBegin;
#ifdef SPH_NEIGHBOUR_LIST_AVX512
      // Eight candidates at a time: gather x_j, the same r2 arithmetic (0 + dx0^2 + dx1^2 ...,
      // no fused multiply-add), and a compress-store of the accepted j in order: exactly the
      // scalar loop's result below, without its per-candidate work.
      const __m512d cut2v = _mm512_set1_pd(cut2);
      const __m256i self = _mm256_set1_epi32(static_cast<std::int32_t>(i));
      __m512d xiv[D];
      for (int d = 0; d < D; ++d) xiv[d] = _mm512_set1_pd(xi[d]);
      for (; k + 8 <= rowEnd; k += 8) {
        const __m256i jv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(sorted + k));
        __m512d r2 = _mm512_setzero_pd();
        for (int d = 0; d < D; ++d) {
          const __m512d dx = _mm512_sub_pd(xiv[d], _mm512_i32gather_pd(jv, store.x()[d].data(), 8));
          r2 = _mm512_add_pd(r2, _mm512_mul_pd(dx, dx));
        }
        const __mmask8 keep = static_cast<__mmask8>(_mm512_cmp_pd_mask(r2, cut2v, _CMP_LT_OQ) &
                                                    ~_mm256_cmpeq_epi32_mask(jv, self));
        _mm256_mask_compressstoreu_epi32(data + used, keep, jv);
        used += static_cast<std::size_t>(std::popcount(static_cast<unsigned>(keep)));
      }
#endif
      for (; k < rowEnd; ++k) {
        const std::int32_t j = sorted[k];
        double r2 = 0.0;
        for (int d = 0; d < D; ++d) {
          const double xij = xi[d] - store.x()[d][j];
          r2 += xij * xij;
        }
        data[used] = j;
        used += static_cast<std::size_t>((r2 < cut2) & (j != i));
      }
    }
    if (sortByIndex) sortRun(data + base, data + used);
    if constexpr (!kDelta) {  // 2D: written in place
      first_[static_cast<std::size_t>(i)] = data + base;
      count_[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(used - base);
      out.used = used;
      return;
    }
    found = used;
  }
  const std::size_t pairs = found - 1;
  const std::int32_t* js = out.found.data();
  Word* words;
  if constexpr (kDelta) {
    words = out.reserve(3 * pairs);  // at worst every pair escaped
    first_[static_cast<std::size_t>(i)] = words + out.used;
    out.used = encodeDifferences(js, found, words, out.used);
  } else {  // 2D: the j as they are
    words = out.reserve(pairs);
    first_[static_cast<std::size_t>(i)] = words + out.used;
    std::copy_n(js + 1, pairs, words + out.used);
    out.used += pairs;
  }
  count_[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(pairs);
}

template <int D>
void NeighbourList<D>::build(const ParticleStore<D>& store, const CellList<D>& cells) {
  skinnedCut2_ = 0.0;
  build(store, cells, false);
}

template <int D>
void NeighbourList<D>::buildWithSkin(const ParticleStore<D>& store, const CellList<D>& cells, double cutoff_m) {
  skinnedCut2_ = cutoff_m * cutoff_m;
  build(store, cells, true);
}

template <int D>
void NeighbourList<D>::build(const ParticleStore<D>& store, const CellList<D>& cells, bool sortByIndex) {
  cells_ = &cells;
  const Index n = store.nOwned();  // rows: the particles the sweeps update
  first_.resize(static_cast<std::size_t>(n));
  count_.resize(static_cast<std::size_t>(n));
  const int threads = omp_get_max_threads();
  if (static_cast<int>(threads_.size()) < threads) threads_.resize(static_cast<std::size_t>(threads));
  for (auto& t : threads_) t.wordsUsed = 0;
  int ran = 1;  // threads in the region
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    const auto [begin, end] = threadRange(t, nt);  // the last build's balance (equal for the first)
    Blocks& out = threads_[static_cast<std::size_t>(t)];
    out.current = 0;
    out.used = 0;
    out.wordsUsed = 0;
    out.begin = begin;
    out.end = end;
    for (Index i = begin; i < end; ++i) collect(store, cells, i, out, sortByIndex);
    out.wordsUsed += out.used;
    Index pairs = 0;
    for (Index i = begin; i < end; ++i) pairs += count_[static_cast<std::size_t>(i)];
    out.pairs = pairs;
    if (t == 0) ran = nt;
  }
  // The sweeps' split: boundaries where the running pair count passes k/threads of the total.
  // The threads' ranges are contiguous and in order, so only the ranges a boundary falls in are
  // scanned (a serial pass over all particles would be the one serial part of the build).
  Index total = 0;
  for (int t = 0; t < ran; ++t) total += threads_[static_cast<std::size_t>(t)].pairs;
  split_.assign(static_cast<std::size_t>(threads) + 1, n);
  split_[0] = 0;
  Index before = 0;  // pairs of the ranges before thread t's
  int next = 1;
  for (int t = 0; t < ran && next < threads; ++t) {
    const Blocks& range = threads_[static_cast<std::size_t>(t)];
    if ((before + range.pairs) * threads >= total * next) {
      Index running = before;
      for (Index i = range.begin; i < range.end && next < threads; ++i) {
        running += count_[static_cast<std::size_t>(i)];
        while (next < threads && running * threads >= total * next) split_[static_cast<std::size_t>(next++)] = i + 1;
      }
    }
    before += range.pairs;
  }
}

template <int D>
std::pair<Eigen::Index, Eigen::Index> NeighbourList<D>::threadRange(int t, int nt) const {
  const Index n = particles();
  if (static_cast<int>(split_.size()) != nt + 1 || split_.back() != n) return {n * t / nt, n * (t + 1) / nt};
  return {split_[static_cast<std::size_t>(t)], split_[static_cast<std::size_t>(t) + 1]};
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
  for (const auto& t : threads_) {
    for (const auto& b : t.blocks) bytes += b.capacity() * sizeof(Word);
    bytes += t.found.capacity() * sizeof(std::int32_t);
  }
  return bytes;
}

template <int D>
Eigen::Index NeighbourList<D>::wordsUsed() const {
  Index words = 0;
  for (const auto& t : threads_) words += static_cast<Index>(t.wordsUsed);
  return words;
}

template class NeighbourList<2>;
template class NeighbourList<3>;

}  // namespace sph
