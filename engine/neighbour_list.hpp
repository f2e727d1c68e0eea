#pragma once
/// @file neighbour_list.hpp
/// @brief The neighbours of every fluid particle, collected from a cell list and shared by the
/// step's fluid sweeps (velocity gradient, hydro): every step (build), or with a skin as a Verlet
/// list reused over several steps (buildWithSkin; Simulation::updateNeighbours decides when).
///
/// Why: the cell scan looks at ~3x (2D) to ~5x (3D) more candidates than it finds neighbours, and
/// the accept/reject branch is unpredictable; with a list, that scan is done once per step instead
/// of once per sweep, and the sweeps run over exactly the neighbours without a branch.
/// Only the indices j are kept: x_ij and r are recomputed by the same arithmetic as the cell
/// list's visitor (the minimum image on periodic axes, CellList::separation), so a sweep over the
/// list gives bit for bit the cell scan's result (same pairs, order, x_ij and r).
/// Encoding in 3D: each j as a 16-bit difference from the one before (from i for the first). The
/// store is sorted by cell, so consecutive neighbours are close in index and nearly every pair
/// takes 2 bytes instead of 4. Why: a 3D particle has several times the 2D neighbours, and with
/// 4-byte indices its list was the largest part of its memory. A difference outside +-32767 is
/// written as kNeighbourEscape and the 32-bit j in two more words.
/// In 2D j is kept as is: there the decoding costs step time and 2D memory is not short
/// (measurements: bench/results/performance.md, "Measurements behind engine/neighbour_list.hpp").
/// Storage: fixed-size blocks per thread, allocated once and reused, a particle's neighbours
/// contiguous inside one block: no reallocation while building.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/particle_store.hpp"

#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512VL__) && !defined(SPH_SCALAR_LIST_CHECK)
#include <immintrin.h>
#define SPH_NEIGHBOUR_DECODE_AVX512 1
#endif

namespace sph {

/// The escape word of an encoded neighbour list: the next two words hold j itself (low, high 16 bits).
inline constexpr std::int16_t kNeighbourEscape = INT16_MIN;

/// The geometry of up to kSize consecutive pairs (i, j_q) of one particle, one array per
/// quantity, so that a sweep's per-pair arithmetic over it can run in SIMD lanes.
template <int D>
struct PairBlock {
  static constexpr int kSize = 32;
  int size = 0;                                          ///< pairs held, <= kSize
  alignas(64) std::int32_t j[kSize];                     ///< the neighbours
  alignas(64) double x_ij[D][kSize];                     ///< x_i - x_j (m), per axis
  alignas(64) double r[kSize];                           ///< |x_ij| (m)
};

template <int D>
class NeighbourList {
 public:
  using Index = Eigen::Index;

  /// Collect the neighbours of the owned fluid particles [0, store.nOwned()) from `cells` (built for `store`),
  /// in the visitor's order. OpenMP: each thread fills its own blocks for a range of particles.
  /// `cells` must outlive the list's use (x_ij on periodic axes is taken from it).
  void build(const ParticleStore<D>& store, const CellList<D>& cells);

  /// A Verlet list: the pairs within cells.cutoff() = cutoff_m + skin, each particle's sorted by
  /// j, for reuse over the following steps while no particle has moved more than skin / 2 (the
  /// caller checks that). Why sorted: the sums then take the pairs within cutoff_m in an order that
  /// does not depend on when the list was built, so the result does not depend on the skin or on
  /// where a run was resumed. The pairs beyond cutoff_m stay in the list: the block sweeps
  /// (nextBlock) get them and their terms are exactly zero (every term carries the kernel
  /// gradient, 0 beyond the support); forEachNeighbor skips them.
  void buildWithSkin(const ParticleStore<D>& store, const CellList<D>& cells, double cutoff_m);

  /// Call f(j, x_ij, r_ij) for every neighbour j of fluid particle i, as CellList::forEachNeighbor
  /// (with a skin: the pairs within the cutoff only, in j order).
  template <class F>
  void forEachNeighbor(const ParticleStore<D>& s, Index i, F&& f) const;

  /// Number of neighbours of fluid particle i.
  std::int32_t count(Index i) const { return count_[static_cast<std::size_t>(i)]; }
  /// 3D: 16-bit differences (see the file comment); 2D: the 32-bit j themselves.
  static constexpr bool kDelta = D == 3;
  using Word = std::conditional_t<kDelta, std::int16_t, std::int32_t>;

  /// Where a particle's pairs are read from, block by block (the list is decoded in order).
  struct Cursor {
    const Word* word;          ///< next encoded word
    std::int32_t last;         ///< the j decoded last (i before the first)
    std::int32_t left;         ///< pairs not yet read
  };
  Cursor cursor(Index i) const {
    return {first_[static_cast<std::size_t>(i)], static_cast<std::int32_t>(i), count_[static_cast<std::size_t>(i)]};
  }
  /// Fill `block` with i's next min(kSize, left) pairs, x_ij and r by the visitor's own
  /// arithmetic: a sweep over the blocks sees exactly forEachNeighbor's pairs. False when none
  /// are left. Use: `for (auto c = list.cursor(i); list.nextBlock(s, i, c, block);) ...`
  bool nextBlock(const ParticleStore<D>& s, Index i, Cursor& c, PairBlock<D>& block) const;


  /// The fluid particles thread t of nt sweeps: contiguous ranges with about equal numbers of
  /// pairs as of the last build (a particle's cost in a sweep is about its neighbour count; an
  /// equal split of particles leaves the thread with the wall's neighbours ~10% more work).
  std::pair<Index, Index> threadRange(int t, int nt) const;

  Index particles() const { return static_cast<Index>(count_.size()); }
  /// Pairs held (i fluid, any j).
  Index pairs() const;
  /// Bytes of the blocks, per-particle pointers and counts (all kept from step to step).
  std::size_t bytesAllocated() const;
  /// Encoded words in use (2 bytes each), for the memory report.
  Index wordsUsed() const;

 private:
  /// One thread's storage: blocks of encoded words, filled in order, reused by the next build.
  struct alignas(64) Blocks {  // one cache line each: every thread writes its own per particle
    std::vector<std::vector<Word>> blocks;
    std::size_t current = 0, used = 0;  ///< block being filled, words used in it
    std::vector<std::int32_t> found;    ///< the particle being collected: its j (and rejected candidates)
    /// Room for `more` words at the end of the current block, starting a fresh block if needed;
    /// returns the current block's data.
    Word* reserve(std::size_t more);
    std::size_t wordsUsed = 0;  ///< in all blocks, as of the last build
    Index begin = 0, end = 0;   ///< the particles this thread collected in the last build
    Index pairs = 0;            ///< and their pairs
  };
  static constexpr std::size_t kBlockEntries = (std::size_t{1} << 18) / sizeof(Word);  ///< 256 KiB

  /// `sortByIndex`: i's neighbours in j order (buildWithSkin), else in the visitor's.
  void collect(const ParticleStore<D>& store, const CellList<D>& cells, Index i, Blocks& out, bool sortByIndex);
  void build(const ParticleStore<D>& store, const CellList<D>& cells, bool sortByIndex);

  std::vector<Blocks> threads_;
  std::vector<const Word*> first_;  ///< where particle i's encoded neighbours start
  std::vector<std::int32_t> count_;         ///< how many
  std::vector<Index> split_;                ///< threadRange boundaries (threads + 1) of the last build
  const CellList<D>* cells_ = nullptr;
  /// With a skin: the square of the interaction cutoff, below which forEachNeighbor visits a pair.
  /// Without (0): every pair of the list is within it.
  double skinnedCut2_ = 0.0;
};

/// The next j of an encoded list (see the file comment).
inline std::int32_t decodeNeighbour(const std::int32_t*& word, std::int32_t&) { return *word++; }
inline std::int32_t decodeNeighbour(const std::int16_t*& word, std::int32_t& last) {
  const std::int16_t w = *word++;
  if (w == kNeighbourEscape) [[unlikely]] {
    last = static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint16_t>(word[0])) |
                                     (static_cast<std::uint32_t>(static_cast<std::uint16_t>(word[1])) << 16));
    word += 2;
  } else {
    last += w;
  }
  return last;
}

#ifdef SPH_NEIGHBOUR_DECODE_AVX512
/// Decode up to m neighbours into j[0, m), eight at a time while no escape comes up (the usual
/// case): an 8-word load and an 8-lane prefix sum, the same integers as decodeNeighbour's adds.
/// Returns how many were decoded (a multiple of 8, or m); the caller decodes the rest one by one.
/// 256-bit registers, as in the sweeps: 512-bit ones here made the sweeps slower
/// (bench/results/performance.md, "Measurements behind engine/neighbour_list.hpp").
inline int decodeNeighbours8(const std::int16_t*& word, std::int32_t& last, int m, std::int32_t* j) {
  const __m256i zero = _mm256_setzero_si256(), escape = _mm256_set1_epi16(kNeighbourEscape);
  __m256i base = _mm256_set1_epi32(last);
  int q = 0;
  auto decode8 = [&](__m128i w) {
    __m256i v = _mm256_cvtepi16_epi32(w);
    v = _mm256_add_epi32(v, _mm256_alignr_epi32(v, zero, 7));  // lane k += lane k-1
    v = _mm256_add_epi32(v, _mm256_alignr_epi32(v, zero, 6));
    v = _mm256_add_epi32(v, _mm256_alignr_epi32(v, zero, 4));
    v = _mm256_add_epi32(v, base);
    _mm256_store_si256(reinterpret_cast<__m256i*>(j + q), v);  // lanes past m: the last j again
    base = _mm256_permutexvar_epi32(_mm256_set1_epi32(7), v);
  };
  if (m == 32) {  // a full block: one escape test for all 32 words, then four decodes
    const __m256i w0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(word));
    const __m256i w1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(word + 16));
    if (!(_mm256_cmpeq_epi16_mask(w0, escape) | _mm256_cmpeq_epi16_mask(w1, escape))) {
      decode8(_mm256_castsi256_si128(w0)), q = 8;
      decode8(_mm256_extracti128_si256(w0, 1)), q = 16;
      decode8(_mm256_castsi256_si128(w1)), q = 24;
      decode8(_mm256_extracti128_si256(w1, 1));
      word += 32;
      last = j[31];
      return 32;
    }
  }
  for (; q < m; q += 8) {
    const __mmask8 lanes = m - q >= 8 ? __mmask8(0xff) : static_cast<__mmask8>((1u << (m - q)) - 1);
    const __m128i w = _mm_maskz_loadu_epi16(lanes, word);
    if (_mm_mask_cmpeq_epi16_mask(lanes, w, _mm256_castsi256_si128(escape))) break;
    decode8(w);
    word += std::min(8, m - q);
  }
  q = std::min(q, m);
  if (q > 0) last = j[q - 1];
  return q;
}
#endif

template <int D>
template <class F>
inline void NeighbourList<D>::forEachNeighbor(const ParticleStore<D>& s, Index i, F&& f) const {
  const Word* word = first_[static_cast<std::size_t>(i)];
  std::int32_t last = static_cast<std::int32_t>(i);
  const std::int32_t n = count_[static_cast<std::size_t>(i)];
  std::array<double, D> xi;
  for (int d = 0; d < D; ++d) xi[d] = s.x()[d][i];
  if (cells_->anyPeriodic() || skinnedCut2_ > 0.0) {
    const double cut2 = skinnedCut2_;
    for (std::int32_t k = 0; k < n; ++k) {
      const Index j = decodeNeighbour(word, last);
      std::array<double, D> xij;
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) {
        xij[d] = cells_->separation(d, xi[d], s.x()[d][j]);
        r2 += xij[d] * xij[d];
      }
      if (cut2 == 0.0 || r2 < cut2) f(j, xij, std::sqrt(r2));
    }
    return;
  }
  for (std::int32_t k = 0; k < n; ++k) {
    const Index j = decodeNeighbour(word, last);
    std::array<double, D> xij;
    double r2 = 0.0;  // the very arithmetic of CellList::forEachNeighbor
    for (int d = 0; d < D; ++d) {
      xij[d] = xi[d] - s.x()[d][j];
      r2 += xij[d] * xij[d];
    }
    f(j, xij, std::sqrt(r2));
  }
}

template <int D>
inline bool NeighbourList<D>::nextBlock(const ParticleStore<D>& s, Index i, Cursor& c,
                                        PairBlock<D>& block) const {
  const int m = std::min<int>(PairBlock<D>::kSize, c.left);
  if (m <= 0) return false;
  c.left -= m;
  block.size = m;
  // 3D: decoded into block.j first; 2D: read in place and copied to block.j in the loops below.
  const std::int32_t* js = block.j;
  if constexpr (kDelta) {
    // Locals, not c's members: block.j's int32 stores could otherwise alias c.last.
    const Word* word = c.word;
    std::int32_t last = c.last;
    int q = 0;
#ifdef SPH_NEIGHBOUR_DECODE_AVX512
    static_assert(PairBlock<D>::kSize % 8 == 0);
    q = decodeNeighbours8(word, last, m, block.j);
#endif
    for (; q < m; ++q) block.j[q] = decodeNeighbour(word, last);
    c.word = word;
    c.last = last;
  } else {
    js = c.word;
    c.word += m;
  }
  std::array<double, D> xi;
  for (int d = 0; d < D; ++d) xi[d] = s.x()[d][i];
  if (cells_->anyPeriodic()) {
    for (int q = 0; q < m; ++q) {
      const Index j = js[q];
      block.j[q] = js[q];
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) {
        block.x_ij[d][q] = cells_->separation(d, xi[d], s.x()[d][j]);
        r2 += block.x_ij[d][q] * block.x_ij[d][q];
      }
      block.r[q] = std::sqrt(r2);
    }
    return true;
  }
#pragma omp simd
  for (int q = 0; q < m; ++q) {
    const Index j = js[q];
    block.j[q] = js[q];  // (3D: the same value again)
    double r2 = 0.0;  // the very arithmetic of CellList::forEachNeighbor
    for (int d = 0; d < D; ++d) {
      const double xij = xi[d] - s.x()[d][j];
      block.x_ij[d][q] = xij;
      r2 += xij * xij;
    }
    block.r[q] = std::sqrt(r2);
  }
  return true;
}

/// The owned fluid particles [begin, end) thread t of nt sweeps over `neighbours`: balanced by pair
/// count over a NeighbourList, equal shares over the CellList (which does not count pairs).
template <int D>
std::pair<Eigen::Index, Eigen::Index> sweepRange(const NeighbourList<D>& neighbours, const ParticleStore<D>&,
                                                 int t, int nt) {
  return neighbours.threadRange(t, nt);
}
template <int D>
std::pair<Eigen::Index, Eigen::Index> sweepRange(const CellList<D>&, const ParticleStore<D>& s, int t, int nt) {
  return {s.nOwned() * t / nt, s.nOwned() * (t + 1) / nt};
}

extern template class NeighbourList<2>;
extern template class NeighbourList<3>;

}  // namespace sph
