#include "io/checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <fstream>
#include <iterator>
#include <type_traits>

#include "io/atomic_file.hpp"

namespace sph::io {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'S', 'P', 'H', 'C', 'K', 'P', 'T', '\0'};
constexpr std::uint32_t kVersion = 1;

std::uint64_t fnv1a(const char* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

class Writer {
 public:
  template <class T>
  void put(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    buf_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void bytes(const void* data, std::size_t n) {
    if (n > 0) buf_.append(static_cast<const char*>(data), n);  // an empty vector's data() may be null
  }
  void string(const std::string& s) {
    put<std::uint64_t>(s.size());
    buf_ += s;
  }
  std::string finish() {
    put<std::uint64_t>(fnv1a(buf_.data(), buf_.size()));
    return std::move(buf_);
  }
  std::string& buffer() { return buf_; }

 private:
  std::string buf_;
};

class Reader {
 public:
  Reader(std::string data, fs::path file) : data_(std::move(data)), file_(std::move(file)) {}

  template <class T>
  T get() {
    T value;
    need(sizeof(T));
    std::memcpy(&value, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  void bytes(void* out, std::size_t n) {
    if (n == 0) return;  // memcpy to an empty vector's null data() is undefined even for 0 bytes
    need(n);
    std::memcpy(out, data_.data() + pos_, n);
    pos_ += n;
  }
  std::string string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  /// A count of items of `itemBytes` each that must fit in what is left of the file.
  std::uint64_t count(std::size_t itemBytes) {
    const auto n = get<std::uint64_t>();
    if (itemBytes > 0 && n > (data_.size() - pos_) / itemBytes) fail("a count runs past the end of the file");
    return n;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw CheckpointError(fmt::format("{}: not a usable checkpoint: {}", file_.string(), why));
  }
  /// Checks and strips the trailing checksum.
  void verifyChecksum() {
    if (data_.size() < sizeof(kMagic) + sizeof(std::uint64_t)) fail("the file is too short (truncated?)");
    std::uint64_t stored;
    std::memcpy(&stored, data_.data() + data_.size() - sizeof stored, sizeof stored);
    data_.resize(data_.size() - sizeof stored);
    if (fnv1a(data_.data(), data_.size()) != stored)
      fail("the checksum does not match (the file is truncated or was altered)");
  }
  bool atEnd() const { return pos_ == data_.size(); }

 private:
  void need(std::size_t n) const {
    if (n > data_.size() - pos_) fail("the file ends early (truncated?)");
  }
  std::string data_;
  std::size_t pos_ = 0;
  fs::path file_;
};

std::string readWhole(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(fmt::format("{}: cannot open the checkpoint (is this a run folder "
                                             "written with --checkpoint-every, or interrupted?)", file.string()));
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Reader openChecked(const fs::path& file, int* dimension) {
  Reader r(readWhole(file), file);
  r.verifyChecksum();
  char magic[sizeof kMagic];
  r.bytes(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof magic) != 0) r.fail("it does not start with the checkpoint magic");
  const auto version = r.get<std::uint32_t>();
  if (version != kVersion) r.fail(fmt::format("format version {}, this build reads version {}", version, kVersion));
  *dimension = r.get<std::int32_t>();
  if (*dimension != 2 && *dimension != 3) r.fail(fmt::format("dimension {}", *dimension));
  return r;
}

}  // namespace

template <int D>
void writeCheckpoint(const fs::path& file, const std::string& resolvedToml, double time_s, long steps,
                     const ParticleStore<D>& s, const RunProgress& pr,
                     const std::vector<std::string>& timeseriesRows,
                     const std::vector<PvdSeries::Frame>& frames) {
  // A checkpoint holds one process's own particles; a halo is rebuilt from the other domains.
  if (s.nHalo != 0)
    throw std::invalid_argument(fmt::format("checkpoint {}: the store holds {} halo particles; a checkpoint is "
                                            "written without a halo", file.string(), s.nHalo));
  Writer w;
  w.bytes(kMagic, sizeof kMagic);
  w.put<std::uint32_t>(kVersion);
  w.put<std::int32_t>(D);
  w.string(resolvedToml);
  w.put<double>(time_s);
  w.put<std::int64_t>(steps);
  w.put<std::int64_t>(s.nFluid);
  w.put<std::int64_t>(s.nWall);
  w.put<std::int64_t>(s.nDummy);
  const auto n = static_cast<std::size_t>(s.size());
  auto written = [&](const FieldInfo& f) { return f.checkpoint && s.isActive(f.field); };
  std::uint32_t fieldCount = 0;
  for (const FieldInfo& f : kFields) fieldCount += written(f) ? 1 : 0;
  w.put<std::uint32_t>(fieldCount);
  for (const FieldInfo& f : kFields) {
    if (!written(f)) continue;
    const auto arrays = s.columns(f.field);
    w.string(std::string(f.name));
    w.put<std::uint32_t>(static_cast<std::uint32_t>(arrays.size()));
    for (const auto& a : arrays) w.bytes(a.data(), n * sizeof(double));
  }
  w.bytes(s.kind.data(), n * sizeof(Kind));
  w.bytes(s.id.data(), n * sizeof(std::int64_t));
  w.put<std::uint64_t>(s.nearestWall.size());
  w.bytes(s.nearestWall.data(), s.nearestWall.size() * sizeof(std::int32_t));

  w.put<std::int64_t>(pr.nextFrameIndex);
  w.put<double>(pr.lastFrame_s);
  w.put<double>(pr.nextFrame_s);
  w.put<double>(pr.lastSample_s);
  w.put<double>(pr.nextSample_s);
  w.put<double>(pr.dt_s);
  w.put<double>(pr.firstStep_s);
  w.put<std::int64_t>(pr.dropped);
  w.put<std::uint8_t>(pr.unstableWarned ? 1 : 0);
  w.put<std::int64_t>(pr.checkpointEvery);

  w.put<std::uint64_t>(timeseriesRows.size());
  for (const auto& row : timeseriesRows) w.string(row);
  w.put<std::uint64_t>(frames.size());
  for (const auto& f : frames) {
    w.put<double>(f.time_s);
    w.string(f.file);
  }
  writeFileAtomically(file, w.finish());
}

int checkpointDimension(const fs::path& file) {
  int dim = 0;
  openChecked(file, &dim);
  return dim;
}

template <int D>
Checkpoint<D> readCheckpoint(const fs::path& file) {
  int dim = 0;
  Reader r = openChecked(file, &dim);
  if (dim != D) r.fail(fmt::format("dimension {}, expected {}", dim, D));
  Checkpoint<D> c;
  c.resolvedToml = r.string();
  c.time_s = r.get<double>();
  c.steps = static_cast<long>(r.get<std::int64_t>());
  const auto nFluid = r.get<std::int64_t>(), nWall = r.get<std::int64_t>(), nDummy = r.get<std::int64_t>();
  if (nFluid < 0 || nWall < 0 || nDummy < 0) r.fail("negative particle counts");
  ParticleStore<D>& s = c.store;
  s.resize(nFluid, nWall, nDummy);
  const auto n = static_cast<std::size_t>(s.size());
  const auto fieldCount = r.get<std::uint32_t>();
  for (std::uint32_t k = 0; k < fieldCount; ++k) {
    const std::string name = r.string();
    const auto info = std::find_if(kFields.begin(), kFields.end(), [&](const FieldInfo& f) { return f.name == name; });
    if (info == kFields.end()) r.fail(fmt::format("unknown field '{}'", name));
    if (!s.isActive(info->field)) s.activate(info->field);
    const auto arrays = s.columns(info->field);
    const auto components = r.get<std::uint32_t>();
    if (components != arrays.size())
      r.fail(fmt::format("field '{}' has {} components, expected {}", name, components, arrays.size()));
    for (auto& a : arrays) r.bytes(a.data(), n * sizeof(double));
  }
  r.bytes(s.kind.data(), n * sizeof(Kind));
  r.bytes(s.id.data(), n * sizeof(std::int64_t));
  s.nearestWall.resize(r.count(sizeof(std::int32_t)));
  r.bytes(s.nearestWall.data(), s.nearestWall.size() * sizeof(std::int32_t));

  RunProgress& pr = c.progress;
  pr.nextFrameIndex = static_cast<long>(r.get<std::int64_t>());
  pr.lastFrame_s = r.get<double>();
  pr.nextFrame_s = r.get<double>();
  pr.lastSample_s = r.get<double>();
  pr.nextSample_s = r.get<double>();
  pr.dt_s = r.get<double>();
  pr.firstStep_s = r.get<double>();
  pr.dropped = static_cast<long>(r.get<std::int64_t>());
  pr.unstableWarned = r.get<std::uint8_t>() != 0;
  pr.checkpointEvery = static_cast<long>(r.get<std::int64_t>());

  c.timeseriesRows.resize(r.count(sizeof(std::uint64_t)));
  for (auto& row : c.timeseriesRows) row = r.string();
  c.frames.resize(r.count(sizeof(double) + sizeof(std::uint64_t)));
  for (auto& f : c.frames) {
    f.time_s = r.get<double>();
    f.file = r.string();
  }
  if (!r.atEnd()) r.fail("unexpected bytes after the last section");
  return c;
}

template void writeCheckpoint<2>(const fs::path&, const std::string&, double, long, const ParticleStore<2>&,
                                 const RunProgress&, const std::vector<std::string>&,
                                 const std::vector<PvdSeries::Frame>&);
template void writeCheckpoint<3>(const fs::path&, const std::string&, double, long, const ParticleStore<3>&,
                                 const RunProgress&, const std::vector<std::string>&,
                                 const std::vector<PvdSeries::Frame>&);
template Checkpoint<2> readCheckpoint<2>(const fs::path&);
template Checkpoint<3> readCheckpoint<3>(const fs::path&);

}  // namespace sph::io
