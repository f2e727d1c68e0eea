#pragma once
/// @file reduction.hpp
/// @brief reduceOver: every reduction over a range of particles (the time step's v_max and a_max,
/// shifting's U_max, the neighbour list's largest displacement, the diagnostics) goes through
/// this one helper, and reduceGlobal makes one global across the ranks of a distributed run
/// (each rank's accumulator, then merged over the ranks: so far the time step's and the skin's).
///
/// An accumulator is a value with add(i) (take particle i), merge(other) (take another part's
/// result) and `static constexpr bool kOrderIndependent`. An order-independent one (maxima,
/// minima, counts) is filled in parallel, each thread its own copy, merged in thread order; the
/// others (floating-point sums) in index order on one thread, so their result does not depend on
/// the number of threads.
#include <omp.h>

#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include "engine/communicator.hpp"
#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"

namespace sph {

/// The largest squared norm |a_i|^2 of a vector field over the range (e.g. U_max^2 from the velocity).
template <int D>
struct LargestNorm2 {
  std::span<const Eigen::ArrayXd, D> a;
  double value = 0.0;
  static constexpr bool kOrderIndependent = true;
  void add(Eigen::Index i) {
    double n2 = 0.0;
    for (int d = 0; d < D; ++d) n2 += a[d][i] * a[d][i];
    value = std::max(value, n2);
  }
  void merge(const LargestNorm2& o) { value = std::max(value, o.value); }
  void across(const Communicator& comm) { value = comm.max(value); }
};

/// The largest squared distance a fluid particle has moved from `from`, the minimum image along a
/// periodic axis (a particle wrapped across the period has not moved far).
template <int D>
struct LargestDisplacement2 {
  std::span<const Eigen::ArrayXd, D> x, from;
  std::array<double, D> period;  ///< 0 along a non-periodic axis
  double value = 0.0;
  static constexpr bool kOrderIndependent = true;
  void add(Eigen::Index i) {
    double n2 = 0.0;
    for (int d = 0; d < D; ++d) {
      double dx = x[d][i] - from[d][i];
      if (dx > 0.5 * period[d]) dx -= period[d];
      else if (dx < -0.5 * period[d]) dx += period[d];
      n2 += dx * dx;
    }
    value = std::max(value, n2);
  }
  void merge(const LargestDisplacement2& o) { value = std::max(value, o.value); }
  void across(const Communicator& comm) { value = comm.max(value); }
};

template <class Acc>
Acc reduceOver(ParticleRange range, Acc acc) {
  if constexpr (Acc::kOrderIndependent) {
    if (range.size() >= kMinParallelStreaming) {
      std::vector<Acc> parts(static_cast<std::size_t>(omp_get_max_threads()), acc);
#pragma omp parallel
      {
        Acc& mine = parts[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
        for (Eigen::Index i = range.begin; i < range.end; ++i) mine.add(i);
      }
      for (const Acc& part : parts) acc.merge(part);
      return acc;
    }
  }
  for (Eigen::Index i = range.begin; i < range.end; ++i) acc.add(i);
  return acc;
}

/// reduceOver on this rank's particles, then merged over the ranks of `comm` (acc.across(comm)):
/// the value over every rank's particles, the same on every rank. A collective: every rank calls
/// it at the same point. On the single process, reduceOver's value.
template <class Acc>
Acc reduceGlobal(const Communicator& comm, ParticleRange range, Acc acc) {
  acc = reduceOver(range, acc);
  acc.across(comm);
  return acc;
}

}  // namespace sph
