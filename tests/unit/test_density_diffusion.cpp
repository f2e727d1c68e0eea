// The delta-SPH density diffusion term (kernels/density_diffusion.hpp) in the hydro pass, with
// the fluid at rest so continuity's own term is zero and drho/dt is the diffusion alone:
//  - it moves density from a denser particle to its neighbours and leaves a uniform density alone;
//  - its pair terms are antisymmetric, so sum_i V_i drho_i/dt = 0: it only redistributes density;
//  - repeated, it smooths a perturbation away (the maximum deviation decays);
//  - under gravity it leaves the (linear) hydrostatic density profile alone, where plain
//    Molteni-Colagrossi diffusion (no hydrostatic correction) would not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/cell_list.hpp"
#include "engine/passes/hydro.hpp"
#include "engine/scene_builder.hpp"
#include "kernels/artificial_viscosity.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/density_diffusion.hpp"

using namespace sph;

namespace {

constexpr double kDx = 1e-3, kRho0 = 1000.0, kC0 = 20.0, kDelta = 0.1;

struct Block {
  ParticleStore<2> s;
  kernels::CubicSpline<2> kernel{1.3 * kDx};
  CellList<2> cells{{-0.01, -0.01}, {0.04, 0.04}, 2.6 * kDx};
  kernels::DeltaSphDensityDiffusion diffusion{kDelta, 1.3 * kDx, kC0, kRho0};

  Block() {
    Settings st;
    st.numerics.spacing_m = kDx;
    FluidBlock b;
    b.min = {0.0, 0.0, 0.0};
    b.max = {24 * kDx, 24 * kDx, 0.0};
    st.fluids.push_back(b);
    s = buildScene<2>(st);
    for (Eigen::Index i = 0; i < s.nFluid; ++i) s.rho()[i] = s.rhoPred()[i] = kRho0;
    cells.build(s);
  }
  /// drho/dt of the diffusion alone (v = 0), with gravity g.
  template <class Diffusion>
  void rates(const Diffusion& diff, const Vec3& g = {0, 0, 0}) {
    hydroPass<2, HydroTerms<false, false, false>>(s, cells, kernel, kernels::NoArtificialViscosity{},
                                                  kernels::NoLaplacianViscosity{}, g, diff);
  }
  Eigen::Index centre() const {
    Eigen::Index best = 0;
    double d2best = 1e9;
    for (Eigen::Index i = 0; i < s.nFluid; ++i) {
      const double d2 = std::pow(s.x()[0][i] - 12 * kDx, 2) + std::pow(s.x()[1][i] - 12 * kDx, 2);
      if (d2 < d2best) { d2best = d2; best = i; }
    }
    return best;
  }
};

}  // namespace

TEST(DensityDiffusion, UniformDensityIsLeftAlone) {
  Block b;
  b.rates(b.diffusion);
  for (Eigen::Index i = 0; i < b.s.nFluid; ++i) EXPECT_EQ(b.s.drhodt()[i], 0.0) << i;  // psi_ij = 0 exactly
}

TEST(DensityDiffusion, MovesDensityFromABumpAndConservesIt) {
  Block b;
  const Eigen::Index c = b.centre();
  b.s.rho()[c] = b.s.rhoPred()[c] = 1.01 * kRho0;
  b.rates(b.diffusion);
  EXPECT_LT(b.s.drhodt()[c], 0.0);
  double sumVRate = 0.0, sumAbs = 0.0;
  int raised = 0;
  for (Eigen::Index i = 0; i < b.s.nFluid; ++i) {
    const double V = b.s.m()[i] / b.s.rhoPred()[i];
    sumVRate += V * b.s.drhodt()[i];
    sumAbs += std::abs(V * b.s.drhodt()[i]);
    if (i != c && b.s.drhodt()[i] > 0.0) ++raised;
  }
  EXPECT_GT(raised, 8);  // the 2.6 dx support holds 20 neighbours
  // Antisymmetric pair terms cancel to round-off: 1e-12 of the gross flow is ~1e4 ulps of slack
  // for summation order, far below any real imbalance (a missing pair would be ~5e-2 of it).
  EXPECT_LT(std::abs(sumVRate), 1e-12 * sumAbs);
}

TEST(DensityDiffusion, SmoothsAPerturbationAway) {
  Block b;
  // A checkerboard-like noise of +-0.5% in the middle of the block (an odd-even mode, the kind
  // of density noise WCSPH produces).
  for (Eigen::Index i = 0; i < b.s.nFluid; ++i) {
    const long ix = std::lround(b.s.x()[0][i] / kDx), iy = std::lround(b.s.x()[1][i] / kDx);
    if (ix > 6 && ix < 18 && iy > 6 && iy < 18) b.s.rho()[i] = b.s.rhoPred()[i] = kRho0 * (1 + 0.005 * (((ix + iy) % 2) ? 1 : -1));
  }
  auto maxDev = [&] {
    double m = 0;
    for (Eigen::Index i = 0; i < b.s.nFluid; ++i) m = std::max(m, std::abs(b.s.rho()[i] / kRho0 - 1));
    return m;
  };
  const double before = maxDev();
  // Explicit steps at the acoustic limit 0.25 h / c0 (the diffusion number 2 delta h c0 dt / h^2 = 0.05).
  const double dt = 0.25 * 1.3 * kDx / kC0;
  for (int step = 0; step < 50; ++step) {
    b.rates(b.diffusion);
    for (Eigen::Index i = 0; i < b.s.nFluid; ++i) b.s.rho()[i] = b.s.rhoPred()[i] = b.s.rho()[i] + dt * b.s.drhodt()[i];
  }
  const double after = maxDev();
  std::printf("odd-even density noise: max deviation %.3g -> %.3g after 50 steps\n", before, after);
  // The odd-even mode is the most strongly damped one; after 50 steps it must have lost most of
  // its amplitude (a factor 10 is a loose bound; without diffusion it would stay at 0.5%).
  EXPECT_LT(after, 0.1 * before) << "before " << before << " after " << after;
}

TEST(DensityDiffusion, LeavesTheHydrostaticProfileAlone) {
  Block b;
  const Vec3 g = {0.0, -9.81, 0.0};
  const double top = 23 * kDx;
  // rho(y) = rho0 (1 + rho0 |g| (top - y) / (rho0 c0^2)): the linearised hydrostatic density.
  for (Eigen::Index i = 0; i < b.s.nFluid; ++i)
    b.s.rho()[i] = b.s.rhoPred()[i] = kRho0 * (1.0 + 9.81 * (top - b.s.x()[1][i]) / (kC0 * kC0));
  b.rates(b.diffusion, g);
  double corrected = 0.0;
  for (Eigen::Index i = 0; i < b.s.nFluid; ++i) corrected = std::max(corrected, std::abs(b.s.drhodt()[i]));
  // Without the hydrostatic part taken out (g = 0 in the correction) the edge rows diffuse.
  b.rates(b.diffusion, Vec3{0, 0, 0});
  double plain = 0.0;
  for (Eigen::Index i = 0; i < b.s.nFluid; ++i) plain = std::max(plain, std::abs(b.s.drhodt()[i]));
  EXPECT_GT(plain, 1e-3);  // kg/m^3/s: a visible drift at the block's top and bottom rows
  // The correction cancels the linear profile up to round-off (density differences of
  // ~0.5 kg/m^3 known to 1e-13 kg/m^3): a millionth of the uncorrected rate is a loose bound.
  EXPECT_LT(corrected, 1e-6 * plain) << "plain " << plain << " corrected " << corrected;
  std::printf("hydrostatic profile: max |drho/dt| %.3g (corrected) vs %.3g (plain) kg/m^3/s\n", corrected, plain);
}
