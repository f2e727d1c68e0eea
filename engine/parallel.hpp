#pragma once
/// @file parallel.hpp
/// @brief When a loop is worth a parallel region. Waking a sleeping OpenMP thread costs tens of
/// microseconds (OMP_WAIT_POLICY=passive, as on shared machines), more than a streaming loop
/// over a few thousand particles takes, so such loops run on one thread below these sizes.
/// Every pass is a gather, so the results do not depend on this choice.
#include <Eigen/Core>

namespace sph {

/// Streaming loops (a few flops per particle, no neighbours): EOS, integration, reductions.
inline constexpr Eigen::Index kMinParallelStreaming = 100000;
/// Neighbour loops over the few wall particles (each ~10-20 fluid neighbours).
inline constexpr Eigen::Index kMinParallelNeighbour = 4000;

}  // namespace sph
