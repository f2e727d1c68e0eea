/// @file case_schema.cpp
/// @brief The case schema: one reader per section, then the [[fluid]] and [[wall]] entries with
/// their per-shape keys, and the cross-field rules. Every check adds to one problem list; nothing
/// stops at the first error, so the user can fix the whole file in one go (style guide section 7).
#include "io/case_schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <utility>

namespace sph::io {

namespace {

constexpr const char* kAxisNames[3] = {"x", "y", "z"};

// ---------------------------------------------------------------------------------------------
// Small vector helpers (2D vectors carry a zero third component, so 3D formulas serve both).

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

constexpr double kPerpendicularTolerance = 1e-6;  // |cos| between the vectors, relative

bool perpendicular(const Vec3& a, const Vec3& b) {
  return std::abs(dot(a, b)) <= kPerpendicularTolerance * norm(a) * norm(b);
}

// ---------------------------------------------------------------------------------------------
// The keys of each shape of a [[fluid]] or [[wall]] entry. Shape k is Kind(k), and the same
// order lists the "shape" choices in messages.

enum class FluidKind { Box, Disc, Sphere };

const std::vector<std::string_view> kBallGeometry = {"shape", "centre", "radius", "radius_margin"};
const std::vector<std::string_view> kBallOther = {"velocity", "velocity_gradient", "position_jitter"};

const ShapeKeys kFluidShapes[] = {
    {"box",
     {"shape", "min", "max"},
     {"velocity", "velocity_gradient", "taylor_green_amplitude", "hydrostatic", "position_jitter"}},
    {"disc", kBallGeometry, kBallOther},
    {"sphere", kBallGeometry, kBallOther},
};

enum class WallKind { Segment, Rectangle, Box };

const ShapeKeys kWallShapes[] = {
    {"segment", {"shape", "from", "to", "normal"}, {"layers", "velocity"}},
    {"rectangle", {"shape", "origin", "edge_u", "edge_v", "normal"}, {"layers", "velocity"}},
    {"box", {"shape", "min", "max", "open"}, {"layers"}},
};

/// The keys of the entry's shape, or nullptr when its shape is broken.
template <class Kind>
const ShapeKeys* shapeOf(std::span<const ShapeKeys> shapes, std::optional<Kind> kind) {
  return kind ? &shapes[static_cast<std::size_t>(*kind)] : nullptr;
}

// ---------------------------------------------------------------------------------------------
// The whole case.

/// Reads and checks every section into `out`, appending one line per problem.
class CaseValidator {
 public:
  CaseValidator(CaseFile& out, Problems& problems) : out_(out), problems_(problems) {}

  void run(const toml::table& root) {
    TableReader r(root, "", problems_);
    // Order matters: dimension, spacing, time and domain feed the later cross-checks.
    readCase(section(r, "case"));
    readPhysics(section(r, "physics"));
    readNumerics(section(r, "numerics"));
    readTime(section(r, "time"));
    readDomain(section(r, "domain"));
    readOutput(section(r, "output"));
    readBoundary(section(r, "boundary"));
    readHealth(section(r, "health"));
    readFluids(r);
    readWalls(r);
    checkSlipLength();
    checkContactAngle();
    r.reportUnknown();
  }

 private:
  Settings& settings() { return out_.settings; }

  /// A slip length needs what it acts through: walls, and a viscosity (passes/wall_slip.hpp for
  /// the stress form, wall_velocity.hpp for the Laplacian one).
  void checkSlipLength() {
    const PhysicsSettings& p = settings().physics;
    if (p.slipLength_m <= 0.0) return;
    const std::string key = fmt::format("boundary.slip_length = {} m", plain(p.slipLength_m));
    if (settings().walls.empty())
      problems_.push_back(fmt::format("{}: the case has no [[wall]] to slip on", key));
    else if (p.viscosity_Pas <= 0.0)
      problems_.push_back(fmt::format("{}: needs physics.viscosity > 0 (an inviscid fluid slips anyway)", key));
  }

  /// A contact angle needs a wall to meet and the surface tension whose normal it turns
  /// (passes/contact_angle.hpp).
  void checkContactAngle() {
    const PhysicsSettings& p = settings().physics;
    if (!p.contactAngle_deg) return;
    const std::string key = fmt::format("boundary.contact_angle = {} degrees", plain(*p.contactAngle_deg));
    if (settings().walls.empty())
      problems_.push_back(fmt::format("{}: the case has no [[wall]] for the fluid to meet", key));
    if (p.surfaceTension_Nm <= 0.0)
      problems_.push_back(fmt::format("{}: needs physics.surface_tension > 0 (the angle is imposed on the "
                                      "surface-tension force's normal)", key));
    else if (p.surfaceTensionModel != SurfaceTensionModel::Csf)
      problems_.push_back(fmt::format("{}: needs physics.surface_tension_model = \"csf\" (the cohesion has no "
                                      "surface normal to turn)", key));
  }

  /// A top-level section; an absent or broken one reads as empty so its keys still get checked.
  const toml::table& section(TableReader& root, std::string_view name) {
    static const toml::table kEmpty;
    const toml::node* n = root.get(name);
    if (!n) return kEmpty;
    if (const auto* t = n->as_table()) return *t;
    root.fail(name, "", fmt::format("must be a table, written [{}]", name));
    return kEmpty;
  }

  void readCase(const toml::table& t) {
    TableReader r(t, "case", problems_);
    if (auto name = r.string("name", Need::Required)) {
      const bool ok = !name->empty() && std::all_of(name->begin(), name->end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '-';
      });
      if (ok) {
        out_.name = *name;
      } else {
        r.fail("name", "",
               "must be non-empty and use only letters, digits, _ and - (it names output files)");
      }
    }
    if (auto d = r.integer("dimension", Need::Required, "the integer 2 or 3")) {
      if (*d == 2 || *d == 3) {
        dim_ = static_cast<int>(*d);
        settings().dimension = *dim_;
      } else {
        r.fail("dimension", "", "must be 2 or 3");
      }
    }
    if (auto v = r.number("reference_time", "s", Need::Optional, kPositive)) {
      out_.referenceTime_s = *v;
    }
    if (auto v = r.number("reference_length", "m", Need::Optional, kPositive)) {
      out_.referenceLength_m = *v;
    }
    r.reportUnknown();
  }

  void readPhysics(const toml::table& t) {
    TableReader r(t, "physics", problems_);
    PhysicsSettings& p = settings().physics;
    if (auto v = r.number("density", "kg/m^3", Need::Required, kPositive)) p.density_kgm3 = *v;
    if (auto v = r.number("sound_speed", "m/s", Need::Required, kPositive)) p.soundSpeed_ms = *v;
    p.gamma = r.number("gamma", "", Need::Optional, kPositive).value_or(7.0);
    p.backgroundPressure_Pa =
        r.number("background_pressure", "Pa", Need::Optional, kNonNegative).value_or(0.0);
    p.viscosity_Pas = r.number("viscosity", "Pa s", Need::Optional, kNonNegative).value_or(0.0);
    p.viscousForm = r.choice<ViscousForm>("viscous_form",
                                          {{"stress_tensor", ViscousForm::StressTensor},
                                           {"laplacian", ViscousForm::Laplacian}},
                                          Need::Optional)
                        .value_or(ViscousForm::StressTensor);
    p.polymerViscosity_Pas = r.number("polymer_viscosity", "Pa s", Need::Optional, kNonNegative).value_or(0.0);
    const auto lambda = r.number("relaxation_time", "s", Need::Optional, kPositive);
    const auto form = r.choice<PolymerForm>("polymer_form",
                                            {{"stress", PolymerForm::Stress},
                                             {"log_conformation", PolymerForm::LogConformation}},
                                            Need::Optional);
    if (p.polymerViscosity_Pas > 0.0) {
      p.polymerForm = form.value_or(PolymerForm::Stress);
      if (!lambda)
        r.fail("polymer_viscosity", "Pa s", "needs physics.relaxation_time (s, > 0): the polymer's relaxation time");
      else
        p.relaxationTime_s = *lambda;
      if (p.viscousForm != ViscousForm::StressTensor)
        r.fail("polymer_viscosity", "Pa s",
               "needs physics.viscous_form = \"stress_tensor\": the polymer stress enters through the stress tensor");
    } else {
      if (lambda) r.fail("relaxation_time", "s", "only applies with physics.polymer_viscosity > 0 (an Oldroyd-B fluid)");
      // (A value that is not a form name is reported by choice() already.)
      if (form) r.fail("polymer_form", "", "only applies with physics.polymer_viscosity > 0 (an Oldroyd-B fluid)");
    }
    p.gravity_ms2 = r.vector("gravity", "m/s^2", dim_, Need::Optional).value_or(Vec3{0, 0, 0});
    p.avAlpha = r.number("av_alpha", "", Need::Optional, kNonNegative).value_or(0.0);
    p.avBeta = r.number("av_beta", "", Need::Optional, kNonNegative).value_or(0.0);
    p.computeEnergy = r.boolean("energy").value_or(true);
    // Molteni & Colagrossi's delta is about 0.1; above 1 the diffusion dominates the continuity equation.
    p.densityDiffusion = r.number("density_diffusion", "", Need::Optional, inClosedRange(0.0, 1.0)).value_or(0.0);
    p.surfaceTension_Nm = r.number("surface_tension", "N/m", Need::Optional, kNonNegative).value_or(0.0);
    const auto model = r.choice<SurfaceTensionModel>("surface_tension_model",
                                                     {{"csf", SurfaceTensionModel::Csf},
                                                      {"cohesion", SurfaceTensionModel::Cohesion}},
                                                     Need::Optional);
    p.surfaceTensionModel = model.value_or(SurfaceTensionModel::Csf);
    if (model && !(p.surfaceTension_Nm > 0.0))
      r.fail("surface_tension_model", "", "only applies with physics.surface_tension > 0");
    r.reportUnknown();
  }

  void readNumerics(const toml::table& t) {
    TableReader r(t, "numerics", problems_);
    NumericsSettings& n = settings().numerics;
    spacing_ = r.number("spacing", "m", Need::Required, kPositive);
    if (spacing_) n.spacing_m = *spacing_;
    n.kernel = r.choice<KernelType>("kernel",
                                    {{"cubic_spline", KernelType::CubicSpline},
                                     {"wendland_c2", KernelType::WendlandC2}},
                                    Need::Optional)
                   .value_or(KernelType::CubicSpline);
    n.smoothingRatio =
        r.number("smoothing_ratio", "", Need::Optional, inClosedRange(1.0, 2.5)).value_or(1.3);
    n.gradientCorrection = r.boolean("gradient_correction").value_or(false);
    n.particleShifting =
        r.number("particle_shifting", "", Need::Optional, inClosedRange(0.0, 10.0)).value_or(0.0);
    // Gray, Monaghan & Swift use 0.2-0.3; above 1 the repulsion outweighs the stress it answers.
    n.artificialStress = r.number("artificial_stress", "", Need::Optional, inClosedRange(0.0, 1.0)).value_or(0.0);
    if (n.artificialStress > 0.0 && settings().physics.viscousForm != ViscousForm::StressTensor)
      r.fail("artificial_stress", "", "needs physics.viscous_form = \"stress_tensor\" (it acts in the stress form's pair term)");
    n.transportVelocity = r.boolean("transport_velocity").value_or(false);
    n.transportBackgroundPressure_Pa =
        r.number("transport_background_pressure", "Pa", Need::Optional, kPositive);
    n.neighbourSkin_dx = r.number("neighbour_skin", "", Need::Optional, inClosedRange(0.0, 2.0))
                             .value_or(NumericsSettings::kDefaultNeighbourSkin_dx);
    if (n.transportBackgroundPressure_Pa && !n.transportVelocity)
      r.fail("transport_background_pressure", "Pa",
             "only applies with numerics.transport_velocity = true: it is the transport velocity's "
             "background pressure");
    r.reportUnknown();
  }

  void readTime(const toml::table& t) {
    TableReader r(t, "time", problems_);
    TimeSettings& ts = settings().time;
    end_ = r.number("end", "s", Need::Required, kPositive);
    if (end_) ts.end_s = *end_;

    bool dtBroken = false;
    if (const toml::node* dt = r.get("dt")) {
      const auto* s = dt->as_string();
      const auto v = TableReader::asNumber(*dt);
      if (s && s->get() == "auto") {
        ts.fixedStep_s.reset();
      } else if (v && std::isfinite(*v) && *v > 0) {
        ts.fixedStep_s = *v;
      } else {
        dtBroken = true;
        r.fail("dt", v ? "s" : "",
               v ? "must be \"auto\" or a number > 0" : "must be \"auto\" or a number > 0 (s)");
      }
    }
    const Rule safetyRule{[](double v) { return v > 0 && v <= 1; }, "must be in (0, 1]"};
    if (auto v = r.number("dt_safety", "", Need::Optional, safetyRule)) ts.autoSafety = *v;
    if (r.has("dt_safety") && ts.fixedStep_s && !dtBroken) {
      r.fail("dt_safety", "",
             fmt::format("only applies with time.dt = \"auto\", but time.dt = {} s",
                         plain(*ts.fixedStep_s)));
    }
    ts.allowUnstable = r.boolean("allow_unstable").value_or(false);
    r.reportUnknown();
  }

  /// Both corners present and min < max along every axis of the case's dimension.
  bool ordered(TableReader& r, const std::optional<Vec3>& mn, const std::optional<Vec3>& mx,
               std::string_view unit) {
    if (!mn || !mx || !dim_) return false;
    std::string axes;
    for (int a = 0; a < *dim_; ++a) {
      if (!((*mn)[a] < (*mx)[a])) axes += (axes.empty() ? "" : ", ") + std::string(kAxisNames[a]);
    }
    if (axes.empty()) return true;
    r.fail("min", unit,
           fmt::format("must be < {} = {} {} in every component (fails along {})",
                       r.keyPath("max"), formatVec(*mx, *dim_), unit, axes));
    return false;
  }

  void readDomain(const toml::table& t) {
    TableReader r(t, "domain", problems_);
    DomainSettings& d = settings().domain;
    const auto mn = r.vector("min", "m", dim_, Need::Required);
    const auto mx = r.vector("max", "m", dim_, Need::Required);
    if (mn) d.min = *mn;
    if (mx) d.max = *mx;
    domainOk_ = ordered(r, mn, mx, "m");
    d.onExit = r.choice<ExitPolicy>("on_exit",
                                    {{"drop", ExitPolicy::Drop}, {"error", ExitPolicy::Error}},
                                    Need::Optional)
                   .value_or(ExitPolicy::Error);
    readPeriodic(r, d);
    r.reportUnknown();
  }

  /// domain.periodic = ["x", ...]: each period must hold whole spacings (the lattice must join
  /// up across it) and at least 3 kernel supports (so the cell list wraps without overlap).
  void readPeriodic(TableReader& r, DomainSettings& d) {
    const toml::node* n = r.get("periodic");
    if (!n || !dim_) return;
    const auto* a = n->as_array();
    bool ok = a != nullptr;
    std::array<bool, 3> axes{};
    if (a) {
      for (const auto& e : *a) {
        const auto* name = e.as_string();
        const auto* end = kAxisNames + *dim_;
        const auto* it = name ? std::find(kAxisNames, end, name->get()) : end;
        if (it == end) ok = false;
        else axes[static_cast<std::size_t>(it - kAxisNames)] = true;
      }
    }
    if (!ok) {
      std::string list;
      for (int f = 0; f < *dim_; ++f) list += (f ? ", " : "") + tomlQuoted(kAxisNames[f]);
      r.fail("periodic", "", fmt::format("must be an array of axis names among {}", list));
      return;
    }
    d.periodic = axes;
    if (!domainOk_ || !spacing_) return;
    // The neighbour list's cells span the support and the skin.
    const double support = (2.0 * settings().numerics.smoothingRatio + settings().numerics.neighbourSkin_dx) * *spacing_;
    for (int a = 0; a < *dim_; ++a) {
      if (!axes[a]) continue;
      const double period = d.max[a] - d.min[a];
      const double cells = period / *spacing_;
      if (std::abs(cells - std::round(cells)) > 1e-6 * cells) {
        r.fail("periodic", "",
               fmt::format("the period along {} (domain.max - domain.min = {} m) must be a whole "
                           "number of numerics.spacing = {} m (it is {} spacings)",
                           kAxisNames[a], rounded(period), plain(*spacing_), rounded(cells)));
      } else if (period < 3.0 * support) {
        r.fail("periodic", "",
               fmt::format("the period along {} ({} m) must be at least 3 kernel supports and "
                           "neighbour skins (3 x (2h + numerics.neighbour_skin dx) = {} m)",
                           kAxisNames[a], rounded(period), rounded(3.0 * support)));
      }
    }
  }

  void readOutput(const toml::table& t) {
    TableReader r(t, "output", problems_);
    OutputSettings& o = out_.output;
    const auto interval = r.number("interval", "s", Need::Required, kPositive);
    if (interval) {
      o.interval_s = *interval;
      if (end_ && *interval > *end_) {
        r.fail("interval", "s",
               fmt::format("must be <= time.end = {} s", plain(*end_)));
      }
    }
    if (auto v = r.number("sample_interval", "s", Need::Optional, kPositive)) {
      o.sampleInterval_s = *v;
      if (interval && *v > *interval) {
        r.fail("sample_interval", "s",
               fmt::format("must be <= output.interval = {} s", plain(*interval)));
      }
    } else if (interval) {
      o.sampleInterval_s = *interval / 10.0;
    }
    r.reportUnknown();
  }

  void readHealth(const toml::table& t) {
    TableReader r(t, "health", problems_);
    HealthSettings& h = settings().health;
    if (auto v = r.integer("interval", Need::Optional, "an integer >= 1 (steps)")) {
      if (*v >= 1) h.interval_steps = static_cast<long>(*v);
      else r.fail("interval", "steps", "must be >= 1");
    }
    const Rule fraction{[](double v) { return v > 0 && v < 1; }, "must be in (0, 1)"};
    if (auto v = r.number("max_density_deviation", "", Need::Optional, fraction)) h.maxDensityDeviation = *v;
    if (auto v = r.number("min_dt_fraction", "", Need::Optional, fraction)) h.minStepFraction = *v;
    r.reportUnknown();
  }

  void readBoundary(const toml::table& t) {
    TableReader r(t, "boundary", problems_);
    settings().physics.clampWallPressure = r.boolean("clamp_negative_pressure").value_or(false);
    if (auto v = r.number("slip_length", "m", Need::Optional, kNonNegative)) settings().physics.slipLength_m = *v;
    // 0 and 180 degrees are a film and a drop touching at a point: no contact line to hold.
    const Rule openAngle{[](double v) { return v > 0.0 && v < 180.0; }, "must be in (0, 180)"};
    settings().physics.contactAngle_deg = r.number("contact_angle", "degrees", Need::Optional, openAngle);
    r.reportUnknown();
  }

  /// The entries of an optional/required [[name]] array; a malformed one is reported.
  std::vector<const toml::table*> entries(TableReader& root, std::string_view name,
                                          Need need) {
    std::vector<const toml::table*> out;
    const toml::node* n = root.get(name);
    const auto* a = n ? n->as_array() : nullptr;
    if (n && !a) {
      root.fail(name, "", fmt::format("must be an array of tables, written [[{}]]", name));
      return out;
    }
    if (!a || a->empty()) {
      if (need == Need::Required) {
        problems_.push_back(
            fmt::format("{}: at least one [[{}]] block is required", name, name));
      }
      return out;
    }
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      if (const auto* t = e.as_table()) {
        out.push_back(t);
      } else {
        problems_.push_back(fmt::format("{}[{}] = {}: must be a table, written [[{}]]", name, i,
                                        formatNode(e), name));
        out.push_back(nullptr);  // keep indices aligned with the file
      }
    }
    return out;
  }

  void readFluids(TableReader& root) {
    const auto tables = entries(root, "fluid", Need::Required);
    for (std::size_t i = 0; i < tables.size(); ++i) {
      if (tables[i]) readFluid(*tables[i], i);
    }
  }

  /// A bounding box, [lo, hi] along each axis.
  struct Bounds {
    Vec3 lo{0, 0, 0};
    Vec3 hi{0, 0, 0};
  };

  void readFluid(const toml::table& t, std::size_t i) {
    TableReader r(t, fmt::format("fluid[{}]", i), problems_);
    const auto kind =
        r.choice<FluidKind>("shape", shapeChoices<FluidKind>(kFluidShapes), Need::Required);
    FluidBlock b;
    b.velocity_ms = r.vector("velocity", "m/s", dim_, Need::Optional).value_or(Vec3{0, 0, 0});
    // Up to a quarter spacing: a box's cell-centred nodes stay inside the box, and no two nodes meet.
    b.positionJitter = r.number("position_jitter", "", Need::Optional, inClosedRange(0.0, 0.25)).value_or(0.0);
    if (dim_) {
      if (auto g = r.matrix("velocity_gradient", "1/s", *dim_)) b.velocityGradient_1s = *g;
    }

    std::optional<Bounds> bounds;  // empty when the geometry is broken (reported)
    if (kind == FluidKind::Box) {
      bounds = readFluidBox(r, b);
    } else if (kind) {
      bounds = readBall(r, b, *kind == FluidKind::Disc);
    }
    rejectForeignKeys(r, kFluidShapes, shapeOf(kFluidShapes, kind));
    r.reportUnknown();

    if (bounds) {
      checkInsideDomain(r.path(), bounds->lo, bounds->hi);
      if (spacing_) checkHasParticles(r, kind == FluidKind::Box, bounds->lo, bounds->hi, b.radius_m);
    }
    settings().fluids.push_back(b);
  }

  std::optional<Bounds> readFluidBox(TableReader& r, FluidBlock& b) {
    b.shape = FluidBlock::Shape::Box;
    const auto mn = r.vector("min", "m", dim_, Need::Required);
    const auto mx = r.vector("max", "m", dim_, Need::Required);
    if (mn) b.min = *mn;
    if (mx) b.max = *mx;
    std::optional<Bounds> bounds;
    if (ordered(r, mn, mx, "m")) bounds = Bounds{*mn, *mx};
    if (auto u = r.number("taylor_green_amplitude", "m/s", Need::Optional, kPositive)) {
      b.taylorGreen = true;
      b.taylorGreenAmplitude_ms = *u;
      if (dim_ && *dim_ != 2) r.fail("taylor_green_amplitude", "m/s", "needs case.dimension = 2");
    }
    b.hydrostatic = r.boolean("hydrostatic").value_or(false);
    const Vec3& g = settings().physics.gravity_ms2;
    if (b.hydrostatic && norm(g) == 0.0)
      r.fail("hydrostatic", "", "needs a non-zero physics.gravity (the depth is measured along it)");
    return bounds;
  }

  /// A disc (2D) or a sphere (3D).
  std::optional<Bounds> readBall(TableReader& r, FluidBlock& b, bool disc) {
    const bool dimOk = disc ? shapeNeedsDimension(r, "disc", 2, "\"sphere\"")
                            : shapeNeedsDimension(r, "sphere", 3, "\"disc\"");
    b.shape = FluidBlock::Shape::Ball;
    const auto c = r.vector("centre", "m", dim_, Need::Required);
    const auto radius = r.number("radius", "m", Need::Required, kPositive);
    if (c) b.centre = *c;
    if (radius) b.radius_m = *radius;
    // Within half a spacing either way: beyond it the cut moves past a whole ring of nodes.
    b.radiusMargin = r.number("radius_margin", "spacings", Need::Optional, inClosedRange(-0.5, 0.5)).value_or(0.25);
    if (!c || !radius || !dimOk || !dim_) return std::nullopt;
    Bounds bounds;
    for (int a = 0; a < *dim_; ++a) {
      bounds.lo[a] = (*c)[a] - *radius;
      bounds.hi[a] = (*c)[a] + *radius;
    }
    return bounds;
  }

  /// A shape made for one dimension only; false (and reported) in the other.
  bool shapeNeedsDimension(TableReader& r, std::string_view shape, int dim,
                           std::string_view instead) {
    if (!dim_ || *dim_ == dim) return true;
    r.fail("shape", "",
           fmt::format("a {} needs case.dimension = {}, but it is {}; use {}", shape, dim, *dim_,
                       instead));
    return false;
  }

  void checkInsideDomain(const std::string& path, const Vec3& lo, const Vec3& hi) {
    if (!domainOk_ || !dim_) return;
    const DomainSettings& d = settings().domain;
    bool inside = true;
    for (int a = 0; a < *dim_; ++a) {
      // Touching the domain face is fine; allow round-off in "centre - radius".
      const double tol = 1e-9 * (d.max[a] - d.min[a]);
      inside = inside && lo[a] >= d.min[a] - tol && hi[a] <= d.max[a] + tol;
    }
    if (inside) return;
    problems_.push_back(fmt::format(
        "{}: lies outside the domain: its bounding box {} .. {} m is not within "
        "domain.min = {} m .. domain.max = {} m",
        path, formatVec(lo, *dim_, true), formatVec(hi, *dim_, true), formatVec(d.min, *dim_),
        formatVec(d.max, *dim_)));
  }

  void checkHasParticles(TableReader& r, bool box, const Vec3& lo, const Vec3& hi,
                         double radius) {
    const double dx = *spacing_;
    constexpr double kSlack = 1.0 - 1e-9;  // a width of exactly one spacing is fine
    if (box) {
      std::string axes;
      for (int a = 0; a < *dim_; ++a) {
        if (hi[a] - lo[a] < dx * kSlack) {
          axes += fmt::format("{}{} ({} m)", axes.empty() ? "" : ", ", kAxisNames[a],
                              rounded(hi[a] - lo[a]));
        }
      }
      if (!axes.empty()) {
        r.fail("max", "m",
               fmt::format("max - min is less than numerics.spacing = {} m along {}, so the "
                           "block has no particles",
                           plain(dx), axes));
      }
    } else if (radius < 0.5 * dx * kSlack) {
      r.fail("radius", "m",
             fmt::format("must be >= numerics.spacing / 2 = {} m (numerics.spacing = {} m), "
                         "or the block has no particles",
                         rounded(0.5 * dx), plain(dx)));
    }
  }

  void readWalls(TableReader& root) {
    const auto tables = entries(root, "wall", Need::Optional);
    for (std::size_t i = 0; i < tables.size(); ++i) {
      if (tables[i]) readWall(*tables[i], i);
    }
  }

  /// A direction that must be non-zero; returned unnormalised.
  std::optional<Vec3> nonZero(TableReader& r, std::string_view key, std::string_view unit) {
    auto v = r.vector(key, unit, dim_, Need::Required);
    if (v && norm(*v) == 0.0) {
      r.fail(key, unit, "must be non-zero");
      return std::nullopt;
    }
    return v;
  }

  void readWall(const toml::table& t, std::size_t i) {
    TableReader r(t, fmt::format("wall[{}]", i), problems_);
    const auto kind =
        r.choice<WallKind>("shape", shapeChoices<WallKind>(kWallShapes), Need::Required);
    WallSpec w;
    if (auto layers = r.integer("layers", Need::Optional, "an integer >= 0")) {
      if (*layers < 0 || *layers > std::numeric_limits<int>::max()) {
        r.fail("layers", "", "must be an integer >= 0 (0 = automatic)");
      } else {
        w.layers = static_cast<int>(*layers);
      }
    }
    if (kind == WallKind::Segment) {
      readSegment(r, w);
    } else if (kind == WallKind::Rectangle) {
      readRectangle(r, w);
    } else if (kind == WallKind::Box) {
      readWallBox(r, w);
    }
    if (kind == WallKind::Segment || kind == WallKind::Rectangle) readSlidingVelocity(r, w);
    rejectForeignKeys(r, kWallShapes, shapeOf(kWallShapes, kind));
    r.reportUnknown();
    settings().walls.push_back(w);
  }

  /// A 2D wall from `from` to `to`, facing the fluid along `normal`.
  void readSegment(TableReader& r, WallSpec& w) {
    w.shape = WallSpec::Shape::Segment;
    shapeNeedsDimension(r, "segment", 2, "\"rectangle\" or \"box\"");
    const auto from = r.vector("from", "m", dim_, Need::Required);
    const auto to = r.vector("to", "m", dim_, Need::Required);
    const auto normal = nonZero(r, "normal", "");
    if (from) w.from = *from;
    if (to) w.to = *to;
    std::optional<Vec3> along;
    if (from && to) {
      along = sub(*to, *from);
      if (norm(*along) == 0.0) {
        r.fail("to", "m", fmt::format("must differ from {}", r.keyPath("from")));
        along.reset();
      }
    }
    if (normal) {
      if (along && !perpendicular(*normal, *along)) {
        r.fail("normal", "",
               fmt::format("must be perpendicular to {} - {} = {} m (within {} relative)",
                           r.keyPath("to"), r.keyPath("from"),
                           formatVec(*along, dim_.value_or(3), true),
                           plain(kPerpendicularTolerance)));
      }
      w.normal = normalised(*normal);
    }
  }

  /// A 3D parallelogram: `origin` plus the two edges, facing the fluid along `normal`.
  void readRectangle(TableReader& r, WallSpec& w) {
    w.shape = WallSpec::Shape::Rectangle;
    shapeNeedsDimension(r, "rectangle", 3, "\"segment\" or \"box\"");
    const auto origin = r.vector("origin", "m", dim_, Need::Required);
    const auto u = nonZero(r, "edge_u", "m");
    const auto v = nonZero(r, "edge_v", "m");
    const auto normal = nonZero(r, "normal", "");
    if (origin) w.origin = *origin;
    if (u) w.edgeU = *u;
    if (v) w.edgeV = *v;
    if (normal) {
      for (const auto& [key, edge] : {std::pair{"edge_u", u}, std::pair{"edge_v", v}}) {
        if (edge && !perpendicular(*normal, *edge)) {
          r.fail("normal", "",
                 fmt::format("must be perpendicular to {} = {} m (within {} relative)",
                             r.keyPath(key), formatVec(*edge, 3),
                             plain(kPerpendicularTolerance)));
        }
      }
      w.normal = normalised(*normal);
    }
    // Parallel edges span no area.
    if (u && v && norm(cross(*u, *v)) <= kPerpendicularTolerance * norm(*u) * norm(*v)) {
      r.fail("edge_v", "m",
             fmt::format("must not be parallel to {}", r.keyPath("edge_u")));
    }
  }

  /// A closed container with inner faces at min and max, some faces possibly open.
  void readWallBox(TableReader& r, WallSpec& w) {
    w.shape = WallSpec::Shape::Box;
    const auto mn = r.vector("min", "m", dim_, Need::Required);
    const auto mx = r.vector("max", "m", dim_, Need::Required);
    if (mn) w.min = *mn;
    if (mx) w.max = *mx;
    ordered(r, mn, mx, "m");
    w.openFaces = readOpenFaces(r);
  }

  /// The optional surface velocity of a segment or rectangle (after its normal is read).
  void readSlidingVelocity(TableReader& r, WallSpec& w) {
    if (auto v = r.vector("velocity", "m/s", dim_, Need::Optional)) {
      w.velocity_ms = *v;
      // The wall's particles stay put, so only a sliding (tangential) motion is consistent.
      if (norm(w.normal) > 0.0 && norm(*v) > 0.0 && !perpendicular(w.normal, *v))
        r.fail("velocity", "m/s",
               fmt::format("must be tangential to the wall, i.e. perpendicular to {} (a wall "
                           "moving along its normal is not supported)",
                           r.keyPath("normal")));
    }
  }

  static Vec3 normalised(const Vec3& v) {
    const double n = norm(v);
    return {v[0] / n, v[1] / n, v[2] / n};
  }

  /// Face names -> WallSpec::openFaces bits: 2*axis for the min face, 2*axis+1 for the max face.
  std::uint32_t readOpenFaces(TableReader& r) {
    static constexpr std::string_view kFaces[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
    const toml::node* n = r.get("open");
    if (!n) return 0;
    const int faceCount = 2 * dim_.value_or(3);
    std::uint32_t bits = 0;
    const auto* a = n->as_array();
    bool ok = a != nullptr;
    if (a) {
      for (const auto& e : *a) {
        const auto* s = e.as_string();
        const auto* end = kFaces + faceCount;
        const auto* it = s ? std::find(kFaces, end, s->get()) : end;
        if (it == end) {
          ok = false;
        } else {
          bits |= 1u << (it - kFaces);
        }
      }
    }
    if (!ok) {
      std::string list;
      for (int f = 0; f < faceCount; ++f) list += (f ? ", " : "") + tomlQuoted(kFaces[f]);
      r.fail("open", "", fmt::format("must be an array of face names among {}", list));
      return 0;
    }
    return bits;
  }

  CaseFile& out_;
  Problems& problems_;
  std::optional<int> dim_;        // empty when case.dimension is missing or broken
  std::optional<double> spacing_; // likewise for numerics.spacing, time.end
  std::optional<double> end_;
  bool domainOk_ = false;         // domain.min/max present and ordered
};

}  // namespace

void validateCase(const toml::table& root, CaseFile& out, Problems& problems) {
  CaseValidator(out, problems).run(root);
}

}  // namespace sph::io
