#include "io/atomic_file.hpp"

#include <fmt/core.h>

#include <cerrno>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace sph::io {

namespace fs = std::filesystem;

namespace {
std::string errnoMessage(int err) {
  return err != 0 ? std::generic_category().message(err) : std::string("unknown I/O error");
}
}  // namespace

fs::path temporaryPathFor(const fs::path& target) {
  // Hidden and in the same folder: rename within one file system is atomic.
  // Appended piecewise: "." + std::string trips GCC 12's false -Wrestrict warning at -O3.
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp";
  return target.parent_path() / name;
}

void writeFileAtomically(const fs::path& target, std::string_view content) {
  replaceFileAtomically(target, [&](const fs::path& tmp) {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error(fmt::format("cannot write '{}': cannot create '{}': {}",
                                           target.string(), tmp.string(), errnoMessage(errno)));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    out.close();
    // A full disk often only shows up at flush or close, so check after both.
    if (out.fail())
      throw std::runtime_error(fmt::format("cannot write '{}': writing '{}' failed: {}",
                                           target.string(), tmp.string(), errnoMessage(errno)));
  });
}

void replaceFileAtomically(const fs::path& target,
                           const std::function<void(const fs::path&)>& writeTo) {
  const fs::path tmp = temporaryPathFor(target);
  std::error_code ignored;
  try {
    writeTo(tmp);
  } catch (...) {
    fs::remove(tmp, ignored);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ignored);
    throw std::runtime_error(fmt::format("cannot write '{}': renaming '{}' onto it failed: {}",
                                         target.string(), tmp.string(), ec.message()));
  }
}

}  // namespace sph::io
