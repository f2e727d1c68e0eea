#pragma once
/// @file baselines.hpp
/// @brief The plain ways the engine's loops are measured against (sph_bench) and checked against
/// (tests/unit/test_baselines.cpp):
///  - brute-force neighbour search, O(N^2): every particle against every other;
///  - a naive momentum loop on an array of structs in arbitrary (unsorted) order, with its own
///    bucket grid of std::vector cells and the textbook pair term written out.
/// Both compute exactly what the engine computes, so the benchmarks' ratios compare like with like.
#include <array>
#include <cmath>
#include <vector>

#include "engine/particle_store.hpp"
#include "engine/passes/velocity_gradient.hpp"
#include "kernels/artificial_viscosity.hpp"

namespace sph::bench {

/// Call f(i, j, r) for every fluid i and every j != i with r_ij < cutoff: all N^2 pairs tested.
template <int D, class F>
void bruteForceNeighbours(const ParticleStore<D>& s, double cutoff, Eigen::Index i, F&& f) {
  const double cut2 = cutoff * cutoff;
  const Eigen::Index n = s.size();
  for (Eigen::Index j = 0; j < n; ++j) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) {
      const double dx = s.x()[d][i] - s.x()[d][j];
      r2 += dx * dx;
    }
    if (r2 < cut2 && j != i) f(j, std::sqrt(r2));
  }
}

/// One particle as a naive code keeps it: everything together.
template <int D>
struct NaiveParticle {
  std::array<double, D> x, v, a;
  double rho, p, m;
  std::array<double, D*(D + 1) / 2> tau;
  bool fluid;
};

/// The naive momentum loop: particles as an array of structs (in whatever order they come),
/// neighbours from a grid of std::vector buckets (bounds-checked), the pair term
///   a_i = sum_j -m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad W + m_j (tau_i/rho_i^2 + tau_j/rho_j^2) grad W + g
/// evaluated as written, grad W = x_ij W'(r)/r.
template <int D, class Kernel>
class NaiveMomentum {
 public:
  NaiveMomentum(std::vector<NaiveParticle<D>> particles, const Kernel& kernel,
                const kernels::MonaghanViscosity& av, const std::array<double, D>& gravity)
      : p_(std::move(particles)), kernel_(kernel), av_(av), g_(gravity) {
    const double cut = kernel.support();
    for (int d = 0; d < D; ++d) {
      lo_[d] = 1e300;
      double hi = -1e300;
      for (const auto& q : p_) { lo_[d] = std::min(lo_[d], q.x[d]); hi = std::max(hi, q.x[d]); }
      n_[d] = static_cast<long>((hi - lo_[d]) / cut) + 1;
    }
    long cells = 1;
    for (int d = 0; d < D; ++d) cells *= n_[d];
    buckets_.assign(static_cast<std::size_t>(cells), {});
    for (std::size_t k = 0; k < p_.size(); ++k) buckets_[static_cast<std::size_t>(cellIndex(cellOf(p_[k])))].push_back(static_cast<int>(k));
  }

  std::vector<NaiveParticle<D>>& particles() { return p_; }

  void run() {
    const double cut2 = kernel_.support() * kernel_.support();
    const long n = static_cast<long>(p_.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      NaiveParticle<D>& pi = p_[static_cast<std::size_t>(i)];
      if (!pi.fluid) continue;
      std::array<double, D> acc{};
      const std::array<long, D> c = cellOf(pi);
      std::array<long, D> o;
      o.fill(-1);
      while (true) {
        std::array<long, D> k;
        bool inside = true;
        for (int d = 0; d < D; ++d) {
          k[d] = c[d] + o[d];
          if (k[d] < 0 || k[d] >= n_[d]) inside = false;
        }
        if (inside) {
          for (int j : buckets_[static_cast<std::size_t>(cellIndex(k))]) {
            if (j == i) continue;
            const NaiveParticle<D>& pj = p_[static_cast<std::size_t>(j)];
            std::array<double, D> xij, vij;
            double r2 = 0.0, vx = 0.0;
            for (int d = 0; d < D; ++d) {
              xij[d] = pi.x[d] - pj.x[d];
              vij[d] = pi.v[d] - pj.v[d];
              r2 += xij[d] * xij[d];
              vx += vij[d] * xij[d];
            }
            if (r2 >= cut2) continue;
            const double r = std::sqrt(r2);
            std::array<double, D> gradW;
            for (int d = 0; d < D; ++d) gradW[d] = xij[d] * kernel_.dWdr(r) / r;
            const double Pi = av_.pi(vx, r2, 0.5 * (pi.rho + pj.rho));
            const double iso = pi.p / (pi.rho * pi.rho) + pj.p / (pj.rho * pj.rho) + Pi;
            for (int a = 0; a < D; ++a) {
              acc[a] -= pj.m * iso * gradW[a];
              for (int b = 0; b < D; ++b)
                acc[a] += pj.m * (tau(pi, a, b) / (pi.rho * pi.rho) + tau(pj, a, b) / (pj.rho * pj.rho)) * gradW[b];
            }
          }
        }
        int d = 0;
        for (; d < D; ++d) {
          if (++o[d] <= 1) break;
          o[d] = -1;
        }
        if (d == D) break;
      }
      for (int d = 0; d < D; ++d) pi.a[d] = acc[d] + g_[d];
    }
  }

  /// The store's particles as structs, fluid first then walls and dummies, in `order`.
  static std::vector<NaiveParticle<D>> fromStore(const ParticleStore<D>& s, const std::vector<Eigen::Index>& order) {
    std::vector<NaiveParticle<D>> out;
    out.reserve(order.size());
    for (Eigen::Index i : order) {
      NaiveParticle<D> q{};
      for (int d = 0; d < D; ++d) {
        q.x[d] = s.x()[d][i];
        q.v[d] = s.vPred()[d][i];
      }
      q.rho = s.rhoPred()[i];
      q.p = s.p()[i];
      q.m = s.m()[i];
      for (int c = 0; c < D * (D + 1) / 2; ++c) q.tau[static_cast<std::size_t>(c)] = s.tau()[c][i];
      q.fluid = i < s.nFluid;
      out.push_back(q);
    }
    return out;
  }

 private:
  std::array<long, D> cellOf(const NaiveParticle<D>& q) const {
    std::array<long, D> c;
    for (int d = 0; d < D; ++d)
      c[d] = std::min(n_[d] - 1, static_cast<long>((q.x[d] - lo_[d]) / kernel_.support()));
    return c;
  }
  long cellIndex(const std::array<long, D>& c) const {
    long k = 0, stride = 1;
    for (int d = 0; d < D; ++d) {
      k += c[d] * stride;
      stride *= n_[d];
    }
    return k;
  }
  static double tau(const NaiveParticle<D>& q, int a, int b) {
    if (a == b) return q.tau[static_cast<std::size_t>(a)];
    if constexpr (D == 2) return q.tau[2];
    else return q.tau[static_cast<std::size_t>(2 + a + b)];
  }

  std::vector<NaiveParticle<D>> p_;
  Kernel kernel_;
  kernels::MonaghanViscosity av_;
  std::array<double, D> g_;
  std::array<double, D> lo_;
  std::array<long, D> n_;
  std::vector<std::vector<int>> buckets_;
};

}  // namespace sph::bench
