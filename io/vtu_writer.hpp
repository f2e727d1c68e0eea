#pragma once
/// @file vtu_writer.hpp
/// @brief One particle frame as a VTK XML unstructured grid (.vtu), one VTK_VERTEX per particle,
/// appended raw binary with LZ4 compression (see ecosystem notes: zlib is ~50x slower).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/particle_store.hpp"

namespace sph::io {

enum class VtuCompression { None, LZ4 };

/// The arrays a frame holds, owned elsewhere (a ParticleStore, or a FrameCopy); each has
/// `size` entries. The writer reads them in place (no copies of whole arrays).
template <int D>
struct FrameView {
  Eigen::Index size = 0;
  /// Per field of the table (fields.hpp), its component arrays; null where the field is not
  /// written to the VTU or not active.
  std::array<std::array<const double*, kMaxComponents>, kFieldCount> columns{};
  const Kind* kind = nullptr;
  const std::int64_t* id = nullptr;
  /// G = eta_p / lambda (Pa): turns a log-conformation frame's Psi into its polymer stress
  /// (laws/log_conformation.hpp); needed only in such a frame.
  double polymerModulus_Pa = 0.0;

  bool has(Field f) const { return columns[static_cast<int>(f)][0] != nullptr; }
};

template <int D>
FrameView<D> frameView(const ParticleStore<D>& store);

/// An owned copy of just a frame's arrays (the fields written to the VTU): what the run loop
/// keeps of the last good state for a failure report.
template <int D>
struct FrameCopy {
  std::array<std::array<Eigen::ArrayXd, kMaxComponents>, kFieldCount> columns;  ///< empty: not in the frame
  std::vector<Kind> kind;
  std::vector<std::int64_t> id;

  /// Copy the frame arrays of `store`, reusing this copy's buffers when the size is unchanged.
  void assign(const ParticleStore<D>& store);
  FrameView<D> view() const;
};

/// Point data written: the fields of the table marked vtu, in table order, under their table
/// names (vectors as 3 components, z = 0 in 2D; symmetric tensors as VTK's 6, xx yy zz xy yz xz),
/// then with a polymer its first normal stress difference (and, in a frame that carries the
/// log-conformation instead of tau_p, tau_p = G (exp(Psi) - I) as polymer_stress before it), then
/// kind (uint8), id (int64) and health_flag. Points are the positions, 3D (z = 0 in 2D).
/// The file is written atomically (temporary name, then rename).
/// @param healthFlag  if not empty (one entry per particle), also written as the uint8 array
///                    "health_flag": 1 marks the particles the health monitor found at fault.
template <int D>
void writeVtu(const FrameView<D>& frame, const std::filesystem::path& file, double time_s,
              VtuCompression compression = VtuCompression::LZ4,
              const std::vector<std::uint8_t>& healthFlag = {});

template <int D>
void writeVtu(const ParticleStore<D>& store, const std::filesystem::path& file, double time_s,
              VtuCompression compression = VtuCompression::LZ4,
              const std::vector<std::uint8_t>& healthFlag = {}) {
  writeVtu(frameView(store), file, time_s, compression, healthFlag);
}

}  // namespace sph::io
