#include "engine/halo_exchange.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sph {

template <int D>
void HaloExchange<D>::exchange(ParticleStore<D>& s, std::span<const Field> fields) {
  outgoing_.resize(links_.size());
  sources_.resize(links_.size());
  for (std::size_t k = 0; k < links_.size(); ++k) {
    const HaloLink& link = links_[k];
    std::vector<std::byte>& bytes = outgoing_[k].bytes;
    outgoing_[k].rank = link.rank;
    sources_[k] = link.rank;
    bytes.clear();
    for (Field f : fields)
      for (const Eigen::ArrayXd& column : s.columns(f)) {
        const std::size_t at = bytes.size();
        bytes.resize(at + link.send.size() * sizeof(double));
        std::byte* out = bytes.data() + at;
        for (std::size_t q = 0; q < link.send.size(); ++q)
          std::memcpy(out + q * sizeof(double), &column[link.send[q]], sizeof(double));
      }
    bytesSent_ += static_cast<std::int64_t>(bytes.size());
  }
  messagesSent_ += static_cast<std::int64_t>(links_.size());
  const std::vector<RankBuffer> incoming = comm_.exchange(outgoing_, sources_);
  for (std::size_t k = 0; k < links_.size(); ++k) {
    const HaloLink& link = links_[k];
    const std::vector<std::byte>& bytes = incoming[k].bytes;
    std::size_t components = 0;
    for (Field f : fields) components += s.columns(f).size();
    if (bytes.size() != components * static_cast<std::size_t>(link.haloCount) * sizeof(double))
      throw std::runtime_error("halo exchange: rank " + std::to_string(link.rank) + " sent " +
                               std::to_string(bytes.size()) + " bytes, expected " +
                               std::to_string(components * static_cast<std::size_t>(link.haloCount) * sizeof(double)));
    std::size_t at = 0;
    for (Field f : fields)
      for (Eigen::ArrayXd& column : s.columns(f)) {
        std::memcpy(column.data() + link.haloBegin, bytes.data() + at,
                    static_cast<std::size_t>(link.haloCount) * sizeof(double));
        at += static_cast<std::size_t>(link.haloCount) * sizeof(double);
      }
  }
}

namespace {

/// For each cell of `grid`, the ranks owning a cell within `layers` cells of it (along every
/// axis; periodic axes wrap), ascending.
template <int D>
std::vector<std::vector<std::int32_t>> nearbyOwners(const CellGrid<D>& grid, std::span<const std::int32_t> owner,
                                                    int layers) {
  const std::int64_t n = grid.cellCount();
  std::vector<std::vector<std::int32_t>> near(static_cast<std::size_t>(n));
  std::array<std::int64_t, D> k{};
  for (std::int64_t c = 0; c < n; ++c) {
    std::vector<std::int32_t>& ranks = near[static_cast<std::size_t>(c)];
    std::array<int, D> o;
    o.fill(-layers);
    for (bool more = true; more;) {
      std::int64_t cell = 0, stride = 1;
      bool inside = true;
      for (int d = 0; d < D; ++d) {
        std::int64_t m = k[d] + o[d];
        if (grid.periodic[d]) m = ((m % grid.cells[d]) + grid.cells[d]) % grid.cells[d];
        else if (m < 0 || m >= grid.cells[d]) inside = false;
        cell += m * stride;
        stride *= grid.cells[d];
      }
      if (inside) ranks.push_back(owner[static_cast<std::size_t>(cell)]);
      more = false;
      for (int d = 0; d < D; ++d) {
        if (++o[d] <= layers) { more = true; break; }
        o[d] = -layers;
      }
    }
    std::sort(ranks.begin(), ranks.end());
    ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
    for (int d = 0; d < D && ++k[d] == grid.cells[d]; ++d) k[d] = 0;
  }
  return near;
}

}  // namespace

template <int D>
SceneDomain<D> domainOfScene(const ParticleStore<D>& scene, const CellGrid<D>& grid,
                             std::span<const std::int32_t> cellOwner, std::span<const std::int64_t> cellOfFluid,
                             int rank, int layers) {
  if (static_cast<Eigen::Index>(cellOfFluid.size()) != scene.nFluid || scene.nHalo != 0)
    throw std::invalid_argument("domainOfScene: one cell per fluid particle of a scene without a halo");
  const auto near = nearbyOwners(grid, cellOwner, layers);
  const auto ownerOf = [&](Eigen::Index i) { return cellOwner[static_cast<std::size_t>(cellOfFluid[static_cast<std::size_t>(i)])]; };
  const auto isNear = [&](Eigen::Index i, int r) {
    const auto& ranks = near[static_cast<std::size_t>(cellOfFluid[static_cast<std::size_t>(i)])];
    return std::binary_search(ranks.begin(), ranks.end(), r);
  };

  std::vector<Eigen::Index> rows;  // scene rows, in the domain's order
  for (Eigen::Index i = 0; i < scene.nFluid; ++i)
    if (ownerOf(i) == rank) rows.push_back(i);
  const auto nOwned = static_cast<Eigen::Index>(rows.size());
  SceneDomain<D> dom;
  for (const int q : haloRanks(grid, cellOwner, rank, layers)) {
    HaloLink link;
    link.rank = q;
    for (Eigen::Index k = 0; k < nOwned; ++k)
      if (isNear(rows[static_cast<std::size_t>(k)], q)) link.send.push_back(k);
    link.haloBegin = static_cast<Eigen::Index>(rows.size());
    for (Eigen::Index i = 0; i < scene.nFluid; ++i)
      if (ownerOf(i) == q && isNear(i, rank)) rows.push_back(i);
    link.haloCount = static_cast<Eigen::Index>(rows.size()) - link.haloBegin;
    dom.links.push_back(std::move(link));
  }
  dom.store = storeOfRows<D>(scene, rows, nOwned);
  return dom;
}

template <int D>
ParticleStore<D> storeOfRows(const ParticleStore<D>& from, std::span<const Eigen::Index> fluidRows, Eigen::Index nOwned) {
  std::vector<Eigen::Index> rows(fluidRows.begin(), fluidRows.end());
  for (Eigen::Index i = from.wallBegin(); i < from.size(); ++i) rows.push_back(i);
  ParticleStore<D> s;
  s.resize(static_cast<Eigen::Index>(fluidRows.size()), from.nWall, from.nDummy);
  s.nHalo = static_cast<Eigen::Index>(fluidRows.size()) - nOwned;
  for (const FieldInfo& f : kFields) {
    if (!from.isActive(f.field)) continue;
    if (!s.isActive(f.field)) s.activate(f.field);
    const auto src = from.columns(f.field);
    const auto dst = s.columns(f.field);
    for (std::size_t c = 0; c < src.size(); ++c)
      for (std::size_t k = 0; k < rows.size(); ++k) dst[c][static_cast<Eigen::Index>(k)] = src[c][rows[k]];
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    s.kind[k] = from.kind[static_cast<std::size_t>(rows[k])];
    s.id[k] = from.id[static_cast<std::size_t>(rows[k])];
  }
  s.nearestWall = from.nearestWall;  // relative to wallBegin(): the same walls in the same order
  return s;
}

template class HaloExchange<2>;
template class HaloExchange<3>;
template SceneDomain<2> domainOfScene<2>(const ParticleStore<2>&, const CellGrid<2>&, std::span<const std::int32_t>,
                                         std::span<const std::int64_t>, int, int);
template SceneDomain<3> domainOfScene<3>(const ParticleStore<3>&, const CellGrid<3>&, std::span<const std::int32_t>,
                                         std::span<const std::int64_t>, int, int);
template ParticleStore<2> storeOfRows<2>(const ParticleStore<2>&, std::span<const Eigen::Index>, Eigen::Index);
template ParticleStore<3> storeOfRows<3>(const ParticleStore<3>&, std::span<const Eigen::Index>, Eigen::Index);

}  // namespace sph
