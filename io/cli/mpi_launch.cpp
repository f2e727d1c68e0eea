#include "io/cli/mpi_launch.hpp"

#include <cstdlib>

namespace sph::io {

namespace {

std::optional<int> intFromEnvironment(const char* name) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0 || value > 1L << 30) return std::nullopt;
  return static_cast<int>(value);
}

}  // namespace

std::optional<MpiLaunch> mpiLaunch() {
  for (const auto& [size, rank] : {std::pair{"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK"},
                                   std::pair{"PMI_SIZE", "PMI_RANK"}}) {
    if (const auto ranks = intFromEnvironment(size)) return MpiLaunch{*ranks, intFromEnvironment(rank).value_or(0), size};
  }
  return std::nullopt;
}

}  // namespace sph::io
