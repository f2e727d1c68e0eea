// The fluid sweeps over the neighbour list compute their pair terms in SIMD blocks and then add
// them in the pairs' order, so they must give bit for bit what the same sweeps give over the cell
// list's visitor (one pair at a time), for every term combination the engine runs, in 2D and 3D,
// and on 1 and 2 threads (the list splits the particles by pair count, the cell list equally).
// Exact equality is the tolerance: any reordering of a sum would show as a last-bit difference.
#include <gtest/gtest.h>

#include <omp.h>

#include <type_traits>

#include "bench/bench_scenes.hpp"
#include "engine/passes/hydro.hpp"
#include "kernels/density_diffusion.hpp"

using namespace sph;
using namespace sph::bench;

namespace {

template <int D>
void expectSameArrays(const ParticleStore<D>& a, const ParticleStore<D>& b, const char* what) {
  auto same = [&](const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, const char* field) {
    ASSERT_EQ(x.size(), y.size()) << what << ": " << field;
    for (Eigen::Index i = 0; i < x.size(); ++i) ASSERT_EQ(x[i], y[i]) << what << ": " << field << "[" << i << "]";
  };
  for (int c = 0; c < ParticleStore<D>::kStressComponents; ++c) same(a.tau()[c], b.tau()[c], "tau");
  for (int d = 0; d < D; ++d) same(a.dvdt()[d], b.dvdt()[d], "dvdt");
  same(a.drhodt(), b.drhodt(), "drhodt");
  same(a.dedt(), b.dedt(), "dedt");
}

/// The velocity gradient and the hydro sweep with the given terms over `neighbours`.
template <int D, class Terms, class Correct, class Diffusion, class Neighbours>
ParticleStore<D> sweep(const PassScene<D>& sc, const Neighbours& neighbours, int threads, const Diffusion& diffusion) {
  omp_set_num_threads(threads);
  ParticleStore<D> s = sc.store;
  velocityGradientPass(s, neighbours, sc.kernel, NewtonianLaw{sc.settings.physics.viscosity_Pas}, Correct{});
  hydroPass<D, Terms>(s, neighbours, sc.kernel, sc.av, kernels::NoLaplacianViscosity{},
                      sc.settings.physics.gravity_ms2, diffusion);
  return s;
}

template <int D, class Terms, class Correct = std::false_type, class Diffusion = kernels::NoDensityDiffusion>
void expectListSweepsEqualVisitorSweeps(const Diffusion& diffusion = {}) {
  PassScene<D>& sc = passScene<D>(10000);
  sc.refresh();
  const ParticleStore<D> visitor = sweep<D, Terms, Correct>(sc, *sc.cells, 1, diffusion);
  const ParticleStore<D> list1 = sweep<D, Terms, Correct>(sc, sc.neighbours, 1, diffusion);
  const ParticleStore<D> list2 = sweep<D, Terms, Correct>(sc, sc.neighbours, 2, diffusion);
  expectSameArrays(visitor, list1, "list, 1 thread");
  expectSameArrays(visitor, list2, "list, 2 threads");
  // Not a vacuous comparison: the sweeps wrote non-trivial values.
  EXPECT_GT(visitor.drhodt().head(visitor.nFluid).abs().maxCoeff(), 0.0);
  EXPECT_GT(visitor.tau()[0].head(visitor.nFluid).abs().maxCoeff(), 0.0);
}

}  // namespace

TEST(SimdSweeps, DropTermsOverTheListEqualTheVisitor2D) {
  expectListSweepsEqualVisitorSweeps<2, HydroTerms<true, true, true>>();
}

TEST(SimdSweeps, DropTermsOverTheListEqualTheVisitor3D) {
  expectListSweepsEqualVisitorSweeps<3, HydroTerms<true, true, true>>();
}

TEST(SimdSweeps, GradientCorrectionAndDensityDiffusionOverTheListEqualTheVisitor) {
  const Settings st = scalingScene(2, 10000);
  const double h = st.numerics.smoothingRatio * st.numerics.spacing_m;
  expectListSweepsEqualVisitorSweeps<2, HydroTerms<true, true, false>, std::true_type>(
      kernels::DeltaSphDensityDiffusion(0.1, h, st.physics.soundSpeed_ms, st.physics.density_kgm3));
}

// 3D with the correction: 18 fields a pair, the most any sweep has (pair_terms_sum.hpp unrolls
// their copies; a field copied to the wrong lane would show here).
TEST(SimdSweeps, GradientCorrectionOverTheListEqualsTheVisitor3D) {
  expectListSweepsEqualVisitorSweeps<3, HydroTerms<true, true, true>, std::true_type>();
}

TEST(SimdSweeps, ThreadRangesCoverTheFluidInOrderWithBalancedPairs) {
  PassScene<2>& sc = passScene<2>(10000);
  omp_set_num_threads(2);
  NeighbourList<2> list;
  list.build(sc.store, *sc.cells);  // on 2 threads: balanced for 2, an equal split for others
  for (int nt : {1, 2, 3}) {
    Eigen::Index next = 0, largest = 0;
    std::int32_t maxCount = 0;
    for (Eigen::Index i = 0; i < list.particles(); ++i) maxCount = std::max(maxCount, list.count(i));
    for (int t = 0; t < nt; ++t) {
      const auto [begin, end] = list.threadRange(t, nt);
      EXPECT_EQ(begin, next) << nt << " threads, thread " << t;
      Eigen::Index pairs = 0;
      for (Eigen::Index i = begin; i < end; ++i) pairs += list.count(i);
      largest = std::max(largest, pairs);
      next = end;
    }
    EXPECT_EQ(next, list.particles()) << nt << " threads";
    if (nt == 2) EXPECT_LE(largest, list.pairs() / nt + maxCount);
  }
}
