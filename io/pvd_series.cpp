#include "io/pvd_series.hpp"

#include <fmt/core.h>

#include <iterator>
#include <utility>

#include "io/atomic_file.hpp"

namespace sph::io {

namespace {
std::string escapeXmlAttribute(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c; break;
    }
  }
  return out;
}
}  // namespace

PvdSeries::PvdSeries(std::filesystem::path pvdFile) : pvdFile_(std::move(pvdFile)) {}

void PvdSeries::add(double time_s, const std::string& relativeFile) {
  frames_.push_back({time_s, relativeFile});
  write();
}

void PvdSeries::write() const {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "  <Collection>\n";
  for (const Frame& f : frames_) {
    // "{}" is the shortest text that reads back as the same double: full precision, so
    // frames closer than 1e-6 s apart keep distinct times, without 0.050000000000000003 noise.
    fmt::format_to(std::back_inserter(xml),
                   "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", f.time_s,
                   escapeXmlAttribute(f.file));
  }
  xml += "  </Collection>\n</VTKFile>\n";
  writeFileAtomically(pvdFile_, xml);
}

}  // namespace sph::io
