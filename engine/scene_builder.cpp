#include "engine/scene_builder.hpp"

#include "engine/cell_list.hpp"
#include "engine/diagnostics.hpp"
#include "kernels/tait.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

namespace sph {

namespace {

template <int D>
using Point = std::array<double, D>;

template <int D>
Point<D> toPoint(const Vec3& v) {
  Point<D> p;
  for (int d = 0; d < D; ++d) p[d] = v[d];
  return p;
}

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/// Number of intervals of about dx that fit a length, at least one.
long intervalsFor(double length, double dx) { return std::max(1L, std::lround(length / dx)); }

template <int D>
struct FluidPoints {
  std::vector<Point<D>> position, velocity;
  std::vector<double> pressure_Pa;  ///< initial pressure (0: at rest density rho0)
};

/// Initial pressure and velocity of a point of block b that the block's analytic fields add.
template <int D>
double blockPressure(const FluidBlock& b, const Point<D>& pos, Point<D>& v, const Settings& settings) {
  const double rho0 = settings.physics.density_kgm3;
  double p = 0.0;
  if (b.taylorGreen) {
    const double k = 2.0 * M_PI / (b.max[0] - b.min[0]);
    const double x = pos[0] - b.min[0], y = pos[1] - b.min[1], U = b.taylorGreenAmplitude_ms;
    v[0] += -U * std::cos(k * x) * std::sin(k * y);
    v[1] += U * std::sin(k * x) * std::cos(k * y);
    p += -0.25 * rho0 * U * U * (std::cos(2.0 * k * x) + std::cos(2.0 * k * y));
  }
  if (b.hydrostatic) {
    const Vec3& g = settings.physics.gravity_ms2;
    double g2 = 0.0, gDotX = 0.0, top = 0.0;
    for (int d = 0; d < D; ++d) {
      g2 += g[d] * g[d];
      gDotX += g[d] * pos[d];
      top += g[d] * (g[d] > 0 ? b.min[d] : b.max[d]);  // the corner furthest against g
    }
    const double gNorm = std::sqrt(g2);
    // The surface is the block's top face, where its cells end (half a spacing above the top row).
    if (gNorm > 0) p += rho0 * (gDotX - top);
  }
  return p;
}

/// A uniform number in [-1, 1) from a 64-bit key (splitmix64 finaliser): the same on every
/// platform and independent of the order in which the lattice is walked.
inline double hashUniform(std::uint64_t key) {
  key += 0x9e3779b97f4a7c15ull;
  key = (key ^ (key >> 30)) * 0xbf58476d1ce4e5b9ull;
  key = (key ^ (key >> 27)) * 0x94d049bb133111ebull;
  key ^= key >> 31;
  return static_cast<double>(key >> 11) * (2.0 / 9007199254740992.0) - 1.0;  // 53 bits
}

template <int D>
void addFluidBlock(FluidPoints<D>& out, const FluidBlock& b, const Settings& settings, std::size_t blockIndex) {
  const double dx = settings.numerics.spacing_m;
  const Point<D> vel = toPoint<D>(b.velocity_ms);
  std::array<long, D> lo{}, hi{};  // lattice index range per axis (inclusive)
  Point<D> origin{}, centre{};
  for (int d = 0; d < D; ++d) {
    if (b.shape == FluidBlock::Shape::Box) {
      // Cell-centred: each particle stands for the dx-wide cell around it.
      origin[d] = b.min[d] + 0.5 * dx;
      lo[d] = 0;
      hi[d] = static_cast<long>(std::floor((b.max[d] - b.min[d]) / dx + 1e-9)) - 1;
      centre[d] = 0.5 * (b.min[d] + b.max[d]);
    } else {
      origin[d] = centre[d] = b.centre[d];  // a node sits at the centre
      const long k = static_cast<long>(std::ceil(b.radius_m / dx)) + 1;
      lo[d] = -k;
      hi[d] = k;
    }
  }
  // The tiny relative slack keeps nodes that lie on r = R exactly (R a multiple of dx) against round-off.
  const double keep2 = std::pow(b.radius_m + b.radiusMargin * dx, 2) * (1.0 + 1e-12);
  std::array<long, D> k = lo;
  while (true) {
    Point<D> pos;
    double r2 = 0.0;
    std::uint64_t node = blockIndex;  // the key of this lattice node
    for (int d = 0; d < D; ++d) {
      pos[d] = origin[d] + static_cast<double>(k[d]) * dx;
      const double off = static_cast<double>(k[d]) * dx;
      r2 += off * off;
      node = node * 0x100000001b3ull + static_cast<std::uint64_t>(k[d] - lo[d]);
    }
    if (b.positionJitter > 0.0)  // the velocity and pressure below are taken at the moved point
      for (int d = 0; d < D; ++d) pos[d] += b.positionJitter * dx * hashUniform(node * 4 + static_cast<std::uint64_t>(d));
    if (b.shape == FluidBlock::Shape::Box || r2 <= keep2) {
      Point<D> v = vel;
      for (int a = 0; a < D; ++a)
        for (int c = 0; c < D; ++c) v[a] += b.velocityGradient_1s[a][c] * (pos[c] - centre[c]);
      out.pressure_Pa.push_back(blockPressure<D>(b, pos, v, settings));
      out.position.push_back(pos);
      out.velocity.push_back(v);
    }
    int d = 0;
    for (; d < D; ++d) {
      if (++k[d] <= hi[d]) break;
      k[d] = lo[d];
    }
    if (d == D) break;
  }
}

/// Wall and dummy positions of one wall, before they are appended (walls first, then dummies).
template <int D>
struct WallPoints {
  std::vector<Point<D>> wall, dummy;
  Point<D> velocity{};  ///< the wall's surface velocity, carried by all its particles
};

template <int D>
WallPoints<D> segmentPoints(const WallSpec& w, double dx, int layers) {
  WallPoints<D> out;
  const Vec3 t = {w.to[0] - w.from[0], w.to[1] - w.from[1], 0.0};
  const double length = norm(t);
  const long n = intervalsFor(length, dx);
  const double ds = length / static_cast<double>(n);
  const Vec3 tHat = {t[0] / length, t[1] / length, 0.0};
  // Dummy rows run `layers` spacings past each end, so fluid near an end still sees a full wall.
  for (int l = 0; l <= layers; ++l)
    for (long k = (l == 0 ? 0 : -layers); k <= (l == 0 ? n : n + layers); ++k) {
      Point<D> p;
      for (int d = 0; d < D; ++d)
        p[d] = w.from[d] + static_cast<double>(k) * ds * tHat[d] - l * dx * w.normal[d];
      (l == 0 ? out.wall : out.dummy).push_back(p);
    }
  return out;
}

template <int D>
WallPoints<D> rectanglePoints(const WallSpec& w, double dx, int layers) {
  WallPoints<D> out;
  const double lu = norm(w.edgeU), lv = norm(w.edgeV);
  const long nu = intervalsFor(lu, dx), nv = intervalsFor(lv, dx);
  for (int l = 0; l <= layers; ++l) {
    const long ext = l == 0 ? 0 : layers;
    for (long a = -ext; a <= nu + ext; ++a)
      for (long b = -ext; b <= nv + ext; ++b) {
        Point<D> p;
        for (int d = 0; d < D; ++d)
          p[d] = w.origin[d] + static_cast<double>(a) / nu * w.edgeU[d] +
                 static_cast<double>(b) / nv * w.edgeV[d] - l * dx * w.normal[d];
        (l == 0 ? out.wall : out.dummy).push_back(p);
      }
  }
  return out;
}

/// A closed container: lattice nodes on its faces are walls, nodes outside within `layers`
/// spacings are dummies; open faces get neither (nor does anything beyond them).
template <int D>
WallPoints<D> boxPoints(const WallSpec& w, double dx, int layers) {
  WallPoints<D> out;
  std::array<long, D> n{};
  std::array<double, D> step{};
  for (int d = 0; d < D; ++d) {
    n[d] = intervalsFor(w.max[d] - w.min[d], dx);
    step[d] = (w.max[d] - w.min[d]) / static_cast<double>(n[d]);
  }
  auto open = [&](int axis, bool maxSide) { return (w.openFaces >> (2 * axis + (maxSide ? 1 : 0))) & 1u; };
  std::array<long, D> k;
  k.fill(-layers);
  while (true) {
    bool inside = true, onClosedFace = false, beyondOpen = false, outside = false;
    for (int d = 0; d < D; ++d) {
      if (k[d] > 0 && k[d] < n[d]) continue;
      inside = false;
      if (k[d] == 0 || k[d] == n[d]) {
        if (!open(d, k[d] == n[d])) onClosedFace = true;
      } else {
        outside = true;
        if (open(d, k[d] > n[d])) beyondOpen = true;
      }
    }
    if (!inside && !beyondOpen) {
      Point<D> p;
      for (int d = 0; d < D; ++d) p[d] = w.min[d] + static_cast<double>(k[d]) * step[d];
      if (outside) {
        out.dummy.push_back(p);
      } else if (onClosedFace) {
        out.wall.push_back(p);
      }
    }
    int d = 0;
    for (; d < D; ++d) {
      if (++k[d] <= n[d] + layers) break;
      k[d] = -layers;
    }
    if (d == D) break;
  }
  return out;
}

template <int D>
double distance2(const Point<D>& a, const Point<D>& b) {
  double r2 = 0.0;
  for (int d = 0; d < D; ++d) r2 += (a[d] - b[d]) * (a[d] - b[d]);
  return r2;
}

/// Brings points into [min, max) along the periodic axes and drops the ones that land on a
/// point already there (a wall's two ends, or dummy rows run past them, meet across the period).
/// Brings one point into [min, max) along the periodic axes.
template <int D>
void wrapIntoPeriod(Point<D>& p, const DomainSettings& domain) {
  for (int d = 0; d < D; ++d)
    if (domain.periodic[d]) {
      const double period = domain.max[d] - domain.min[d];
      p[d] -= period * std::floor((p[d] - domain.min[d]) / period);
    }
}

template <int D>
void wrapPeriodic(std::vector<Point<D>>& points, const DomainSettings& domain, double dx) {
  bool any = false;
  for (int d = 0; d < D; ++d) any = any || domain.periodic[d];
  if (!any) return;
  std::set<std::array<long long, D>> seen;
  std::vector<Point<D>> kept;
  kept.reserve(points.size());
  for (Point<D> p : points) {
    wrapIntoPeriod<D>(p, domain);
    std::array<long long, D> key;
    for (int d = 0; d < D; ++d) {
      // Round-off can leave a point a hair below max: that is the min face.
      if (domain.periodic[d] && p[d] >= domain.max[d] - 1e-9 * dx) p[d] -= domain.max[d] - domain.min[d];
      key[d] = std::llround(p[d] / (1e-6 * dx));
    }
    if (seen.insert(key).second) kept.push_back(p);
  }
  points = std::move(kept);
}

}  // namespace

/// A fluid block that overlaps a wall would start with particles inside the solid or on top of
/// wall particles (a pressure spike at step one): refuse it. Fluid may touch a wall (a box's first
/// row sits dx/2 from it) but not come closer than 0.45 dx to a wall or dummy particle, nor lie
/// behind a wall's surface.
template <int D>
void checkFluidClearOfWalls(const ParticleStore<D>& s, const Settings& settings,
                            const std::vector<std::size_t>& blockEnd) {
  if (s.nWall + s.nDummy == 0) return;
  const double dx = settings.numerics.spacing_m;
  std::array<double, D> lo, hi;
  for (int d = 0; d < D; ++d) {
    lo[d] = s.x()[d].minCoeff();
    hi[d] = s.x()[d].maxCoeff();
  }
  CellList<D> cells(lo, hi, dx);
  cells.build(s);
  Eigen::Index culprit = -1;
  double closest = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < s.nFluid && culprit < 0; ++i)
    cells.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>&, double r) {
      if (j >= s.nFluid && r < 0.45 * dx && culprit < 0) {
        culprit = i;
        closest = r;
      }
    });
  std::string how;
  if (culprit >= 0) {
    how = "lies " + std::to_string(closest / dx) + " dx from a wall particle";
  } else {
    const auto inside = particlesInsideWalls(s, settings);
    if (inside.empty()) return;
    culprit = inside.front();
    how = "lies behind a wall's surface (inside the solid)";
  }
  const std::size_t block = static_cast<std::size_t>(
      std::upper_bound(blockEnd.begin(), blockEnd.end(), static_cast<std::size_t>(culprit)) - blockEnd.begin());
  std::string at = "(";
  for (int d = 0; d < D; ++d) at += (d ? ", " : "") + std::to_string(s.x()[d][culprit]);
  throw SceneError("fluid[" + std::to_string(block) + "] overlaps a wall: its particle at " + at + ") m " + how +
                   "; keep fluid blocks at least half a spacing (numerics.spacing) clear of every [[wall]]");
}

int dummyLayers(const WallSpec& wall, const Settings& settings) {
  if (wall.layers > 0) return wall.layers;
  // Support radius is 2h = 2 (h/dx) dx: that many lattice rows, rounded up.
  return static_cast<int>(std::ceil(2.0 * settings.numerics.smoothingRatio - 1e-9));
}

template <int D>
ParticleStore<D> buildScene(const Settings& settings) {
  const double dx = settings.numerics.spacing_m;
  const double rho0 = settings.physics.density_kgm3;
  const double mass = rho0 * std::pow(dx, D);
  FluidPoints<D> fluid;
  std::vector<std::size_t> blockEnd;  // fluid particles of block k end at blockEnd[k]
  for (std::size_t k = 0; k < settings.fluids.size(); ++k) {
    const FluidBlock& b = settings.fluids[k];
    addFluidBlock(fluid, b, settings, k);
    blockEnd.push_back(fluid.position.size());
  }
  for (Point<D>& p : fluid.position) wrapIntoPeriod<D>(p, settings.domain);  // e.g. a disc across a face
  if (fluid.position.empty())
    throw SceneError("numerics.spacing = " + std::to_string(dx) + " m leaves no fluid particle");

  std::vector<WallPoints<D>> walls;
  for (const WallSpec& w : settings.walls) {
    const int layers = dummyLayers(w, settings);
    switch (w.shape) {
      case WallSpec::Shape::Segment: walls.push_back(segmentPoints<D>(w, dx, layers)); break;
      case WallSpec::Shape::Rectangle: walls.push_back(rectanglePoints<D>(w, dx, layers)); break;
      case WallSpec::Shape::Box: walls.push_back(boxPoints<D>(w, dx, layers)); break;
    }
    walls.back().velocity = toPoint<D>(w.velocity_ms);
    wrapPeriodic<D>(walls.back().wall, settings.domain, dx);
    wrapPeriodic<D>(walls.back().dummy, settings.domain, dx);
  }
  Eigen::Index nWall = 0, nDummy = 0;
  for (const auto& w : walls) {
    nWall += static_cast<Eigen::Index>(w.wall.size());
    nDummy += static_cast<Eigen::Index>(w.dummy.size());
  }
  ParticleStore<D> s;
  s.resize(static_cast<Eigen::Index>(fluid.position.size()), nWall, nDummy);
  s.m().setConstant(mass);
  s.rho().setConstant(rho0);
  s.rhoPred().setConstant(rho0);
  Eigen::Index i = 0;
  auto place = [&](const Point<D>& pos, const Point<D>* vel) {
    for (int d = 0; d < D; ++d) {
      s.x()[d][i] = pos[d];
      s.v()[d][i] = s.vPred()[d][i] = vel ? (*vel)[d] : 0.0;
    }
    ++i;
  };
  const kernels::Tait eos(rho0, settings.physics.soundSpeed_ms, settings.physics.gamma,
                          settings.physics.backgroundPressure_Pa);
  for (std::size_t k = 0; k < fluid.position.size(); ++k) {
    if (fluid.pressure_Pa[k] != 0.0) {
      s.rho()[i] = s.rhoPred()[i] = eos.density(fluid.pressure_Pa[k] + settings.physics.backgroundPressure_Pa);
      // Mass = density x the lattice cell, so m/rho is the volume a particle really has: with
      // m = rho0 dx^D the volumes disagree with the spacing by delta rho / rho, which the
      // pressure term turns into a spurious force of order (p / rho) grad(delta rho / rho).
      s.m()[i] = s.rho()[i] * std::pow(dx, D);
    }
    place(fluid.position[k], &fluid.velocity[k]);
  }
  for (const auto& w : walls)
    for (const auto& p : w.wall) place(p, &w.velocity);
  // Each dummy copies the pressure of the nearest wall particle of its own wall.
  s.nearestWall.reserve(static_cast<std::size_t>(nDummy));
  std::int32_t wallOffset = 0;
  for (const auto& w : walls) {
    for (const auto& p : w.dummy) {
      std::int32_t best = 0;
      double bestR2 = std::numeric_limits<double>::max();
      for (std::size_t k = 0; k < w.wall.size(); ++k) {
        const double r2 = distance2<D>(p, w.wall[k]);
        if (r2 < bestR2) { bestR2 = r2; best = static_cast<std::int32_t>(k); }
      }
      place(p, &w.velocity);
      s.nearestWall.push_back(wallOffset + best);
    }
    wallOffset += static_cast<std::int32_t>(w.wall.size());
  }
  checkFluidClearOfWalls(s, settings, blockEnd);
  return s;
}

template ParticleStore<2> buildScene<2>(const Settings&);
template ParticleStore<3> buildScene<3>(const Settings&);

}  // namespace sph
