#pragma once
/// @file halo_exchange.hpp
/// @brief A domain's halo traffic (issue 20): for each neighbour rank, the owned particles whose
/// copies it keeps (sent) and the rows of this store's halo that hold its particles (received),
/// and the exchange of named fields between them through the Communicator. Which fields, and
/// when, the step table says (StepPass::haloReads; Simulation::setHaloExchange).
///
/// And the split of a scene every rank holds whole (the start of a run) into rank r's domain: its
/// own fluid particles, then its halo, grouped by owner rank, then every wall and dummy particle.
/// The links are computed alike on every rank from the same scene and cell owners, so that what
/// r sends to q is, row for row, what q expects from r.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/communicator.hpp"
#include "engine/decomposition.hpp"
#include "engine/fields.hpp"
#include "engine/particle_store.hpp"

namespace sph {

/// One neighbour rank's part of a domain's halo traffic.
struct HaloLink {
  int rank = 0;
  std::vector<Eigen::Index> send;  ///< owned rows whose copies `rank` keeps, in the order it keeps them
  Eigen::Index haloBegin = 0;      ///< the rows [haloBegin, haloBegin + haloCount) hold `rank`'s particles
  Eigen::Index haloCount = 0;
};

/// Brings fields of a store's halo particles up to date from their owners.
template <int D>
class HaloExchange {
 public:
  HaloExchange(Communicator comm, std::vector<HaloLink> links) : comm_(comm), links_(std::move(links)) {}

  /// Sends each link's `send` rows of `fields` (every component, in the order given) and writes
  /// what each link's rank sends into its halo rows. Every rank must call it with the same fields
  /// at the same point (the step table is the same on every rank).
  void exchange(ParticleStore<D>& s, std::span<const Field> fields);

  const std::vector<HaloLink>& links() const { return links_; }
  /// Bytes and messages this rank has sent so far (for the cost of the exchange).
  std::int64_t bytesSent() const { return bytesSent_; }
  std::int64_t messagesSent() const { return messagesSent_; }

 private:
  Communicator comm_;
  std::vector<HaloLink> links_;
  std::vector<RankBuffer> outgoing_;  ///< reused: no allocation once warm
  std::vector<int> sources_;
  std::int64_t bytesSent_ = 0, messagesSent_ = 0;
};

/// A store of `from`'s fluid particles `fluidRows` (the first `nOwned` of them owned, the rest
/// the halo), then every wall and dummy particle of `from` in order, with every active field,
/// kind and id copied.
template <int D>
ParticleStore<D> storeOfRows(const ParticleStore<D>& from, std::span<const Eigen::Index> fluidRows, Eigen::Index nOwned);

/// Rank `rank`'s domain of `scene`, and its halo links.
template <int D>
struct SceneDomain {
  ParticleStore<D> store;
  std::vector<HaloLink> links;
};

/// The cell grid every rank shares and the owner of each of its cells: where a particle
/// belongs, and which ranks keep a copy of it (those owning a cell within `layers` cells of its
/// own). Built alike on every rank.
template <int D>
class DomainMap {
 public:
  /// `lo_m`: the grid's lower corner; `edge_m`: its cells' edge; `owner`: per cell of `grid`.
  DomainMap(const std::array<double, D>& lo_m, double edge_m, const CellGrid<D>& grid,
            std::vector<std::int32_t> owner, int layers);
  /// The cell of particle i of `s` (a position outside the grid counts in the nearest cell).
  std::int64_t cellOf(const ParticleStore<D>& s, Eigen::Index i) const;
  int ownerOf(std::int64_t cell) const { return owner_[static_cast<std::size_t>(cell)]; }
  /// Whether rank r owns a cell within `layers` cells of `cell` (so keeps a copy of its particles).
  bool nearRank(std::int64_t cell, int r) const;
  /// The ranks other than `rank` that own a cell within `layers` cells of one `rank` owns.
  const std::vector<int>& neighbourRanks(int rank) const { return neighbours_[static_cast<std::size_t>(rank)]; }
  const CellGrid<D>& grid() const { return grid_; }
  std::span<const std::int32_t> owner() const { return owner_; }
  int layers() const { return layers_; }

 private:
  std::array<double, D> lo_m_;
  double edge_m_;
  CellGrid<D> grid_;
  std::vector<std::int32_t> owner_;
  int layers_;
  std::vector<std::vector<std::int32_t>> near_;  ///< per cell, the owners within `layers`, ascending
  std::vector<std::vector<int>> neighbours_;     ///< per rank
};

/// Splits `scene` (held whole by every rank) by the owner of each fluid particle's cell in `map`:
/// rank `rank` keeps its own fluid particles (in scene order), then as its halo every other
/// rank's fluid particles in a cell within the map's layers of one it owns (by owner rank, each in
/// scene order), then every wall and dummy particle (replicated: walls do not move). Links go to
/// the map's neighbour ranks, so that they match across the ranks (a link may be empty).
template <int D>
SceneDomain<D> domainOfScene(const ParticleStore<D>& scene, const DomainMap<D>& map, int rank);

/// What a redistribution moved.
struct Redistribution {
  std::int64_t migrated = 0;  ///< owned particles this rank sent to another
  std::int64_t bytesSent = 0;
};

/// A new domain for this rank from its current one (owned particles, halo, walls): every owned
/// particle whose cell another rank owns migrates there with all its fields and its id; the ranks'
/// own particles are then those staying (in order) and those arriving (by source rank, in the
/// sender's order); the new halo is every other rank's owned particles in a cell within the
/// map's layers of one this rank owns, with every field (links as domainOfScene's). A particle
/// may only migrate to a neighbour rank: otherwise every rank throws std::runtime_error (the one
/// that found it naming the particle), none is left waiting. Every rank must call it at the same
/// step.
template <int D>
SceneDomain<D> redistribute(const ParticleStore<D>& s, const DomainMap<D>& map, const Communicator& comm,
                            Redistribution* moved = nullptr);

extern template class HaloExchange<2>;
extern template class HaloExchange<3>;
extern template class DomainMap<2>;
extern template class DomainMap<3>;

}  // namespace sph
