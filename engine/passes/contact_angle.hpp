#pragma once
/// @file contact_angle.hpp
/// @brief ContactAngle: a static contact angle theta at the walls (boundary.contact_angle, degrees,
/// measured through the fluid; with physics.surface_tension > 0), imposed on the smoothed unit surface
/// normal near the wall, between surface_normal_smoothing.hpp and surface_curvature.hpp. Young's
/// condition on the normal at the contact line (Breinlinger, Polfer, Hashibon & Kraft 2013,
/// J. Comput. Phys. 243, the wall's boundary condition on n), blended over a band above the wall:
///   n_Y = n_w cos theta + t_w sin theta,
///   n_i <- N(w_i n_Y + (1 - w_i) n_i),   w_i = 1 - d_i / 2h clamped to [0, 1],   N(a) = a / |a|,
/// n_w the wall's unit normal into the fluid at the particle's nearest wall particle w (wall_normal.hpp),
/// d_i = (x_i - x_w) . n_w its height above the wall's surface, t_w = N(n_i - (n_i . n_w) n_w) the
/// direction along the wall away from the fluid (the particle's own normal projected onto the wall).
/// The curvature is then taken of the corrected normals: where the drop meets the wall at a smaller
/// angle than theta the normal turns faster near the wall, the curvature there is higher and the
/// force pulls the contact line in; at a larger angle the normal turns back, the curvature falls
/// (below zero) and the liquid is drawn into the corner; at theta the corrected normals are the drop's own.
/// Why the band 2h: the surface normal counts the wall as filled (surface_normal.hpp), so every
/// particle whose support reaches the wall has a normal tilted by it (at a 90 degree contact line
/// the first row's points half-way to the wall normal); beyond 2h the wall is out of reach and the
/// particle's own normal is the surface's. Why linear in d: a particle moving off the wall does not
/// jump. Only particles with a reliable normal (n != 0, surface_normal_smoothing.hpp) and a wall
/// particle within the support are corrected, and not where n_i is along n_w (no direction along
/// the wall to turn to).
/// Reads x, surface_normal; writes surface_normal and contact_line (w_i, 0 where not corrected; fluid range).
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"
#include "engine/passes/wall_normal.hpp"

namespace sph {

template <int D>
class ContactAngle {
 public:
  explicit ContactAngle(double theta_deg)
      : cos_(std::cos(theta_deg * M_PI / 180.0)), sin_(std::sin(theta_deg * M_PI / 180.0)) {}

  template <class Kernel>
  void apply(ParticleStore<D>& s, const CellList<D>& cells, const Kernel& kernel) {
    using Vec = Eigen::Matrix<double, D, 1>;
    if (normals_.size() != static_cast<std::size_t>(s.nWall)) normals_ = wallNormals(s);
    const Eigen::Index n = s.nOwned();
    const Eigen::Index wallEnd = s.wallBegin() + s.nWall;
    auto normal = s.template column<Field::SurfaceNormal>();
    auto& weight = s.template column<Field::ContactLine>();
    const double band_m = 2.0 * kernel.h;
#pragma omp parallel for schedule(static) if (n >= kMinParallelNeighbour)
    for (Eigen::Index i = 0; i < n; ++i) {
      weight[i] = 0.0;
      Vec ni;
      for (int d = 0; d < D; ++d) ni(d) = normal[d][i];
      if (!(ni.squaredNorm() > 0.0)) continue;
      Eigen::Index nearest = -1;
      double nearestR = std::numeric_limits<double>::infinity();
      Vec x_iw = Vec::Zero();
      cells.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
        if (j < s.wallBegin() || j >= wallEnd || !(r < nearestR)) return;
        nearest = j;
        nearestR = r;
        for (int d = 0; d < D; ++d) x_iw(d) = x_ij[d];
      });
      if (nearest < 0) continue;
      const Vec& nw = normals_[static_cast<std::size_t>(nearest - s.wallBegin())];
      const double w = std::clamp(1.0 - nw.dot(x_iw) / band_m, 0.0, 1.0);
      const Vec along = ni - ni.dot(nw) * nw;
      // Along n_w to round-off: no side of the wall to turn to.
      if (!(w > 0.0) || !(along.norm() > 1e-6)) continue;
      const Vec young = cos_ * nw + sin_ * along.normalized();
      const Vec blended = w * young + (1.0 - w) * ni;
      const double len = blended.norm();
      if (!(len > 0.0)) continue;
      for (int d = 0; d < D; ++d) normal[d][i] = blended(d) / len;
      weight[i] = w;
    }
  }

 private:
  double cos_, sin_;
  std::vector<Eigen::Matrix<double, D, 1>> normals_;  ///< per wall particle (wall_normal.hpp)
};

}  // namespace sph
