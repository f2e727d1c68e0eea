#pragma once
/// @file hydro.hpp
/// @brief hydroPass: continuity, momentum and (optionally) energy in one neighbour sweep.
///   drho_i/dt = sum_j m_j v_ij . grad_i W_ij                       (seed eq. 4)
///   dv_i/dt   = sum_j F_ij + g                                      (seed eq. 5)
///   de_i/dt   = -1/2 sum_j v_ij . F_ij                              (seed eq. 6)
/// with the pair term F_ij of pair_force.hpp. The three sums share every pair's geometry and
/// kernel gradient; finding the pairs (the cell scan) costs more than any one sum, so one sweep
/// instead of three is the cheap way (measured: bench/results/skip.md). Walls and dummies take
/// part with their own (zero) velocity in continuity. Gravity, energy, stress and the viscosity
/// policies are compile-time: a term a scene does not use is not in its loop.
/// Optionally a density diffusion term in continuity (kernels/density_diffusion.hpp).
/// Reads x, vPred, rhoPred, p, m, tau; writes drhodt, dvdt, dedt (fluid range).
#include "engine/cell_list.hpp"
#include "engine/passes/pair_force.hpp"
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

/// The sweep's work for one fluid particle i (its neighbours' sums; writes row i only, so the
/// particles can be shared among threads in any way without atomics).
template <int D, class Terms, class Neighbours, class Kernel, class Viscosity, class Laplacian,
          class Diffusion = kernels::NoDensityDiffusion>
inline void hydroParticle(ParticleStore<D>& s, const Neighbours& neighbours, const Kernel& kernel,
                          const Viscosity& visc, const Laplacian& laplacian,
                          const Vec3& gravity_ms2, Eigen::Index i, const Diffusion& diffusion = {}) {
  const PairSide<D> si = loadSide(s, i);
  std::array<double, D> acc{};
  double drho = 0.0, work = 0.0;
  neighbours.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
    const double gf = kernel.gradFactor(r);
    if constexpr (Terms::momentum || Terms::energy) {
      std::array<double, D> v_ij;
      const auto F = pairForce<D, Terms::stress>(s, si, i, j, x_ij, gf, visc, v_ij, laplacian);
      for (int d = 0; d < D; ++d) acc[d] += F[d];
      if constexpr (Terms::continuity) {
        double vx = 0.0;
        for (int d = 0; d < D; ++d) vx += v_ij[d] * x_ij[d];
        drho += s.m[j] * vx * gf;
      }
      if constexpr (Terms::energy)
        for (int d = 0; d < D; ++d) work += v_ij[d] * F[d];
    } else {
      double vx = 0.0;
      for (int d = 0; d < D; ++d) vx += (si.v[d] - s.vPred[d][j]) * x_ij[d];
      drho += s.m[j] * vx * gf;
    }
    if constexpr (Terms::continuity && Diffusion::enabled) {
      if (j < s.nFluid) {  // fluid-fluid pairs only
        double gx = 0.0;
        for (int d = 0; d < D; ++d) gx += gravity_ms2[d] * x_ij[d];
        drho += diffusion.pairRate(s.rhoPred[j] - si.rho, gx, r * r, gf) * s.m[j] / s.rhoPred[j];
      }
    }
  });
  if constexpr (Terms::momentum) {
    for (int d = 0; d < D; ++d) {
      if constexpr (Terms::gravity) acc[d] += gravity_ms2[d];
      s.dvdt[d][i] = acc[d];
    }
  }
  if constexpr (Terms::continuity) s.drhodt[i] = drho;
  if constexpr (Terms::energy) s.dedt[i] = -0.5 * work;
}

/// `neighbours`: the step's NeighbourList (neighbour_list.hpp) or the CellList itself.
template <int D, class Terms, class Neighbours, class Kernel, class Viscosity, class Laplacian,
          class Diffusion = kernels::NoDensityDiffusion>
void hydroPass(ParticleStore<D>& s, const Neighbours& neighbours, const Kernel& kernel,
               const Viscosity& visc, const Laplacian& laplacian, const Vec3& gravity_ms2,
               const Diffusion& diffusion = {}) {
  const Eigen::Index n = s.nFluid;
  // Static: neighbour counts are nearly uniform, and contiguous chunks keep each thread's
  // writes in its own cache lines. Dynamic(64) measured within 5% (bench/results/performance.md;
  // slightly ahead on the oversubscribed shared machine, where it works around a descheduled thread).
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < n; ++i)
    hydroParticle<D, Terms>(s, neighbours, kernel, visc, laplacian, gravity_ms2, i, diffusion);
}

}  // namespace sph
