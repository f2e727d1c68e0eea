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
  const Eigen::Index n = s.nFluid;
#pragma omp parallel for schedule(static) if (n >= kMinParallelStreaming)
  for (Eigen::Index i = 0; i < n; ++i) s.p()[i] = eos.pressure(s.rhoPred()[i]);
}

}  // namespace sph
