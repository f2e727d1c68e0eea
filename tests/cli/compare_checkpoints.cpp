// compare_checkpoints A B: exit 0 if the two checkpoints hold bit-for-bit the same simulation
// state (time, step count, particle counts and order, every allocated particle array including
// the predicted fields and derivatives), else print the first difference and exit 1. The output
// bookkeeping (frame list, timeseries rows) is not compared: an interrupted run has one frame
// more, at the time it stopped.
#include <cstdio>
#include <cstring>
#include <string>
#include <exception>

#include "io/checkpoint.hpp"

using namespace sph;
using namespace sph::io;

namespace {

bool sameBits(const Eigen::ArrayXd& a, const Eigen::ArrayXd& b) {
  if (a.size() != b.size()) return false;
  return a.size() == 0 ||  // an unallocated field: no data pointer to compare
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

template <int D>
int compare(const char* fa, const char* fb) {
  const Checkpoint<D> a = readCheckpoint<D>(fa), b = readCheckpoint<D>(fb);
  auto differ = [](const char* what) {
    std::printf("checkpoints differ: %s\n", what);
    return 1;
  };
  if (std::memcmp(&a.time_s, &b.time_s, sizeof(double)) != 0) return differ("time");
  if (a.steps != b.steps) return differ("step count");
  const auto& s = a.store;
  const auto& t = b.store;
  if (s.nFluid != t.nFluid || s.nWall != t.nWall || s.nDummy != t.nDummy) return differ("particle counts");
  if (s.id != t.id) return differ("particle ids / order");
  if (s.kind != t.kind) return differ("kinds");
  if (s.nearestWall != t.nearestWall) return differ("nearest-wall map");
  for (const FieldInfo& f : kFields) {  // every field of the table, allocated or not
    if (s.isActive(f.field) != t.isActive(f.field)) return differ("active fields");
    const auto as = s.columns(f.field), bs = t.columns(f.field);
    for (std::size_t k = 0; k < as.size(); ++k)
      if (!sameBits(as[k], bs[k])) return differ(std::string(f.name).c_str());
  }
  std::printf("checkpoints hold the same state bit for bit: step %ld, t = %.17g s, %ld particles\n", a.steps,
              a.time_s, static_cast<long>(s.size()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: compare_checkpoints A B\n");
    return 2;
  }
  try {
    const int dim = checkpointDimension(argv[1]);
    if (dim != checkpointDimension(argv[2])) {
      std::printf("checkpoints differ: dimension\n");
      return 1;
    }
    return dim == 2 ? compare<2>(argv[1], argv[2]) : compare<3>(argv[1], argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare_checkpoints: %s\n", e.what());
    return 2;
  }
}
