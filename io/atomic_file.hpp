#pragma once
/// @file atomic_file.hpp
/// @brief Write-to-temporary-then-rename, so a reader (or an interrupted run) never sees a
/// half-written file.
#include <filesystem>
#include <functional>
#include <string_view>

namespace sph::io {

/// The temporary name used while `target` is being written (same folder, so rename is atomic).
std::filesystem::path temporaryPathFor(const std::filesystem::path& target);

/// Write `content` to `target` atomically. Throws std::runtime_error naming the file on failure.
void writeFileAtomically(const std::filesystem::path& target, std::string_view content);

/// Let `writeTo(tmp)` produce the file at a temporary path, then rename it onto `target`.
/// If writeTo throws, the temporary is removed and `target` is untouched.
void replaceFileAtomically(const std::filesystem::path& target,
                           const std::function<void(const std::filesystem::path&)>& writeTo);

}  // namespace sph::io
