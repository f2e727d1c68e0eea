// BM_WriteVtu: one output frame (VTK XML, appended raw LZ4) of the 2D dam break, written to the
// system's temporary directory. Items = particles written; the file size is a counter.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "bench/bench_scenes.hpp"
#include "io/vtu_writer.hpp"

using namespace sph;

namespace {

void BM_WriteVtu(benchmark::State& state) {
  const Settings st = bench::scalingScene(2, state.range(0));
  ParticleStore<2> s = buildScene<2>(st);
  s.activate(Field::Energy);
  const auto file = std::filesystem::temp_directory_path() / ("sph_bench_" + std::to_string(state.range(0)) + ".vtu");
  for (auto _ : state) io::writeVtu(s, file, 0.0);
  const auto bytes = static_cast<double>(std::filesystem::file_size(file));
  std::filesystem::remove(file);
  state.SetItemsProcessed(state.iterations() * s.size());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
  state.counters["file_bytes"] = bytes;
}

}  // namespace

BENCHMARK(BM_WriteVtu)->ArgName("N")->Arg(10000)->Arg(100000)->Arg(1000000)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(0.2);
