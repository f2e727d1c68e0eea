#pragma once
/// @file wall_slip.hpp
/// @brief WallSlip: a Navier slip length lambda at the rigid walls (boundary.slip_length; 0, the
/// paper's no-slip wall, leaves the pass out).
///
/// Why: a contact line moving over a no-slip wall has no mesh-independent solution (the viscous
/// stress at it diverges; Huh & Scriven 1971). A discretisation slips by an amount set by its own
/// spacing, so the spreading it computes keeps changing as the spacing falls. A physical slip
/// length, u_t = lambda du_t/dn at the wall, removes the singularity once dx << lambda. (On the
/// paper's drop, lambda = D/50 settles the width at T = 6 but not all of its drift with dx at
/// T = 3-4: bench/results/accuracy_notes.md.)
///
/// How: each wall particle w takes the fluid's slip velocity u_s (tangential) as its velocity, for
/// every pass that reads wall velocities (the fluid's velocity gradient, the wall's own stress,
/// continuity); its dummies take the same. The wall's renormalised one-sided gradient with wall
/// velocity v_w + u_s (wall_stress.hpp) is
///   G(u_s) = [k - u_s (x) c] L^-1,  k = sum_f V_f (v_f - v_w) (x) grad_w W,  c = sum_f V_f grad_w W,
/// so its normal derivative is G n = A - b u_s with A = k L^-1 n and b = c . L^-1 n, and the
/// Navier condition u_s = lambda P (A - b u_s), P = I - n n, gives
///   u_s = lambda P A / (1 + lambda b),
/// which is no-slip for lambda -> 0 and zero wall shear (free slip) for lambda -> infinity. The wall
/// shear that wallStressPass then finds is eta u_s / lambda. n is the wall's unit normal into the
/// fluid (wall_normal.hpp). Where the fluid is too sparse to trust the gradient (det L below a
/// tenth of a half-space's, as in wall_stress.hpp) u_s = 0.
/// Only the wall particles `visits` lists are computed (wall_activity.hpp), and their dummies.
/// Reads x, vPred, m, rhoPred (fluid), v (walls: their surface velocity); writes vPred (wall, dummy).
#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/parallel.hpp"
#include "engine/passes/nearest_wall.hpp"
#include "engine/passes/wall_activity.hpp"
#include "engine/passes/wall_gradient.hpp"
#include "engine/passes/wall_normal.hpp"
#include "engine/particle_store.hpp"

namespace sph {

template <int D>
class WallSlip {
 public:
  explicit WallSlip(double slipLength_m) : lambda_(slipLength_m) {}

  template <class Kernel>
  void apply(ParticleStore<D>& s, const CellList<D>& cells, const WallActivity<D>& visits, const Kernel& kernel) {
    using Vec = Eigen::Matrix<double, D, 1>;
    if (normals_.size() != static_cast<std::size_t>(s.nWall)) normals_ = wallNormals(s);
    const auto walls = visits.walls();
    const auto nVisits = static_cast<Eigen::Index>(walls.size());
#pragma omp parallel for schedule(static) if (nVisits >= kMinParallelNeighbour)
    for (Eigen::Index k = 0; k < nVisits; ++k) {
      const Eigen::Index w = s.wallBegin() + walls[static_cast<std::size_t>(k)];
      const WallGradientSums<D> sums = wallGradientSums<D>(s, cells, kernel, w, s.v());
      Vec slip = Vec::Zero();
      const Vec& n = normals_[static_cast<std::size_t>(w - s.wallBegin())];
      if (sums.trusted()) {
        const Vec LinvN = sums.L.inverse() * n;
        const Vec A = sums.k * LinvN;
        const double b = sums.c.dot(LinvN);
        const Vec tangential = A - n * n.dot(A);
        const double denominator = 1.0 + lambda_ * b;
        if (denominator > 0.0) slip = lambda_ * tangential / denominator;
      }
      for (int a = 0; a < D; ++a) s.vPred()[a][w] = s.v()[a][w] + slip(a);
    }
    copyFromNearestWall(s, visits, [&](Eigen::Index d, Eigen::Index w) {
      for (int a = 0; a < D; ++a) s.vPred()[a][d] = s.v()[a][d] + (s.vPred()[a][w] - s.v()[a][w]);
    });
  }

  double slipLength() const { return lambda_; }

 private:
  double lambda_;  ///< slip length (m)
  std::vector<Eigen::Matrix<double, D, 1>> normals_;
};

}  // namespace sph
