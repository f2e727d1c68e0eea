// LD_PRELOAD shim for bench/sync/count_sync.sh: counts the OpenMP parallel regions that fork a
// team of more than one thread (GOMP_parallel) and the barriers met in such a team (GOMP_barrier,
// counted once per barrier, on thread 0), and prints the totals when the program exits.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <omp.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>

static atomic_long forks, serialRegions, barriers;

static void report(void) {
  const char* path = getenv("COUNT_SYNC_OUT");
  FILE* out = path ? fopen(path, "w") : stderr;
  if (!out) return;
  fprintf(out, "forks %ld\nserial_regions %ld\nbarriers %ld\n", atomic_load(&forks),
          atomic_load(&serialRegions), atomic_load(&barriers));
  if (path) fclose(out);
}

__attribute__((constructor)) static void init(void) { atexit(report); }

void GOMP_parallel(void (*fn)(void*), void* data, unsigned numThreads, unsigned flags) {
  static void (*real)(void (*)(void*), void*, unsigned, unsigned);
  if (!real) real = (void (*)(void (*)(void*), void*, unsigned, unsigned))dlsym(RTLD_NEXT, "GOMP_parallel");
  // GCC passes 1 for a false `if` clause and for num_threads(1): no other thread is woken.
  const int team = numThreads == 0 ? omp_get_max_threads() : (int)numThreads;
  atomic_fetch_add(team > 1 ? &forks : &serialRegions, 1);
  real(fn, data, numThreads, flags);
}

void GOMP_barrier(void) {
  static void (*real)(void);
  if (!real) real = (void (*)(void))dlsym(RTLD_NEXT, "GOMP_barrier");
  if (omp_get_num_threads() > 1 && omp_get_thread_num() == 0) atomic_fetch_add(&barriers, 1);
  real();
}
