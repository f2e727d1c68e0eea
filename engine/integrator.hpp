#pragma once
/// @file integrator.hpp
/// @brief Kick-drift-kick leapfrog over the field table (fields.hpp): every evolved field the
/// store holds is kicked from its rate, with no per-field code.
///
///   E_{n+1/2} = E_n + dt/2 R_n,   E*_{n+1} = E_{n+1/2} + dt/2 R_n (its predicted copy, if any)
///   x_{n+1}   = x_n + dt (v_{n+1/2} + dv)        (dv: the transport-velocity shift, if active)
///   ... the force passes compute R_{n+1} from x_{n+1}, E* ...
///   E_{n+1}   = E_{n+1/2} + dt/2 R_{n+1}
/// for each Evolved field E with rate R (velocity, density, energy, and whatever a new row of the
/// table declares). Owned fluid particles only (walls and dummies do not move; a halo particle's
/// fields are its own domain's), except a field the table marks evolvedOnWalls, kicked at wall
/// particles too.
/// Each component is its own loop over the particles (no branch inside), all in one parallel
/// region; the loops share the static schedule, so the drift reads velocities its own thread kicked.
#include <Eigen/Core>

#include <vector>

#include "engine/fields.hpp"
#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"

namespace sph {

template <int D>
class LeapfrogIntegrator {
 public:
  /// The first half kick of every evolved field, its prediction, and the drift of the positions.
  void kickDrift(ParticleStore<D>& s, double dt) {
    const double half = 0.5 * dt;
    collect(s);
    const Eigen::Index n = s.nOwned();
    auto x = s.x();
    auto v = s.v();
    const bool shifted = s.isActive(Field::TransportShift);  // per call, not per particle
#pragma omp parallel if (n >= kMinParallelStreaming)
    {
      for (const Component& c : predicted_) {
#pragma omp for schedule(static) nowait
        for (Eigen::Index i = c.begin; i < c.end; ++i) {
          const double halfValue = c.value[i] + half * c.rate[i];
          c.value[i] = halfValue;
          c.predicted[i] = halfValue + half * c.rate[i];
        }
      }
      for (const Component& c : plain_) {
#pragma omp for schedule(static) nowait
        for (Eigen::Index i = c.begin; i < c.end; ++i) c.value[i] += half * c.rate[i];
      }
      for (int d = 0; d < D; ++d) {
        double* xd = x[d].data();
        const double* vd = v[d].data();
        if (shifted) {
          const double* dv = s.vShift()[d].data();
#pragma omp for schedule(static) nowait
          for (Eigen::Index i = 0; i < n; ++i) xd[i] += dt * (vd[i] + dv[i]);
        } else {
#pragma omp for schedule(static) nowait
          for (Eigen::Index i = 0; i < n; ++i) xd[i] += dt * vd[i];
        }
      }
    }
  }

  /// The second half kick of every evolved field.
  void kick(ParticleStore<D>& s, double dt) {
    const double half = 0.5 * dt;
    collect(s);
    const Eigen::Index n = s.nOwned();
#pragma omp parallel if (n >= kMinParallelStreaming)
    {
      for (const std::vector<Component>* list : {&predicted_, &plain_})
        for (const Component& c : *list) {
#pragma omp for schedule(static) nowait
          for (Eigen::Index i = c.begin; i < c.end; ++i) c.value[i] += half * c.rate[i];
        }
    }
  }

 private:
  struct Component {
    double* value;
    const double* rate;
    double* predicted;  ///< null for a field without a predicted copy
    Eigen::Index begin, end;  ///< particles [begin, end): the owned fluid, or walls (evolvedOnWalls)
  };

  /// The evolved fields' components as they are now (arrays move when particles are removed).
  void collect(ParticleStore<D>& s) {
    predicted_.clear();
    plain_.clear();
    for (const FieldInfo& f : kFields) {
      if (f.role != Role::Evolved || !s.isActive(f.field)) continue;
      const auto value = s.columns(f.field);
      const auto rate = s.columns(f.rate);
      const bool hasPredicted = f.predicted != Field::Count;
      // [0, end): the owned fluid, and with evolvedOnWalls the walls too, in one loop unless a
      // halo lies between them.
      const bool split = f.evolvedOnWalls && s.nHalo > 0;
      const ParticleRange ranges[2] = {{0, f.evolvedOnWalls && !split ? s.wallEnd() : s.nOwned()}, s.walls()};
      for (std::size_t k = 0; k < value.size(); ++k)
        for (int q = 0; q < (split ? 2 : 1); ++q) {
          const ParticleRange& r = ranges[q];
          if (hasPredicted)
            predicted_.push_back(
                {value[k].data(), rate[k].data(), s.columns(f.predicted)[k].data(), r.begin, r.end});
          else
            plain_.push_back({value[k].data(), rate[k].data(), nullptr, r.begin, r.end});
        }
    }
  }

  std::vector<Component> predicted_, plain_;  ///< reused: no allocation once warm
};

}  // namespace sph
