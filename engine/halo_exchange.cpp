#include "engine/halo_exchange.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sph {

namespace {

/// The components of `fields` of `s`, field by field.
template <int D>
std::size_t componentCount(const ParticleStore<D>& s, std::span<const Field> fields) {
  std::size_t n = 0;
  for (Field f : fields) n += s.columns(f).size();
  return n;
}

/// Appends the rows `rows` of every component of `fields` (field by field, component by
/// component), and with `withIds` then their ids, to `bytes`.
template <int D>
void packRows(const ParticleStore<D>& s, std::span<const Eigen::Index> rows, std::span<const Field> fields,
              bool withIds, std::vector<std::byte>& bytes) {
  std::size_t at = bytes.size();
  bytes.resize(at + rows.size() * (componentCount(s, fields) + (withIds ? 1 : 0)) * sizeof(double));
  for (Field f : fields)
    for (const Eigen::ArrayXd& column : s.columns(f))
      for (const Eigen::Index i : rows) {
        std::memcpy(bytes.data() + at, &column[i], sizeof(double));
        at += sizeof(double);
      }
  if (withIds)
    for (const Eigen::Index i : rows) {
      std::memcpy(bytes.data() + at, &s.id[static_cast<std::size_t>(i)], sizeof(std::int64_t));
      at += sizeof(std::int64_t);
    }
}

/// How many rows `bytes` holds as packRows wrote them; std::runtime_error if not a whole number.
template <int D>
Eigen::Index rowsIn(const ParticleStore<D>& s, std::span<const std::byte> bytes, std::span<const Field> fields,
                    bool withIds, int fromRank) {
  const std::size_t perRow = (componentCount(s, fields) + (withIds ? 1 : 0)) * sizeof(double);
  if (perRow == 0) return 0;
  if (bytes.size() % perRow != 0)
    throw std::runtime_error("halo exchange: rank " + std::to_string(fromRank) + " sent " + std::to_string(bytes.size()) +
                             " bytes, not a whole number of " + std::to_string(perRow) + "-byte rows");
  return static_cast<Eigen::Index>(bytes.size() / perRow);
}

/// Writes `count` rows packed by packRows from `bytes` into the rows [begin, begin + count).
template <int D>
void unpackRows(ParticleStore<D>& s, std::span<const std::byte> bytes, Eigen::Index begin, Eigen::Index count,
                std::span<const Field> fields, bool withIds) {
  const auto n = static_cast<std::size_t>(count);
  std::size_t at = 0;
  for (Field f : fields)
    for (Eigen::ArrayXd& column : s.columns(f)) {
      std::memcpy(column.data() + begin, bytes.data() + at, n * sizeof(double));
      at += n * sizeof(double);
    }
  if (withIds) std::memcpy(s.id.data() + begin, bytes.data() + at, n * sizeof(std::int64_t));
}

/// Every field `s` holds, in the field table's order.
template <int D>
std::vector<Field> activeFields(const ParticleStore<D>& s) {
  std::vector<Field> fields;
  for (const FieldInfo& f : kFields)
    if (s.isActive(f.field)) fields.push_back(f.field);
  return fields;
}

}  // namespace

template <int D>
void HaloExchange<D>::exchange(ParticleStore<D>& s, std::span<const Field> fields) {
  outgoing_.resize(links_.size());
  sources_.resize(links_.size());
  for (std::size_t k = 0; k < links_.size(); ++k) {
    outgoing_[k].rank = sources_[k] = links_[k].rank;
    outgoing_[k].bytes.clear();
    packRows(s, links_[k].send, fields, false, outgoing_[k].bytes);
    bytesSent_ += static_cast<std::int64_t>(outgoing_[k].bytes.size());
  }
  messagesSent_ += static_cast<std::int64_t>(links_.size());
  const std::vector<RankBuffer> incoming = comm_.exchange(outgoing_, sources_);
  for (std::size_t k = 0; k < links_.size(); ++k) {
    const HaloLink& link = links_[k];
    if (rowsIn(s, incoming[k].bytes, fields, false, link.rank) != link.haloCount)
      throw std::runtime_error("halo exchange: rank " + std::to_string(link.rank) + " sent another number of rows than " +
                               std::to_string(link.haloCount));
    unpackRows(s, incoming[k].bytes, link.haloBegin, link.haloCount, fields, false);
  }
}

template <int D>
SceneDomain<D> domainOfScene(const ParticleStore<D>& scene, const DomainMap<D>& map, int rank) {
  if (scene.nHalo != 0) throw std::invalid_argument("domainOfScene: a scene without a halo");
  std::vector<std::int64_t> cellOf(static_cast<std::size_t>(scene.nFluid));
  for (Eigen::Index i = 0; i < scene.nFluid; ++i) cellOf[static_cast<std::size_t>(i)] = map.cellOf(scene, i);
  const auto ownerOf = [&](Eigen::Index i) { return map.ownerOf(cellOf[static_cast<std::size_t>(i)]); };
  const auto isNear = [&](Eigen::Index i, int r) { return map.nearRank(cellOf[static_cast<std::size_t>(i)], r); };

  std::vector<Eigen::Index> rows;  // scene rows, in the domain's order
  for (Eigen::Index i = 0; i < scene.nFluid; ++i)
    if (ownerOf(i) == rank) rows.push_back(i);
  const auto nOwned = static_cast<Eigen::Index>(rows.size());
  SceneDomain<D> dom;
  for (const int q : map.neighbourRanks(rank)) {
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

template <int D>
DomainMap<D>::DomainMap(const std::array<double, D>& lo_m, double edge_m, const CellGrid<D>& grid,
                        std::vector<std::int32_t> owner, int layers)
    : lo_m_(lo_m), edge_m_(edge_m), grid_(grid), owner_(std::move(owner)), layers_(layers) {
  if (static_cast<std::int64_t>(owner_.size()) != grid_.cellCount())
    throw std::invalid_argument("DomainMap: one owner per cell");
  near_ = ownersNear(grid_, std::span<const std::int32_t>(owner_), layers_);
  // A rank's neighbours: the other owners near any of its cells (haloRanks, for every rank at once).
  const int ranks = owner_.empty() ? 1 : 1 + *std::max_element(owner_.begin(), owner_.end());
  neighbours_.resize(static_cast<std::size_t>(ranks));
  for (std::size_t c = 0; c < near_.size(); ++c)
    for (const std::int32_t r : near_[c])
      if (r != owner_[c]) neighbours_[static_cast<std::size_t>(owner_[c])].push_back(r);
  for (std::vector<int>& n : neighbours_) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
}

template <int D>
std::int64_t DomainMap<D>::cellOf(const ParticleStore<D>& s, Eigen::Index i) const {
  std::int64_t cell = 0, stride = 1;
  for (int d = 0; d < D; ++d) {
    const auto k = static_cast<std::int64_t>(std::floor((s.x()[d][i] - lo_m_[d]) / edge_m_));
    cell += std::clamp<std::int64_t>(k, 0, grid_.cells[d] - 1) * stride;
    stride *= grid_.cells[d];
  }
  return cell;
}

template <int D>
bool DomainMap<D>::nearRank(std::int64_t cell, int r) const {
  const auto& ranks = near_[static_cast<std::size_t>(cell)];
  return std::binary_search(ranks.begin(), ranks.end(), r);
}

template <int D>
SceneDomain<D> redistribute(const ParticleStore<D>& s, const DomainMap<D>& map, const Communicator& comm,
                            Redistribution* moved) {
  const int rank = comm.rank();
  const std::vector<int>& neighbours = map.neighbourRanks(rank);
  const std::vector<Field> all = activeFields(s);
  std::int64_t bytesSent = 0;

  // Migration: the owned particles whose cell a neighbour rank owns, with every field and id.
  std::vector<Eigen::Index> stay;
  std::vector<std::vector<Eigen::Index>> leave(neighbours.size());
  std::string tooFar;  // the first particle that moved beyond the neighbour ranks' cells
  for (Eigen::Index i = 0; i < s.nOwned(); ++i) {
    const int to = map.ownerOf(map.cellOf(s, i));
    if (to == rank) {
      stay.push_back(i);
      continue;
    }
    const auto at = std::find(neighbours.begin(), neighbours.end(), to);
    if (at == neighbours.end()) {
      if (tooFar.empty())
        tooFar = "redistribute: particle id " + std::to_string(s.id[static_cast<std::size_t>(i)]) + " on rank " +
                 std::to_string(rank) + " moved into rank " + std::to_string(to) + "'s cells, which are not next to its own";
      continue;
    }
    leave[static_cast<std::size_t>(at - neighbours.begin())].push_back(i);
  }
  // Every rank stops, not only the one that found it (the others would wait in the exchange).
  if (comm.anyOf(!tooFar.empty()))
    throw std::runtime_error(tooFar.empty() ? "redistribute: a particle on another rank moved beyond that rank's neighbours"
                                            : tooFar);
  std::vector<RankBuffer> out(neighbours.size());
  for (std::size_t k = 0; k < neighbours.size(); ++k) {
    out[k].rank = neighbours[k];
    packRows(s, leave[k], all, true, out[k].bytes);
    bytesSent += static_cast<std::int64_t>(out[k].bytes.size());
  }
  const std::vector<RankBuffer> arrivals = comm.exchange(out, neighbours);

  // The new owned particles: those staying, then the arrivals (room made as a halo, then owned).
  SceneDomain<D> dom;
  ParticleStore<D>& next = dom.store;
  next = storeOfRows<D>(s, stay, static_cast<Eigen::Index>(stay.size()));
  Eigen::Index arriving = 0;
  for (std::size_t k = 0; k < neighbours.size(); ++k) arriving += rowsIn(s, arrivals[k].bytes, all, true, neighbours[k]);
  next.resizeHalo(arriving);
  Eigen::Index at = static_cast<Eigen::Index>(stay.size());
  for (std::size_t k = 0; k < neighbours.size(); ++k) {
    const Eigen::Index n = rowsIn(s, arrivals[k].bytes, all, true, neighbours[k]);
    unpackRows(next, arrivals[k].bytes, at, n, all, true);
    at += n;
  }
  next.nHalo = 0;

  // The new halo: each neighbour's owned particles in a cell within the map's layers of ours.
  for (std::size_t k = 0; k < neighbours.size(); ++k) {
    out[k].bytes.clear();
    HaloLink link;
    link.rank = neighbours[k];
    for (Eigen::Index i = 0; i < next.nOwned(); ++i)
      if (map.nearRank(map.cellOf(next, i), neighbours[k])) link.send.push_back(i);
    packRows(next, link.send, all, true, out[k].bytes);
    bytesSent += static_cast<std::int64_t>(out[k].bytes.size());
    dom.links.push_back(std::move(link));
  }
  const std::vector<RankBuffer> halo = comm.exchange(out, neighbours);
  Eigen::Index haloCount = 0;
  for (std::size_t k = 0; k < neighbours.size(); ++k) haloCount += rowsIn(s, halo[k].bytes, all, true, neighbours[k]);
  const Eigen::Index owned = next.nOwned();
  next.resizeHalo(haloCount);
  at = owned;
  for (std::size_t k = 0; k < neighbours.size(); ++k) {
    HaloLink& link = dom.links[k];
    link.haloBegin = at;
    link.haloCount = rowsIn(s, halo[k].bytes, all, true, neighbours[k]);
    unpackRows(next, halo[k].bytes, at, link.haloCount, all, true);
    at += link.haloCount;
  }
  if (moved) {
    moved->migrated = 0;
    for (const auto& l : leave) moved->migrated += static_cast<std::int64_t>(l.size());
    moved->bytesSent = bytesSent;
  }
  return dom;
}

template class HaloExchange<2>;
template class HaloExchange<3>;
template class DomainMap<2>;
template class DomainMap<3>;
template SceneDomain<2> redistribute<2>(const ParticleStore<2>&, const DomainMap<2>&, const Communicator&, Redistribution*);
template SceneDomain<3> redistribute<3>(const ParticleStore<3>&, const DomainMap<3>&, const Communicator&, Redistribution*);
template SceneDomain<2> domainOfScene<2>(const ParticleStore<2>&, const DomainMap<2>&, int);
template SceneDomain<3> domainOfScene<3>(const ParticleStore<3>&, const DomainMap<3>&, int);
template ParticleStore<2> storeOfRows<2>(const ParticleStore<2>&, std::span<const Eigen::Index>, Eigen::Index);
template ParticleStore<3> storeOfRows<3>(const ParticleStore<3>&, std::span<const Eigen::Index>, Eigen::Index);

}  // namespace sph
