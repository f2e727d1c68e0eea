#pragma once
/// @file pair_terms_sum.hpp
/// @brief sumPairTerms: one particle's sums over its neighbours' pair terms, added in pair order,
/// over either neighbour structure (the step's NeighbourList or the CellList's visitor).
///
/// Over a NeighbourList the terms of a block of pairs are computed first, in SIMD lanes (the pairs
/// do not depend on each other), and kept one array per field; then they are added one pair after
/// the other. So a sum comes out bit for bit as over the visitor, while the costly part (kernel,
/// pair terms) vectorises. The hydro, velocity-gradient and shifting sweeps all use it.
/// Terms: a trivially copyable struct of doubles only; every field is a lane array, so a term a
/// pass does not use should not be a field of its Terms.
/// Sums: a value with add(terms, x_ij). It lives here, not behind a lambda's reference capture:
/// accumulators reached through a capture stay in memory, and GCC then vectorises neither loop's
/// products (bench/results/performance.md, "Measurements behind engine/passes").
#include <Eigen/Core>

#include <array>
#include <bit>
#include <cstddef>
#include <type_traits>

#include "engine/neighbour_list.hpp"
#include "engine/particle_store.hpp"

namespace sph {

/// termsOf(j, x_ij, r) -> Terms for each neighbour j of particle i; sums.add(terms, x_ij) in pair order.
/// Always inlined: GCC calls it out of line for the 3D gradient otherwise, which is slower
/// (bench/results/performance.md, "Measurements behind engine/passes").
template <int D, class Sums, class Neighbours, class TermsOf>
[[gnu::always_inline]] inline Sums sumPairTerms(const ParticleStore<D>& s, const Neighbours& neighbours,
                                                Eigen::Index i, const TermsOf& termsOf, Sums sums = {}) {
  using Terms = std::invoke_result_t<const TermsOf&, Eigen::Index, const std::array<double, D>&, double>;
  if constexpr (std::is_same_v<Neighbours, NeighbourList<D>>) {
    constexpr int B = PairBlock<D>::kSize;
    constexpr int F = static_cast<int>(sizeof(Terms) / sizeof(double));
    static_assert(std::is_trivially_copyable_v<Terms> && sizeof(Terms) == F * sizeof(double),
                  "pair terms must be made of doubles only");
    using Fields = std::array<double, F>;
    PairBlock<D> block;
    alignas(64) double lanes[F][B];
    for (auto pairs = neighbours.cursor(i); neighbours.nextBlock(s, i, pairs, block);) {
      const int m = block.size;
      // ivdep (the lanes are independent), not omp simd: GCC turns an omp simd loop's local
      // aggregates (x_ij, the terms) into per-lane arrays before inlining and then gives up.
#pragma GCC ivdep
      for (int q = 0; q < m; ++q) {
        std::array<double, D> x_ij;
        for (int d = 0; d < D; ++d) x_ij[d] = block.x_ij[d][q];
        const Fields t = std::bit_cast<Fields>(termsOf(Eigen::Index{block.j[q]}, x_ij, block.r[q]));
        // Unrolled whatever F is (3D corrected gradient: 18): a loop left inside would stop the
        // lanes loop from vectorising ("control flow in loop").
#pragma GCC unroll 32
        for (int f = 0; f < F; ++f) lanes[f][q] = t[f];
      }
      for (int q = 0; q < m; ++q) {
        std::array<double, D> x_ij;
        for (int d = 0; d < D; ++d) x_ij[d] = block.x_ij[d][q];
        Fields t;
#pragma GCC unroll 32
        for (int f = 0; f < F; ++f) t[f] = lanes[f][q];
        sums.add(std::bit_cast<Terms>(t), x_ij);
      }
    }
  } else {
    neighbours.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
      sums.add(termsOf(j, x_ij, r), x_ij);
    });
  }
  return sums;
}

/// A sweep that carries no other pass's sums (see WithRider).
struct NoRider {};

/// A sweep's own pair terms and sums side by side with a rider's: another pass's sums over the
/// same pairs, added in the same walk so that the pairs are visited once (e.g. the shift's
/// concentration gradient in the velocity-gradient sweep). Each part is added as it would be alone,
/// so both come out bit for bit as in a sweep of their own.
template <class OwnTerms, class RiderTerms>
struct TermsWithRider {
  OwnTerms own;
  RiderTerms rider;
};
template <class OwnSums, class RiderSums>
struct SumsWithRider {
  OwnSums own{};
  RiderSums rider{};
  template <class Terms, std::size_t D>
  void add(const Terms& t, const std::array<double, D>& x_ij) {
    own.add(t.own, x_ij);
    rider.add(t.rider, x_ij);
  }
};

}  // namespace sph
