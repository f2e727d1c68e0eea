#pragma once
/// @file particle_shifting.hpp
/// @brief ParticleShifting: moves fluid particles a little down the gradient of their own
/// concentration after each step, so that the lattice stays isotropic (numerics.particle_shifting).
///
/// Why: with the continuity density the scheme does not resist an area-preserving deformation of
/// the lattice. Where the flow stretches (a spreading drop: compressed in y, stretched in x) the
/// rows close up until particles sit on top of each other (measured: min pair distance 1e-5 dx
/// on the drop case, with the cubic spline, Wendland C2, h/dx 1.3 or 1.5, Laplacian viscosity
/// or alpha = 0.5 alike). Shifting is the standard cure for free-surface WCSPH.
///
/// The shift (Lind et al. 2012 with the tensile term; its magnitude as in Sun et al. 2017):
///   grad C_i = sum_j V_j (1 + R (W_ij / W(dx))^4) grad_i W_ij,  R = 0.2, V_j = m_j / rho_j
///   dr_i     = -A h U_max dt grad C_i,  |dr_i| <= 0.1 dx
/// with U_max the largest fluid speed (so a stagnation point still relaxes) and A from the case.
/// Wall and dummy particles are in the sums, so shifting also pushes fluid off the wall.
/// At a free surface the kernel is truncated and grad C points into the fluid: shifting along
/// it would inflate the drop. A particle is at the surface if div r = -sum_j V_j x_ij . grad W_ij
/// < 0.75 D (Lind et al.: 1.5 in 2D); it and every fluid particle within the kernel support of
/// one lose the outward part of the shift (dr - (dr.n) n if dr.n > 0, n the outward unit normal
/// from the surface particles' grad C around), and a
/// particle with div r < 0.4 D (a splash, too few neighbours to know a direction) does not shift.
/// The fields are not re-interpolated to the new position: the shift is a small fraction of the
/// distance the fastest particle moves in a step (|dr| ~ A U_max dt x h |grad C|), as in Sun et
/// al.; the validation runs with the option on measure what that costs.
/// Sweep 1 (grad C, div r) walks the same pairs as the velocity-gradient sweep of the step before,
/// on the same positions: with the neighbour list it rides along in that sweep (riderFor) and the
/// shift walks the pairs only for sweep 2, and there only for particles near a surface.
/// Scratch arrays live here, allocated only when a case uses the option.
#include <Eigen/Core>
#include <algorithm>
#include <omp.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/parallel.hpp"
#include "engine/passes/pair_terms_sum.hpp"
#include "engine/passes/surface_normal.hpp"
#include "engine/particle_store.hpp"
#include "engine/reduction.hpp"

namespace sph {

template <int D>
class ParticleShifting {
 public:
  static constexpr double kTensileR = 0.2;          ///< R of the tensile term (Monaghan 2000)
  static constexpr double kSurfaceDivR = kFreeSurfaceDivR;  ///< div r / D below this: free surface
  static constexpr double kSplashDivR = 0.4;        ///< div r / D below this: no shift at all
  static constexpr double kMaxShiftOverDx = 0.1;    ///< cap on |dr| per step

  ParticleShifting(double coefficient, double spacing_m) : coefficient_(coefficient), dx_(spacing_m) {}

  /// Shifts the fluid particles of `s`. `neighbours` (a CellList or the step's NeighbourList)
  /// must be built on the current positions.
  template <class Neighbours, class Kernel>
  void apply(ParticleStore<D>& s, const Neighbours& cells, const Kernel& kernel, double dt_s) {
    const Eigen::Index n = s.nOwned();  // the particles shifted; the scratch arrays start at 0 too
    const bool summed = summed_;
    summed_ = false;
    const double wDx = kernel.W(dx_);
    const double uMax2 = reduceOver(s.owned(), LargestNorm2<D>{s.v()}).value;
    const double scale = coefficient_ * kernel.h * std::sqrt(uMax2) * dt_s;
    if (scale == 0.0) return;
    const bool parallel = n >= kMinParallelNeighbour;

    // Sweep 1: concentration gradient and div r of each fluid particle, unless a sweep over the
    // same pairs and positions has already summed them (riderFor). Over the neighbour list the
    // pair terms are computed in SIMD lanes, then added in pair order (pair_terms_sum.hpp), so the
    // sums are those of the visitor.
    if (!summed) {
      resize(s);
      const ConcentrationRider<Kernel> rider{this, &kernel, wDx};
#pragma omp parallel if (parallel)
      {
        const auto [begin, end] = sweepRange(cells, s, omp_get_thread_num(), omp_get_num_threads());
        for (Eigen::Index i = begin; i < end; ++i)
          rider.keep(i, sumPairTerms<D, SweepSums>(s, cells, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
            return rider.terms(s, j, x_ij, r);
          }));
      }
    }

    // Which particles are at a free surface or within the kernel support of one: only they need
    // the surface's direction (sweep 2). Marked from the surface particles, the fewer, so that
    // the bulk's particles need not scan their neighbours a second time. (The pair lists are
    // symmetric, so this is the set the gather would find.)
#pragma omp parallel for schedule(static) if (parallel)
    for (Eigen::Index i = 0; i < n; ++i) {
      if (divR_[i] >= kSurfaceDivR) continue;
      std::atomic_ref<std::uint8_t>(nearSurface_[i]).store(1, std::memory_order_relaxed);
      cells.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>&, double) {
        if (j < n) std::atomic_ref<std::uint8_t>(nearSurface_[j]).store(1, std::memory_order_relaxed);
      });
    }

    // Sweep 2: each particle's shift, tangential near a surface. Written to shift_ first: the
    // sweep reads its neighbours' positions, which must not move under it.
    const double* divR = divR_.data();
    std::array<const double*, D> gradC;
    for (int d = 0; d < D; ++d) gradC[d] = gradC_[d].data();
#pragma omp parallel for schedule(static) if (parallel)
    for (Eigen::Index i = 0; i < n; ++i) {
      std::array<double, D> dr{};
      if (divR_[i] >= kSplashDivR) {
        for (int d = 0; d < D; ++d) dr[d] = -scale * gradC_[d][i];
        if (nearSurface_[i]) {
          // The surface's inward direction here: the kernel-weighted grad C of the surface
          // particles around (itself included). Not i's own grad C alone: dr is parallel to it, so
          // projecting on it would leave nothing.
          // Over the list the terms come in SIMD lanes (pair_terms_sum.hpp). A pair that adds
          // nothing (j not at a surface, or beyond the support: W = 0) adds a zero, which leaves
          // the sum as the visitor's (which skips it): sums that start at +0 are never -0.0, and
          // x + 0 = x for every other x. (grad C is such a sum, so its W(0) multiple is too.)
          InwardSums init;
          if (divR_[i] < kSurfaceDivR)
            for (int d = 0; d < D; ++d) init.inward[d] = kernel.W(0.0) * gradC_[d][i];
          const auto [inward] = sumPairTerms<D, InwardSums>(
              s, cells, i,
              [&](Eigen::Index j, const std::array<double, D>&, double r) {
                const double W = kernel.W(r);
                const bool adds = divR[j] < kSurfaceDivR;  // walls: divR_ is +inf
                InwardTerms t;
                // Computed whatever j is (the arrays hold the walls too), then selected, the axes
                // unrolled: a product under the condition, or a loop, keeps the lanes from vectorising.
#pragma GCC unroll 3
                for (int d = 0; d < D; ++d) {
                  const double wg = W * gradC[d][j];
                  t.w[d] = adds ? wg : 0.0;
                }
                return t;
              },
              init);
          double in2 = 0.0;
          for (int d = 0; d < D; ++d) in2 += inward[d] * inward[d];
          if (in2 > 0.0) {
            double out = 0.0;  // dr . n |inward|, n = -inward / |inward| the outward normal
            for (int d = 0; d < D; ++d) out -= dr[d] * inward[d];
            if (out > 0.0)  // the outward part would inflate the surface; inward is harmless
              for (int d = 0; d < D; ++d) dr[d] += out * inward[d] / in2;
          }
        }
        double len2 = 0.0;
        for (int d = 0; d < D; ++d) len2 += dr[d] * dr[d];
        const double cap = kMaxShiftOverDx * dx_;
        if (len2 > cap * cap) {
          const double f = cap / std::sqrt(len2);
          for (int d = 0; d < D; ++d) dr[d] *= f;
        }
      }
      for (int d = 0; d < D; ++d) shift_[d][i] = dr[d];
    }
#pragma omp parallel for schedule(static) if (n >= kMinParallelStreaming)
    for (Eigen::Index i = 0; i < n; ++i)
      for (int d = 0; d < D; ++d) s.x()[d][i] += shift_[d][i];
  }

 private:
  /// One pair's terms of sweep 1: (1 + R (W/W(dx))^4) V_j dW/dr / r, and |x_ij|^2 V_j dW/dr / r.
  struct PairTerms {
    double tensileGrad, radialGrad;
  };
  /// Sweep 1's sums for one particle: grad C and -sum_j V_j x_ij . grad W_ij.
  struct SweepSums {
    std::array<double, D> g{};
    double divR = 0.0;
    void add(const PairTerms& t, const std::array<double, D>& x_ij) {
      for (int d = 0; d < D; ++d) g[d] += t.tensileGrad * x_ij[d];
      divR -= t.radialGrad;
    }
  };
  /// One pair's part of sweep 2's inward direction: W_ij grad C_j, or 0 where j adds nothing.
  struct InwardTerms {
    double w[D];
  };
  struct InwardSums {
    std::array<double, D> inward{};
    void add(const InwardTerms& t, const std::array<double, D>& /*x_ij*/) {
      for (int d = 0; d < D; ++d) inward[d] += t.w[d];
    }
  };

 public:
  /// Sweep 1's pair terms and sums, for another sweep over the same pairs to add beside its own
  /// (the velocity-gradient pass, velocity_gradient.hpp), so that the shift needs no sweep of its
  /// own: one walk over the pairs fewer a step. The sums come out bit for bit those of sweep 1.
  template <class Kernel>
  struct ConcentrationRider {
    using Sums = SweepSums;
    ParticleShifting* shifting;
    const Kernel* kernel;
    double wDx;  ///< W(dx)
    [[gnu::always_inline]] PairTerms terms(const ParticleStore<D>& s, Eigen::Index j, const std::array<double, D>& x_ij,
                                           double r) const {
      double xg = 0.0;
      for (int d = 0; d < D; ++d) xg += x_ij[d] * x_ij[d];
      const double gf = kernel->gradFactor(r) * (s.m()[j] / s.rhoPred()[j]);  // walls carry theirs in rhoPred only
      const double ratio = kernel->W(r) / wDx;
      const double ratio2 = ratio * ratio;
      return {(1.0 + kTensileR * ratio2 * ratio2) * gf, xg * gf};
    }
    void keep(Eigen::Index i, const SweepSums& sums) const {
      for (int d = 0; d < D; ++d) shifting->gradC_[d][i] = sums.g[d];
      shifting->divR_[i] = sums.divR / D;
      shifting->nearSurface_[static_cast<std::size_t>(i)] = 0;
    }
  };

  /// The rider for a sweep over every fluid particle of `s` on the positions and pairs the next
  /// apply() will see (the step's neighbour list): that apply then uses its sums instead of
  /// running sweep 1. The caller must run the sweep before the next apply(), and must call
  /// forgetSums() if the store changes in between.
  template <class Kernel>
  ConcentrationRider<Kernel> riderFor(const ParticleStore<D>& s, const Kernel& kernel) {
    resize(s);
    summed_ = true;
    return {this, &kernel, kernel.W(dx_)};
  }
  /// The next apply() runs sweep 1 itself (the store was replaced, e.g. by a restore).
  void forgetSums() { summed_ = false; }
  /// Bytes its scratch arrays hold (kept from step to step).
  std::size_t bytesAllocated() const {
    std::size_t bytes = static_cast<std::size_t>(divR_.size()) * sizeof(double) + nearSurface_.size();
    for (int d = 0; d < D; ++d) bytes += static_cast<std::size_t>(gradC_[d].size() + shift_[d].size()) * sizeof(double);
    return bytes;
  }

 private:
  /// The scratch arrays for the store's owned fluid particles, and grad C = 0, div r = +inf for
  /// the rest (halo, walls and dummies), so that sweep 2 reads a wall neighbour's entry as "not at
  /// a surface" without a branch. (A halo particle's entries would need an exchange between the
  /// sweeps: docs/mpi.md.)
  void resize(const ParticleStore<D>& s) {
    const Eigen::Index n = s.nOwned(), all = s.size();
    if (divR_.size() == all && nFluid_ == n) return;
    for (int d = 0; d < D; ++d) {
      gradC_[d].resize(all);
      gradC_[d].tail(all - n) = 0.0;
      shift_[d].resize(n);
    }
    divR_.resize(all);
    divR_.tail(all - n) = std::numeric_limits<double>::infinity();
    nearSurface_.resize(static_cast<std::size_t>(n));
    nFluid_ = n;
  }

  double coefficient_;  ///< A
  double dx_;           ///< initial spacing, m
  std::array<Eigen::ArrayXd, D> gradC_, shift_;
  Eigen::ArrayXd divR_;
  std::vector<std::uint8_t> nearSurface_;  ///< 1: at a free surface or within the support of one
  Eigen::Index nFluid_ = -1;               ///< the owned fluid count the arrays were sized for
  bool summed_ = false;                    ///< gradC_, divR_ hold a rider's sums for the next apply
};

}  // namespace sph
