#pragma once
/// @file wall_gradient.hpp
/// @brief The one-sided sums a wall particle's renormalised velocity gradient is made of, shared by
/// the wall-stress and wall-slip passes (Bonet & Lok 1999):
///   k = sum_f V_f (v_f - v_w) (x) grad_w W_wf,  L = sum_f V_f (x_f - x_w) (x) grad_w W_wf,
///   c = sum_f V_f grad_w W_wf,
/// over the fluid neighbours f of wall particle w; k L^-1 is exact for a linear velocity field.
#include <Eigen/Dense>

#include <array>
#include <span>

#include "engine/cell_list.hpp"
#include "engine/particle_store.hpp"
#include "engine/passes/velocity_gradient.hpp"

namespace sph {

template <int D>
struct WallGradientSums {
  Eigen::Matrix<double, D, D> k = Eigen::Matrix<double, D, D>::Zero(), L = Eigen::Matrix<double, D, D>::Zero();
  Eigen::Matrix<double, D, 1> c = Eigen::Matrix<double, D, 1>::Zero();
  bool trusted() const { return L.determinant() > kMinRenormalisationDet<D>; }
};

/// The sums for wall particle w, with v_w = wallVelocity[.][w]: the store's v (the wall's surface
/// velocity) or vPred (that plus a slip, where wall_slip.hpp set one).
template <int D, class Kernel>
WallGradientSums<D> wallGradientSums(const ParticleStore<D>& s, const CellList<D>& cells, const Kernel& kernel,
                                     Eigen::Index w, std::span<const Eigen::ArrayXd, D> wallVelocity) {
  std::array<double, D> vWall;
  for (int a = 0; a < D; ++a) vWall[a] = wallVelocity[a][w];
  WallGradientSums<D> out;
  cells.forEachFluidNeighbor(s, w, [&](Eigen::Index f, const std::array<double, D>& x_wf, double r) {
    const double g = kernel.gradFactor(r) * s.m()[f] / s.rhoPred()[f];
    for (int a = 0; a < D; ++a) {
      out.c(a) += x_wf[a] * g;
      for (int b = 0; b < D; ++b) {
        out.k(a, b) += (s.vPred()[a][f] - vWall[a]) * x_wf[b] * g;
        out.L(a, b) -= x_wf[a] * x_wf[b] * g;  // x_f - x_w = -x_wf
      }
    }
  });
  return out;
}

}  // namespace sph
