#pragma once
/// @file mpi_launch.hpp
/// @brief Whether `sph` was started as several MPI ranks (mpirun -np N), read from the launcher's
/// environment. Until the engine decomposes a case over ranks (issue 20), each rank would run the
/// whole case and write the same run folder, so `sph run` and `sph resume` refuse that.
#include <optional>
#include <string>

namespace sph::io {

struct MpiLaunch {
  int ranks = 1;
  int rank = 0;
  std::string variable;  ///< the environment variable that gave the rank count
};

/// The launch as Open MPI (OMPI_COMM_WORLD_SIZE / _RANK), MPICH's Hydra or Intel MPI (PMI_SIZE /
/// PMI_RANK) describe it; nullopt when none of them is set (a plain, single-process run).
std::optional<MpiLaunch> mpiLaunch();

}  // namespace sph::io
