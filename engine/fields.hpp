#pragma once
/// @file fields.hpp
/// @brief The field table: every per-particle double field, declared once.
///
/// Each row says what a field is: its name (the one used in `sph info`, the VTU and the
/// checkpoint), its shape (scalar, vector of D components, symmetric D x D tensor), its role in
/// the step, whether it is always allocated, and whether it is written to the VTU and the
/// checkpoint. The store's allocation, the integrator, the scheme's field report, the VTU writer,
/// the checkpoint and its comparison all iterate this table; none lists fields of its own.
///
/// Roles: an Evolved field is advanced by the integrator's half kicks from its `rate` (and, if it
/// has one, copied into its `predicted` field, the value the force passes see); a Drifted field
/// (the position) moves with the velocity; Rate, Predicted and Derived fields are written by the
/// passes; Constant fields (mass) keep their initial values.
///
/// To add a field: one enumerator in Field and one row in kFields (in the same order); a pass
/// or the scheme then activates it (ParticleStore::activate) and reads it with
/// ParticleStore::column(Field::...). Nothing else lists fields.
#include <array>
#include <cstdint>
#include <string_view>

namespace sph {

enum class Shape : std::uint8_t { Scalar, Vector, SymTensor };
enum class Role : std::uint8_t { Drifted, Evolved, Rate, Predicted, Derived, Constant };

/// The closed set of per-particle double fields, in table order. (The VTU writes its fields in
/// this order, so velocity, pressure, density and mass come first among those it writes.)
enum class Field : int {
  Position, Velocity, VelocityPred, Acceleration, Pressure, Density, DensityPred, DensityRate, Mass,
  Energy, EnergyRate, Stress, NoSlipVelocity, TransportAcceleration, TransportShift,
  PolymerStress, PolymerStressPred, PolymerStressRate, LogConformation, LogConformationPred,
  LogConformationRate, ArtificialStress, ColourGradient, SurfaceFlag, SurfaceNormal, Curvature, ContactLine, Count
};
inline constexpr int kFieldCount = static_cast<int>(Field::Count);
/// The most components a field has (the 3D symmetric tensor).
inline constexpr int kMaxComponents = 6;

struct FieldInfo {
  Field field;
  std::string_view name;
  Shape shape;
  Role role;
  bool optional;   ///< allocated only when the scheme activates it (zero length otherwise)
  bool vtu;        ///< written to each frame (Position: as the points)
  bool checkpoint; ///< written to the checkpoint (whatever the next step reads must be)
  std::string_view unit;
  Field rate = Field::Count;       ///< Evolved: its time derivative; Drifted: the velocity
  Field predicted = Field::Count;  ///< Evolved: the copy the passes see (Count: none)
  /// Evolved: also kicked at wall particles, whose value is then a boundary state the wall
  /// passes keep (the polymer's state: laws/oldroyd_b.hpp, laws/log_conformation.hpp). Otherwise
  /// fluid particles only.
  bool evolvedOnWalls = false;
};

inline constexpr std::array<FieldInfo, kFieldCount> kFields = {{
    // field                     name                      shape              role             opt    vtu    ckpt   unit
    {Field::Position,             "position",               Shape::Vector,    Role::Drifted,   false, true,  true,  "m", Field::Velocity},
    {Field::Velocity,             "velocity",               Shape::Vector,    Role::Evolved,   false, true,  true,  "m/s", Field::Acceleration, Field::VelocityPred},
    {Field::VelocityPred,         "velocity_pred",          Shape::Vector,    Role::Predicted, false, false, true,  "m/s"},
    {Field::Acceleration,         "acceleration",           Shape::Vector,    Role::Rate,      false, false, true,  "m/s^2"},
    {Field::Pressure,             "pressure",               Shape::Scalar,    Role::Derived,   false, true,  true,  "Pa"},
    {Field::Density,              "density",                Shape::Scalar,    Role::Evolved,   false, true,  true,  "kg/m^3", Field::DensityRate, Field::DensityPred},
    {Field::DensityPred,          "density_pred",           Shape::Scalar,    Role::Predicted, false, false, true,  "kg/m^3"},
    {Field::DensityRate,          "density_rate",           Shape::Scalar,    Role::Rate,      false, false, true,  "kg/m^3/s"},
    {Field::Mass,                 "mass",                   Shape::Scalar,    Role::Constant,  false, true,  true,  "kg"},
    {Field::Energy,               "energy",                 Shape::Scalar,    Role::Evolved,   true,  true,  true,  "J/kg", Field::EnergyRate},
    {Field::EnergyRate,           "energy_rate",            Shape::Scalar,    Role::Rate,      true,  false, true,  "W/kg"},
    {Field::Stress,               "stress",                 Shape::SymTensor, Role::Derived,   true,  false, true,  "Pa"},
    {Field::NoSlipVelocity,       "no_slip_velocity",       Shape::Vector,    Role::Derived,   true,  false, true,  "m/s"},
    {Field::TransportAcceleration,"transport_acceleration", Shape::Vector,    Role::Derived,   true,  false, true,  "m/s^2"},
    {Field::TransportShift,       "transport_shift",        Shape::Vector,    Role::Derived,   true,  true,  true,  "m/s"},
    {Field::PolymerStress,        "polymer_stress",         Shape::SymTensor, Role::Evolved,   true,  true,  true,  "Pa", Field::PolymerStressRate, Field::PolymerStressPred, true},
    {Field::PolymerStressPred,    "polymer_stress_pred",    Shape::SymTensor, Role::Predicted, true,  false, true,  "Pa"},
    {Field::PolymerStressRate,    "polymer_stress_rate",    Shape::SymTensor, Role::Rate,      true,  false, true,  "Pa/s"},
    {Field::LogConformation,      "log_conformation",       Shape::SymTensor, Role::Evolved,   true,  true,  true,  "1", Field::LogConformationRate, Field::LogConformationPred, true},
    {Field::LogConformationPred,  "log_conformation_pred",  Shape::SymTensor, Role::Predicted, true,  false, true,  "1"},
    {Field::LogConformationRate,  "log_conformation_rate",  Shape::SymTensor, Role::Rate,      true,  false, true,  "1/s"},
    {Field::ArtificialStress,     "artificial_stress",      Shape::SymTensor, Role::Derived,   true,  false, true,  "Pa m^6/kg^2"},
    {Field::ColourGradient,       "colour_gradient",        Shape::Vector,    Role::Derived,   true,  true, true,  "1/m"},
    {Field::SurfaceFlag,          "surface_flag",           Shape::Scalar,    Role::Derived,   true,  true,  true,  "1"},
    {Field::SurfaceNormal,        "surface_normal",         Shape::Vector,    Role::Derived,   true,  false, true,  "1"},
    {Field::Curvature,            "curvature",              Shape::Scalar,    Role::Derived,   true,  true,  true,  "1/m"},
    {Field::ContactLine,          "contact_line",           Shape::Scalar,    Role::Derived,   true,  true,  true,  "1"},
}};

constexpr const FieldInfo& fieldInfo(Field f) { return kFields[static_cast<int>(f)]; }

constexpr bool tableInOrder() {
  for (int f = 0; f < kFieldCount; ++f)
    if (static_cast<int>(kFields[f].field) != f) return false;
  return true;
}
static_assert(tableInOrder(), "kFields must list the fields in the order of enum Field");

/// Components of a field of this shape in D dimensions.
constexpr int components(Shape shape, int D) {
  switch (shape) {
    case Shape::Scalar: return 1;
    case Shape::Vector: return D;
    case Shape::SymTensor: return D * (D + 1) / 2;
  }
  return 0;
}
constexpr int components(Field f, int D) { return components(fieldInfo(f).shape, D); }

/// Packed index of component (a, b) of a symmetric tensor: the diagonal first, then xy (2D) or
/// xy, xz, yz (3D).
template <int D>
constexpr int symIndex(int a, int b) {
  if (a == b) return a;
  if constexpr (D == 2) {
    return 2;
  } else {
    return 2 + a + b;  // (0,1) -> 3, (0,2) -> 4, (1,2) -> 5
  }
}

}  // namespace sph
