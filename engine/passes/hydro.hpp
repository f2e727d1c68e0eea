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
/// Reads x, vPred, rhoPred, p, m, tau; writes drhodt, dvdt, dedt (fluid range).
#include "engine/cell_list.hpp"
#include "engine/passes/pair_force.hpp"
#include "engine/settings.hpp"

namespace sph {

/// The compile-time terms of hydroPass.
template <bool kStressTerm, bool kGravityTerm, bool kEnergyTerm>
struct HydroTerms {
  static constexpr bool stress = kStressTerm;    ///< tau in the pair term
  static constexpr bool gravity = kGravityTerm;  ///< + g
  static constexpr bool energy = kEnergyTerm;    ///< de/dt
};

template <int D, class Terms, class Kernel, class Viscosity, class Laplacian>
void hydroPass(ParticleStore<D>& s, const CellList<D>& cells, const Kernel& kernel,
               const Viscosity& visc, const Laplacian& laplacian, const Vec3& gravity_ms2) {
  const Eigen::Index n = s.nFluid;
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < n; ++i) {
    const PairSide<D> si = loadSide(s, i);
    std::array<double, D> acc{};
    double drho = 0.0, work = 0.0;
    cells.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
      const double gf = kernel.gradFactor(r);
      std::array<double, D> v_ij;
      const auto F = pairForce<D, Terms::stress>(s, si, i, j, x_ij, gf, visc, v_ij, laplacian);
      double vx = 0.0;
      for (int d = 0; d < D; ++d) {
        acc[d] += F[d];
        vx += v_ij[d] * x_ij[d];
      }
      drho += s.m[j] * vx * gf;
      if constexpr (Terms::energy)
        for (int d = 0; d < D; ++d) work += v_ij[d] * F[d];
    });
    for (int d = 0; d < D; ++d) {
      if constexpr (Terms::gravity) acc[d] += gravity_ms2[d];
      s.dvdt[d][i] = acc[d];
    }
    s.drhodt[i] = drho;
    if constexpr (Terms::energy) s.dedt[i] = -0.5 * work;
  }
}

}  // namespace sph
