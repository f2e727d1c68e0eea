#pragma once
/// @file hydro.hpp
/// @brief hydroPass: continuity, momentum and (optionally) energy in one neighbour sweep.
///   drho_i/dt = sum_j m_j v_ij . grad_i W_ij                       (seed eq. 4)
///   dv_i/dt   = sum_j F_ij + g                                      (seed eq. 5)
///   de_i/dt   = -1/2 sum_j v_ij . F_ij                              (seed eq. 6)
/// where a fluid-wall pair counts whole (not 1/2): the wall keeps no energy, so the fluid particle
/// takes all of the pair's dissipated work and the energy budget closes (tests/validation).
/// with the pair term F_ij of pair_force.hpp. The three sums share every pair's geometry and
/// kernel gradient; finding the pairs (the cell scan) costs more than any one sum, so one sweep
/// instead of three is the cheap way (measured: bench/results/skip.md). Walls and dummies take
/// part with their own (zero) velocity in continuity. Gravity, energy, stress and the viscosity
/// policies are compile-time: a term a scene does not use is not in its loop.
/// Optionally a density diffusion term in continuity (kernels/density_diffusion.hpp).
/// Optionally the artificial stress in momentum (passes/artificial_stress.hpp; with the stress form).
/// Reads x, vPred, rhoPred, p, m, tau (and R); writes drhodt, dvdt, dedt (fluid range).
#include <omp.h>

#include <type_traits>

#include "engine/cell_list.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/passes/pair_force.hpp"
#include "engine/passes/pair_terms_sum.hpp"
#include "engine/settings.hpp"
#include "kernels/density_diffusion.hpp"

namespace sph {

/// The compile-time terms of hydroPass. Continuity and momentum are always on in a simulation;
/// switching them off exists so that a benchmark can time the sweep with one term alone.
template <bool kStressTerm, bool kGravityTerm, bool kEnergyTerm, bool kContinuityTerm = true,
          bool kMomentumTerm = true>
struct HydroTerms {
  static constexpr bool stress = kStressTerm;    ///< tau in the pair term
  static constexpr bool gravity = kGravityTerm;  ///< + g
  static constexpr bool energy = kEnergyTerm;    ///< de/dt
  static constexpr bool continuity = kContinuityTerm;  ///< drho/dt
  static constexpr bool momentum = kMomentumTerm;      ///< dv/dt
};

/// One pair's contributions to particle i's sums, each as it is added, so that the sums come out
/// bit for bit the same whichever loop adds them (the visitor's, or the SIMD blocks').
template <int D>
struct HydroPairTerms {
  std::array<double, D> force{};  ///< F_ij (momentum)
  double continuity = 0.0;        ///< m_j v_ij . x_ij gradFactor
  double diffusion = 0.0;         ///< the density diffusion term
  double work = 0.0;              ///< share v_ij . F_ij (energy), one term a pair: the running sum then
                                  ///< takes one add a pair, not D dependent ones
};

template <int D, class Terms, class Kernel, class Viscosity, class Laplacian, class Diffusion,
          class Artificial = NoArtificialStress>
inline HydroPairTerms<D> hydroPairTerms(const ParticleStore<D>& s, const PairSide<D>& si, Eigen::Index i,
                                        Eigen::Index j, const std::array<double, D>& x_ij, double r,
                                        const Kernel& kernel, const Viscosity& visc, const Laplacian& laplacian,
                                        const Vec3& gravity_ms2, const Diffusion& diffusion,
                                        const Artificial& artificial = {}) {
  HydroPairTerms<D> t;
  const double gf = kernel.gradFactor(r);
  if constexpr (Terms::momentum || Terms::energy) {
    std::array<double, D> v_ij;
    const std::array<double, D> F = pairForce<D, Terms::stress, Viscosity, Laplacian, Artificial::enabled>(
        s, si, i, j, x_ij, gf, visc, v_ij, laplacian, Artificial::enabled ? artificial(r) : 0.0);
    for (int d = 0; d < D; ++d) t.force[d] = F[d];  // per element: the vectoriser takes no aggregate copies
    if constexpr (Terms::continuity) {
      double vx = 0.0;
      for (int d = 0; d < D; ++d) vx += v_ij[d] * x_ij[d];
      t.continuity = s.m()[j] * vx * gf;
    }
    if constexpr (Terms::energy) {
      // A fluid pair's dissipated work is split between its two particles (the -1/2 below); a
      // wall particle keeps no energy, so a fluid-wall pair's goes to the fluid particle whole.
      const double share = s.fluid().contains(j) ? 1.0 : 2.0;
      double vF = 0.0;
      for (int d = 0; d < D; ++d) vF += v_ij[d] * t.force[d];
      t.work = share * vF;
    }
  } else {
    double vx = 0.0;
    for (int d = 0; d < D; ++d) vx += (si.v[d] - s.vPred()[d][j]) * x_ij[d];
    t.continuity = s.m()[j] * vx * gf;
  }
  if constexpr (Terms::continuity && Diffusion::enabled) {
    if (s.fluid().contains(j)) {  // fluid-fluid pairs only
      double gx = 0.0;
      for (int d = 0; d < D; ++d) gx += gravity_ms2[d] * x_ij[d];
      t.diffusion = diffusion.pairRate(s.rhoPred()[j] - si.rho, gx, r * r, gf) * s.m()[j] / s.rhoPred()[j];
    }
  }
  return t;
}

/// Particle i's running sums over its pairs, in the pairs' order.
template <int D, class Terms, class Diffusion>
struct HydroSums {
  std::array<double, D> acc{};
  double drho = 0.0, work = 0.0;

  void add(const HydroPairTerms<D>& t, const std::array<double, D>& /*x_ij*/) {
    if constexpr (Terms::momentum)
      for (int d = 0; d < D; ++d) acc[d] += t.force[d];
    if constexpr (Terms::continuity) drho += t.continuity;
    if constexpr (Terms::energy) work += t.work;
    if constexpr (Terms::continuity && Diffusion::enabled) drho += t.diffusion;
  }
};

/// The sweep's work for one fluid particle i (its neighbours' sums; writes row i only, so the
/// particles can be shared among threads in any way without atomics).
/// Over a NeighbourList the pair terms are computed in SIMD lanes, then added in pair order
/// (pair_terms_sum.hpp), so the result is the visitor's.
template <int D, class Terms, class Neighbours, class Kernel, class Viscosity, class Laplacian,
          class Diffusion = kernels::NoDensityDiffusion, class Artificial = NoArtificialStress>
inline void hydroParticle(ParticleStore<D>& s, const Neighbours& neighbours, const Kernel& kernel,
                          const Viscosity& visc, const Laplacian& laplacian,
                          const Vec3& gravity_ms2, Eigen::Index i, const Diffusion& diffusion = {},
                          const Artificial& artificial = {}) {
  const PairSide<D> si = loadSide(s, i);
  auto sums = sumPairTerms<D, HydroSums<D, Terms, Diffusion>>(
      s, neighbours, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
        return hydroPairTerms<D, Terms>(s, si, i, j, x_ij, r, kernel, visc, laplacian, gravity_ms2, diffusion,
                                        artificial);
      });
  if constexpr (Terms::momentum) {
    for (int d = 0; d < D; ++d) {
      if constexpr (Terms::gravity) sums.acc[d] += gravity_ms2[d];
      s.dvdt()[d][i] = sums.acc[d];
    }
  }
  if constexpr (Terms::continuity) s.drhodt()[i] = sums.drho;
  if constexpr (Terms::energy) s.dedt()[i] = -0.5 * sums.work;
}

/// `neighbours`: the step's NeighbourList (neighbour_list.hpp) or the CellList itself.
template <int D, class Terms, class Neighbours, class Kernel, class Viscosity, class Laplacian,
          class Diffusion = kernels::NoDensityDiffusion, class Artificial = NoArtificialStress>
void hydroPass(ParticleStore<D>& s, const Neighbours& neighbours, const Kernel& kernel,
               const Viscosity& visc, const Laplacian& laplacian, const Vec3& gravity_ms2,
               const Diffusion& diffusion = {}, const Artificial& artificial = {}) {
  // One contiguous block of particles per thread (its writes in its own cache lines), split by
  // pair count (NeighbourList::threadRange); a dynamic schedule was no faster
  // (bench/results/performance.md, "Measurements behind engine/passes").
#pragma omp parallel
  {
    const auto [begin, end] = sweepRange(neighbours, s, omp_get_thread_num(), omp_get_num_threads());
    for (Eigen::Index i = begin; i < end; ++i)
      hydroParticle<D, Terms>(s, neighbours, kernel, visc, laplacian, gravity_ms2, i, diffusion, artificial);
  }
}

}  // namespace sph
