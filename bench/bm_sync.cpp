// What the threads' synchronisation costs, for the choice of a persistent parallel region
// (issue 17): BM_OpenMpRegion opens and closes an empty parallel region, BM_OpenMpBarrier meets
// one barrier inside a region. Before each, thread 0 works alone for gap_us microseconds (the
// serial code between two passes, or one thread's extra share before a barrier), which is what
// lets a waiting thread fall asleep. The counter `sync_us` is the time per region or barrier
// beyond that gap. Run the binary once per wait policy (OMP_WAIT_POLICY, GOMP_SPINCOUNT):
// libgomp reads them when it loads; bench/sync/sync_costs.sh does.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>

namespace {

using Clock = std::chrono::steady_clock;

/// Busy work on the calling thread for `us` microseconds.
void workFor(long us) {
  const auto until = Clock::now() + std::chrono::microseconds(us);
  while (Clock::now() < until) {
  }
}

/// Sets `sync_us` from the loop's wall time, less the gaps.
void reportSync(benchmark::State& state, Clock::duration elapsed, long gap_us, long syncsPerIteration) {
  const double perIteration_us =
      std::chrono::duration<double, std::micro>(elapsed).count() / static_cast<double>(state.iterations());
  state.counters["sync_us"] = perIteration_us / static_cast<double>(syncsPerIteration) - static_cast<double>(gap_us);
}

void BM_OpenMpRegion(benchmark::State& state) {
  const int nThreads = static_cast<int>(state.range(0));
  const long gap_us = state.range(1);
  int entered = 0;
  const auto start = Clock::now();
  for (auto _ : state) {
    workFor(gap_us);
#pragma omp parallel num_threads(nThreads)
    {
#pragma omp atomic
      ++entered;
    }
  }
  reportSync(state, Clock::now() - start, gap_us, 1);
  benchmark::DoNotOptimize(entered);
}

constexpr long kBarriersPerRegion = 100;  // so the region's own fork and join add little per barrier

void BM_OpenMpBarrier(benchmark::State& state) {
  const int nThreads = static_cast<int>(state.range(0));
  const long gap_us = state.range(1);
  const auto start = Clock::now();
  for (auto _ : state) {
#pragma omp parallel num_threads(nThreads)
    for (long k = 0; k < kBarriersPerRegion; ++k) {
      if (omp_get_thread_num() == 0) workFor(gap_us);
#pragma omp barrier
    }
  }
  reportSync(state, Clock::now() - start, gap_us, kBarriersPerRegion);
}

void gaps(benchmark::internal::Benchmark* b, bool withOneThread) {
  b->ArgNames({"threads", "gap_us"});
  for (long threads : {1L, 2L}) {
    if (threads == 1 && !withOneThread) continue;
    for (long gap_us : {0L, 20L, 100L, 500L}) b->Args({threads, gap_us});
  }
  b->UseRealTime()->Unit(benchmark::kMicrosecond)->MinTime(0.2);
}

}  // namespace

// One thread: an `if`-false region, which the passes below their size threshold run.
BENCHMARK(BM_OpenMpRegion)->Apply([](auto* b) { gaps(b, true); });
BENCHMARK(BM_OpenMpBarrier)->Apply([](auto* b) { gaps(b, false); });
