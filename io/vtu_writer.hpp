#pragma once
/// @file vtu_writer.hpp
/// @brief One particle frame as a VTK XML unstructured grid (.vtu), one VTK_VERTEX per particle,
/// appended raw binary with LZ4 compression (see ecosystem notes: zlib is ~50x slower).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/particle_store.hpp"

namespace sph::io {

enum class VtuCompression { None, LZ4 };

/// Point data written: velocity (3 comps, z = 0 in 2D), pressure, density, mass, kind (uint8),
/// id (int64), and energy when the store has it. Points are 3D (z = 0 in 2D).
/// The file is written atomically (temporary name, then rename).
/// @param healthFlag  if not empty (one entry per particle), also written as the uint8 array
///                    "health_flag": 1 marks the particles the health monitor found at fault.
template <int D>
void writeVtu(const ParticleStore<D>& store, const std::filesystem::path& file, double time_s,
              VtuCompression compression = VtuCompression::LZ4,
              const std::vector<std::uint8_t>& healthFlag = {});

}  // namespace sph::io
