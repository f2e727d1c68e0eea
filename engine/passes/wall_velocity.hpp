#pragma once
/// @file wall_velocity.hpp
/// @brief WallVelocity: the velocity that wall and dummy particles present to the Laplacian
/// viscosity (Morris et al. 1997; Adami et al. 2012, eq. 22-23), no-slip or with a Navier slip
/// length lambda (boundary.slip_length).
///
/// The wall particles sit on the wall's surface, so they carry the fluid's velocity there,
/// U = v_wall + u_s (v_wall the wall's surface velocity, its particles' v; u_s the slip velocity,
/// zero on a no-slip wall). The dummies below carry the velocity extended antisymmetrically about U,
///   v~_b = sum_f v_f W_bf / sum_f W_bf  (fluid neighbours f),   v_b = 2 U - v~_b.
/// (Extending about U on the wall particles too, v_w = 2 U - v~_w, puts them at the image of their
/// neighbours' mean height, about one spacing below the surface: the no-slip wall then acts from
/// dx/2 inside the fluid; bench/results/surface_tension.md, "Contact-line slip".)
/// The slip: with a straight profile u(y) = u_s + G y above the wall (y the height above its
/// surface), a wall particle's v~_w sits at its neighbours' Shepard-weighted height delta_w, so
/// G = (v~_w - v_wall - u_s) / delta_w and the Navier condition u_s = lambda P G gives
///   u_s = lambda P (v~_w - v_wall) / (lambda + delta_w),   P = I - n n,
/// no-slip for lambda -> 0, free slip for lambda -> infinity. n is the wall's unit normal into the
/// fluid (wall_normal.hpp); each dummy extends about its nearest wall particle's U.
/// Continuity still sees the wall's own velocity (vPred is not changed). Fluid particles copy vPred.
/// Only the wall and dummy particles `visits` lists are computed (wall_activity.hpp): the others
/// hold vNoSlip = vPred from their last visit, with no fluid near, and vPred does not change there
/// (only wall_slip.hpp writes a boundary particle's vPred, and it runs with the stress form only,
/// never with this pass); an unvisited wall particle's u_s is likewise the zero of that visit.
/// Reads x, vPred; writes vNoSlip (all particles).
#include <Eigen/Core>

#include <array>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/parallel.hpp"
#include "engine/passes/wall_activity.hpp"
#include "engine/passes/wall_normal.hpp"
#include "engine/particle_store.hpp"

namespace sph {

template <int D>
class WallVelocity {
 public:
  /// slipLength_m = 0: a no-slip wall.
  explicit WallVelocity(double slipLength_m = 0.0) : lambda_(slipLength_m) {}

  template <class Kernel>
  void apply(ParticleStore<D>& s, const CellList<D>& cells, const WallActivity<D>& visits, const Kernel& kernel) {
    if (slip_.size() != static_cast<std::size_t>(s.nWall)) {
      slip_.assign(static_cast<std::size_t>(s.nWall), std::array<double, D>{});
      if (lambda_ > 0.0) normals_ = wallNormals(s);
    }
    const ParticleRange fluid = s.fluid();  // the halo too: its no-slip velocity is its exchanged vPred
    for (int d = 0; d < D; ++d) s.vNoSlip()[d].segment(fluid.begin, fluid.size()) = s.vPred()[d].segment(fluid.begin, fluid.size());
    // The walls first: the dummies read their slip.
    const auto walls = visits.walls();
    const auto nWalls = static_cast<Eigen::Index>(walls.size());
#pragma omp parallel for schedule(static) if (nWalls >= kMinParallelNeighbour)
    for (Eigen::Index k = 0; k < nWalls; ++k) {
      const auto w = static_cast<std::size_t>(walls[static_cast<std::size_t>(k)]);
      const Eigen::Index b = s.wallBegin() + static_cast<Eigen::Index>(w);
      if (lambda_ > 0.0) slip_[w] = slipVelocity(s, cells, kernel, b, normals_[w]);
      for (int d = 0; d < D; ++d) s.vNoSlip()[d][b] = s.vPred()[d][b] + slip_[w][d];
    }
    const auto boundary = visits.boundary();
    const auto nVisits = static_cast<Eigen::Index>(boundary.size());
#pragma omp parallel for schedule(static) if (nVisits - nWalls >= kMinParallelNeighbour)
    for (Eigen::Index k = nWalls; k < nVisits; ++k) {
      const auto offset = boundary[static_cast<std::size_t>(k)];
      const Eigen::Index b = s.wallBegin() + offset;
      const auto& slip = slip_[static_cast<std::size_t>(s.nearestWall[static_cast<std::size_t>(offset - s.nWall)])];
      std::array<double, D> sumVW{};
      double sumW = 0.0;
      cells.forEachFluidNeighbor(s, b, [&](Eigen::Index f, const std::array<double, D>&, double r) {
        const double W = kernel.W(r);
        for (int d = 0; d < D; ++d) sumVW[d] += s.vPred()[d][f] * W;
        sumW += W;
      });
      for (int d = 0; d < D; ++d)
        s.vNoSlip()[d][b] = sumW > 0.0 ? 2.0 * (s.vPred()[d][b] + slip[d]) - sumVW[d] / sumW : s.vPred()[d][b];
    }
  }

 private:
  /// u_s of wall particle b: zero with no fluid above it.
  template <class Kernel>
  std::array<double, D> slipVelocity(const ParticleStore<D>& s, const CellList<D>& cells, const Kernel& kernel,
                                     Eigen::Index b, const Eigen::Matrix<double, D, 1>& n) const {
    std::array<double, D> sumVW{};
    double sumW = 0.0, sumHeightW = 0.0;
    cells.forEachFluidNeighbor(s, b, [&](Eigen::Index f, const std::array<double, D>&, double r) {
      const double W = kernel.W(r);
      double height = 0.0;
      for (int d = 0; d < D; ++d) {
        sumVW[d] += s.vPred()[d][f] * W;
        height += n(d) * (s.x()[d][f] - s.x()[d][b]);
      }
      sumW += W;
      sumHeightW += height * W;
    });
    std::array<double, D> slip{};
    if (sumW <= 0.0 || sumHeightW <= 0.0) return slip;
    const double delta = sumHeightW / sumW;
    std::array<double, D> rel;
    double normal = 0.0;
    for (int d = 0; d < D; ++d) {
      rel[d] = sumVW[d] / sumW - s.vPred()[d][b];
      normal += rel[d] * n(d);
    }
    for (int d = 0; d < D; ++d) slip[d] = lambda_ * (rel[d] - normal * n(d)) / (lambda_ + delta);
    return slip;
  }

  double lambda_;  ///< slip length (m)
  std::vector<Eigen::Matrix<double, D, 1>> normals_;
  std::vector<std::array<double, D>> slip_;  ///< u_s of each wall particle, in wall order
};

}  // namespace sph
