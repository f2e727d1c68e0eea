#pragma once
/// @file particle_store.hpp
/// @brief Structure-of-arrays particle store: one contiguous Eigen array per field and component.
///
/// The fields are those of the field table (fields.hpp), one Eigen array per component.
/// Particles are kept in three contiguous ranges: fluid [0, nFluid), wall [nFluid, nFluid+nWall),
/// dummy [nFluid+nWall, size). `id` is stable across removal and reordering, so output stays
/// comparable. Optional fields (energy, stress) have zero length unless activated.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "engine/fields.hpp"

namespace sph {

/// Entry i of a symmetric-tensor field packed by symIndex (one column per component) as a D x D
/// matrix: the one unpacking the laws, passes and writers share.
template <int D, class Columns>
Eigen::Matrix<double, D, D> symmetricAt(const Columns& columns, Eigen::Index i) {
  Eigen::Matrix<double, D, D> m;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) m(a, b) = columns[static_cast<std::size_t>(symIndex<D>(a, b))][i];
  return m;
}

enum class Kind : std::uint8_t { Fluid = 0, Wall = 1, Dummy = 2 };

/// A contiguous range of particle indices [begin, end).
struct ParticleRange {
  Eigen::Index begin = 0, end = 0;
  bool contains(Eigen::Index i) const { return i >= begin && i < end; }
  Eigen::Index size() const { return end - begin; }
};

template <int D>
struct ParticleStore {
  static_assert(D == 2 || D == 3);
  static constexpr int kDim = D;
  /// Independent components of a symmetric tensor (symIndex): xx, yy, xy (2D); xx, yy, zz, xy, xz, yz (3D).
  static constexpr int kStressComponents = D * (D + 1) / 2;
  using Array = Eigen::ArrayXd;
  /// A field's component arrays; scalars are one Array.
  template <Field F>
  using ColumnsOf = std::conditional_t<fieldInfo(F).shape == Shape::Scalar, Array&,
                                       std::span<Array, static_cast<std::size_t>(components(F, D))>>;
  template <Field F>
  using ConstColumnsOf = std::conditional_t<fieldInfo(F).shape == Shape::Scalar, const Array&,
                                            std::span<const Array, static_cast<std::size_t>(components(F, D))>>;

  /// The component arrays of field F (fields.hpp), e.g. column<Field::Stress>()[symIndex<D>(0, 1)][i].
  template <Field F>
  ColumnsOf<F> column() {
    auto& c = columns_[static_cast<int>(F)];
    if constexpr (fieldInfo(F).shape == Shape::Scalar) return c[0];
    else return ColumnsOf<F>(c.data(), static_cast<std::size_t>(components(F, D)));
  }
  template <Field F>
  ConstColumnsOf<F> column() const {
    const auto& c = columns_[static_cast<int>(F)];
    if constexpr (fieldInfo(F).shape == Shape::Scalar) return c[0];
    else return ConstColumnsOf<F>(c.data(), static_cast<std::size_t>(components(F, D)));
  }
  /// The component arrays of any field, for code that iterates the field table.
  std::span<Array> columns(Field f) {
    return {columns_[static_cast<int>(f)].data(), static_cast<std::size_t>(components(f, D))};
  }
  std::span<const Array> columns(Field f) const {
    return {columns_[static_cast<int>(f)].data(), static_cast<std::size_t>(components(f, D))};
  }

  // The fields the passes read and write, by the names of the paper's equations.
  auto x() { return column<Field::Position>(); }                 ///< position (m)
  auto x() const { return column<Field::Position>(); }
  auto v() { return column<Field::Velocity>(); }                 ///< velocity (m/s): v_n, or v_{n+1/2} inside a step
  auto v() const { return column<Field::Velocity>(); }
  auto vPred() { return column<Field::VelocityPred>(); }         ///< velocity the force passes see: predicted v_{n+1}
  auto vPred() const { return column<Field::VelocityPred>(); }
  auto dvdt() { return column<Field::Acceleration>(); }          ///< acceleration (m/s^2)
  auto dvdt() const { return column<Field::Acceleration>(); }
  Array& rho() { return column<Field::Density>(); }              ///< density (kg/m^3), advanced state
  const Array& rho() const { return column<Field::Density>(); }
  Array& rhoPred() { return column<Field::DensityPred>(); }      ///< density the passes see (kg/m^3)
  const Array& rhoPred() const { return column<Field::DensityPred>(); }
  Array& drhodt() { return column<Field::DensityRate>(); }       ///< density rate (kg/m^3/s)
  const Array& drhodt() const { return column<Field::DensityRate>(); }
  Array& p() { return column<Field::Pressure>(); }               ///< pressure (Pa), from rhoPred (fluid) or the wall pass
  const Array& p() const { return column<Field::Pressure>(); }
  Array& m() { return column<Field::Mass>(); }                   ///< mass (kg)
  const Array& m() const { return column<Field::Mass>(); }
  Array& e() { return column<Field::Energy>(); }                 ///< specific internal energy (J/kg); optional
  const Array& e() const { return column<Field::Energy>(); }
  Array& dedt() { return column<Field::EnergyRate>(); }          ///< its rate (W/kg); optional
  const Array& dedt() const { return column<Field::EnergyRate>(); }
  /// The extra stress the momentum equation sees (Pa), packed by symIndex; optional: the law's
  /// tau_s = eta (L + L^T), plus tau_p with the Oldroyd-B law.
  auto tau() { return column<Field::Stress>(); }
  auto tau() const { return column<Field::Stress>(); }
  /// Velocity the Laplacian viscosity sees (m/s): vPred for fluid, the no-slip mirror
  /// 2 v_wall - v~ for wall and dummy particles (wall_velocity.hpp); optional.
  auto vNoSlip() { return column<Field::NoSlipVelocity>(); }
  auto vNoSlip() const { return column<Field::NoSlipVelocity>(); }
  /// Transport-velocity formulation (optional, numerics.transport_velocity): the background-pressure
  /// acceleration -grad p_b / rho (m/s^2) of the last force evaluation, and the shift dv = v~ - v
  /// (m/s) of the current drift (dt/2 times it; zero for walls and dummies).
  auto aTransport() { return column<Field::TransportAcceleration>(); }
  auto aTransport() const { return column<Field::TransportAcceleration>(); }
  auto vShift() { return column<Field::TransportShift>(); }
  auto vShift() const { return column<Field::TransportShift>(); }
  /// Oldroyd-B polymer stress tau_p (Pa, packed by symIndex; optional, physics.polymer_viscosity > 0):
  /// the advanced state, the predicted copy the passes see, and its rate. Kept at wall particles too.
  auto tauP() { return column<Field::PolymerStress>(); }
  auto tauP() const { return column<Field::PolymerStress>(); }
  auto tauPPred() { return column<Field::PolymerStressPred>(); }
  auto tauPPred() const { return column<Field::PolymerStressPred>(); }
  auto dtauPdt() { return column<Field::PolymerStressRate>(); }
  auto dtauPdt() const { return column<Field::PolymerStressRate>(); }
  /// The polymer's log-conformation Psi = log c, c = I + (lambda / eta_p) tau_p (dimensionless,
  /// packed by symIndex; optional, physics.polymer_form = "log_conformation", which then carries it
  /// instead of tau_p): the advanced state, the predicted copy the passes see, and its rate (1/s).
  auto psi() { return column<Field::LogConformation>(); }
  auto psi() const { return column<Field::LogConformation>(); }
  auto psiPred() { return column<Field::LogConformationPred>(); }
  auto psiPred() const { return column<Field::LogConformationPred>(); }
  auto dpsidt() { return column<Field::LogConformationRate>(); }
  auto dpsidt() const { return column<Field::LogConformationRate>(); }

  std::vector<Kind> kind;
  std::vector<std::int64_t> id;
  /// For each dummy particle (in order), the index of its nearest wall particle, counted from wallBegin().
  std::vector<std::int32_t> nearestWall;

  Eigen::Index nFluid = 0, nWall = 0, nDummy = 0;
  /// Halo fluid particles: the last nHalo of the fluid range, copies of another domain's particles
  /// within reach of this one's (a distributed run, issue 20). They are fluid neighbours like any
  /// other, but no neighbour pass updates them and no reduction counts them: owned() excludes
  /// them. (A pass that derives a field from the particle's own fields alone, the EOS, runs over
  /// fluid(): the halo then needs no exchange of that field.) 0 in a single process.
  Eigen::Index nHalo = 0;

  Eigen::Index size() const { return nFluid + nWall + nDummy; }
  Eigen::Index fluidEnd() const { return nFluid; }
  Eigen::Index wallBegin() const { return nFluid; }
  Eigen::Index wallEnd() const { return nFluid + nWall; }
  Eigen::Index dummyBegin() const { return nFluid + nWall; }
  /// The particles of each kind. Fluid neighbours are those in fluid() (owned and halo); a pass
  /// updates the particles of its own range, owned() for the fluid.
  ParticleRange fluid() const { return {0, nFluid}; }
  /// The fluid particles this process advances: fluid() without the halo at its end. Every fluid
  /// pass, the integrator and every reduction take this range, so that halo particles come in
  /// without touching them.
  ParticleRange owned() const { return {0, nFluid - nHalo}; }
  Eigen::Index nOwned() const { return nFluid - nHalo; }
  ParticleRange walls() const { return {nFluid, nFluid + nWall}; }
  ParticleRange dummies() const { return {nFluid + nWall, nFluid + nWall + nDummy}; }
  /// Walls and dummies together: the boundary particles.
  ParticleRange boundary() const { return {nFluid, nFluid + nWall + nDummy}; }

  bool isActive(Field f) const { return active_[static_cast<int>(f)]; }
  /// Allocate an optional field for the current size, zero-filled.
  void activate(Field f);

  /// Allocate the given counts, zero-filled, kinds set by range and id = index.
  /// (Bulk set-up: appending one by one costs a reallocation per particle.)
  void resize(Eigen::Index fluid, Eigen::Index wall, Eigen::Index dummy);

  /// Add one particle; ranges must be filled in order fluid, wall, dummy.
  Eigen::Index append(Kind k, const std::array<double, D>& pos, const std::array<double, D>& vel,
                      double mass_kg, double rho_kgm3, std::int64_t particleId);

  /// Make room for `count` halo particles at the end of the fluid range (zero-filled, id -1),
  /// dropping the previous halo; owned, wall and dummy particles keep their values and order.
  /// The halo exchange then fills the fields its passes read.
  void resizeHalo(Eigen::Index count);

  /// Remove owned fluid particles at the given (any order) indices, keeping the order of the rest.
  void removeFluid(std::vector<Eigen::Index> indices);

  /// Reorder the owned fluid particles by `order` (new position k holds old particle order[k]).
  void permuteFluid(const std::vector<Eigen::Index>& order);

  /// Names of the allocated fields: the table's (fields.hpp) in its order, then kind, id and, with
  /// walls, nearest_wall.
  std::vector<std::string> fieldNames() const;

  /// Bytes held by allocated per-particle arrays (capacity not counted).
  std::size_t bytesAllocated() const;

 private:
  template <class Fn> void forEachArray(Fn&& fn);
  static constexpr std::array<bool, kFieldCount> alwaysActive() {
    std::array<bool, kFieldCount> a{};
    for (int f = 0; f < kFieldCount; ++f) a[f] = !kFields[f].optional;
    return a;
  }
  std::array<std::array<Array, kMaxComponents>, kFieldCount> columns_;
  std::array<bool, kFieldCount> active_ = alwaysActive();
};

extern template struct ParticleStore<2>;
extern template struct ParticleStore<3>;

}  // namespace sph
