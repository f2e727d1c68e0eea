#pragma once
/// @file bench_args.hpp
/// @brief The parameter grid shared by sph_bench's benchmarks: N (fluid particles) x threads.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <initializer_list>

namespace sph::bench {

/// N in {1e4, 1e5, 1e6} (or the given sizes) x threads in {1, 2}; wall-clock time, since the
/// threaded code's CPU time would count both threads. Min time 0.2 s: the 1e6 cases then run a
/// single iteration or a few (scripts ask for repetitions instead).
inline void sizesAndThreads(benchmark::internal::Benchmark* b, std::initializer_list<long> sizes) {
  b->ArgNames({"N", "threads"});
  for (long n : sizes)
    for (long t : {1L, 2L}) b->Args({n, t});
  b->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(0.2);
}
inline void sizesAndThreads(benchmark::internal::Benchmark* b) {
  sizesAndThreads(b, {10000, 100000, 1000000});
}

/// Threads for this run (argument 1), returned for the counters.
inline int useThreads(const benchmark::State& state) {
  const int t = static_cast<int>(state.range(1));
  omp_set_num_threads(t);
  return t;
}

/// A count per second of wall time (items, pairs) as a benchmark counter.
inline benchmark::Counter perSecond(double countPerIteration, const benchmark::State& state) {
  return benchmark::Counter(countPerIteration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace sph::bench
