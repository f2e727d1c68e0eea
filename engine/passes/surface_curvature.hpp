#pragma once
/// @file surface_curvature.hpp
/// @brief surfaceCurvaturePass: the curvature kappa = div n of the free surface at its particles
/// (surface_flag), from the smoothed unit normals of surface_normal_smoothing.hpp
/// (physics.surface_tension > 0).
///
///   kappa_i = tr(J_i) - n_i . J_i n_i,  J_i = G_i M_i^-1 (J_ab = dn_a/dx_b),
///   G_i = sum_j V_j (n_j - n_i) (x) grad_i W_ij,  M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij:
/// the renormalised gradient of n (Bonet & Lok 1999, exact for a linear n), and of it the surface
/// divergence (I - n n) : J. For a unit normal field n . dn/dn = 0, so the term taken off is the
/// error only: along the normal the layer is two rows thin and M small, and M^-1 amplifies the
/// tilt of the second row's normals (measured on cases/laplace_disc.toml at R/20, h = 1.3 dx: the
/// surface particles' mean kappa R 1.19 with tr(J) alone, 1.16 with it taken off). The sums run over
/// the fluid neighbours j with a reliable normal (n_j != 0; as Morris 2000, section 3.2, with the
/// threshold of surface_normal_smoothing.hpp). Why M over the same j: a particle at the surface
/// sees about half a kernel of them, and the plain sum (M = I) would give about half the
/// curvature; Adami, Hu & Adams 2010 (eq. 20) correct that with the scalar tr(M) / D, the matrix
/// also corrects the layer's anisotropy. Where M is nearly singular (a particle with few reliable
/// neighbours) the scalar correction D tr(G) / tr(M) is used.
/// kappa > 0 on a convex surface (a disc of radius R: 1/R). Only the surface particles get one
/// (0 elsewhere): the layer below takes theirs (surface_tension.hpp).
/// The depth correction: div n at a particle a depth d below the surface is the curvature of the
/// parallel surface through it, whose radii are the surface's less d (a disc: 1/(R - d) for
/// 1/R), and the flagged particles sit half a spacing to a row and a half down. Each principal
/// curvature k of the surface is k' / (1 + k' d) of the particle's k'; with only their sum known
/// (the two taken equal in 3D) the surface's is kappa / (1 + kappa d / (D - 1)), d from the
/// particle's Shepard sum (surface_depth.hpp; wall and dummy particles count as filled, as for
/// the surface flag). Where 1 + kappa d / (D - 1) would fall below 1/2 (a concave corner whose
/// radius is not above 2 d: under-resolved) the particle keeps its own kappa.
/// Reads x, m, rhoPred, surface_normal, surface_flag; writes curvature (fluid range).
#include <Eigen/Dense>

#include <array>
#include <cmath>

#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"
#include "engine/passes/surface_depth.hpp"
#include "engine/passes/velocity_gradient.hpp"

namespace sph {

/// A drop radius under this many spacings: `sph` warns that its curvature is not resolved (issue 19).
inline constexpr double kMinResolvedRadius_dx = 5.0;

/// `neighbours`: as surfaceNormalPass's.
template <int D, class Neighbours, class Kernel>
void surfaceCurvaturePass(ParticleStore<D>& s, const Neighbours& neighbours, const Kernel& kernel,
                          const SurfaceDepth& depth) {
  using Mat = Eigen::Matrix<double, D, D>;
  const Eigen::Index n = s.nOwned(), nFluid = s.nFluid;  // updated; fluid neighbours
  const auto normal = s.template column<Field::SurfaceNormal>();
  const auto& flag = s.template column<Field::SurfaceFlag>();
  auto& kappa = s.template column<Field::Curvature>();
  const auto reliable = [&](Eigen::Index j) {
    double n2 = 0.0;
    for (int d = 0; d < D; ++d) n2 += normal[d][j] * normal[d][j];
    return n2 > 0.0;
  };
#pragma omp parallel for schedule(static) if (n >= kMinParallelNeighbour)
  for (Eigen::Index i = 0; i < n; ++i) {
    kappa[i] = 0.0;
    if (!(flag[i] > 0.0 && reliable(i))) continue;
    std::array<double, D> ni;
    for (int d = 0; d < D; ++d) ni[d] = normal[d][i];
    Mat G = Mat::Zero(), M = Mat::Zero();
    double colour = s.m()[i] / s.rhoPred()[i] * kernel.W(0.0);
    neighbours.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
      colour += s.m()[j] / s.rhoPred()[j] * kernel.W(r);
      if (j >= nFluid || !reliable(j)) return;
      const double f = kernel.gradFactor(r) * s.m()[j] / s.rhoPred()[j];
      for (int a = 0; a < D; ++a) {
        const double dn = normal[a][j] - ni[a];
        for (int b = 0; b < D; ++b) {
          G(a, b) += dn * x_ij[b] * f;
          M(a, b) -= x_ij[a] * x_ij[b] * f;
        }
      }
    });
    double own = 0.0;
    if (M.determinant() > kMinRenormalisationDet<D>) {
      Eigen::Matrix<double, D, 1> nv;
      for (int d = 0; d < D; ++d) nv(d) = ni[d];
      const Mat J = G * M.inverse();  // J_ab = dn_a/dx_b
      own = J.trace() - nv.dot(J * nv);
    } else if (M.trace() > 0.0) {
      own = D * G.trace() / M.trace();
    }
    const double shrink = 1.0 + own * depth.depth_m(colour) / (D - 1);
    kappa[i] = shrink > 0.5 ? own / shrink : own;
  }
}

}  // namespace sph
