#pragma once
/// @file equation_of_state.hpp
/// @brief equationOfStatePass: p_i = B ((rho_i/rho0)^gamma - 1) for every fluid particle, from
/// the density the force passes see (rhoPred). Reads rhoPred; writes p (fluid range).
#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"
#include "kernels/tait.hpp"

namespace sph {

template <int D>
void equationOfStatePass(ParticleStore<D>& s, const kernels::Tait& eos) {
  const ParticleRange fluid = s.fluid();  // the halo too: its p is its exchanged rho's
#pragma omp parallel for schedule(static) if (fluid.size() >= kMinParallelStreaming)
  for (Eigen::Index i = fluid.begin; i < fluid.end; ++i) s.p()[i] = eos.pressure(s.rhoPred()[i]);
}

}  // namespace sph
