#include "engine/particle_store.hpp"

#include <algorithm>
#include <cassert>

namespace sph {

namespace {
template <class A>
void pushBack(A& a, double value) {
  const Eigen::Index n = a.size();
  a.conservativeResize(n + 1);
  a[n] = value;
}

// Keep entries whose flag is false, preserving order.
template <class A>
void compact(A& a, const std::vector<char>& removed, Eigen::Index newSize) {
  if (a.size() == 0) return;
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!removed[static_cast<std::size_t>(i)]) a[k++] = a[i];
  assert(k == newSize);
  a.conservativeResize(newSize);
}
}  // namespace

template <int D>
template <class Fn>
void ParticleStore<D>::forEachArray(Fn&& fn) {
  for (const FieldInfo& f : kFields)
    if (isActive(f.field))
      for (Array& a : columns(f.field)) fn(a);
}

template <int D>
void ParticleStore<D>::activate(Field f) {
  active_[static_cast<int>(f)] = true;
  for (Array& a : columns(f)) a = Array::Zero(size());
}

template <int D>
void ParticleStore<D>::resize(Eigen::Index fluid, Eigen::Index wall, Eigen::Index dummy) {
  nFluid = fluid;
  nWall = wall;
  nDummy = dummy;
  const Eigen::Index n = size();
  forEachArray([&](Array& a) { a = Array::Zero(n); });
  kind.assign(static_cast<std::size_t>(n), Kind::Fluid);
  std::fill(kind.begin() + fluid, kind.begin() + fluid + wall, Kind::Wall);
  std::fill(kind.begin() + fluid + wall, kind.end(), Kind::Dummy);
  id.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) id[static_cast<std::size_t>(i)] = i;
}

template <int D>
Eigen::Index ParticleStore<D>::append(Kind k, const std::array<double, D>& pos,
                                      const std::array<double, D>& vel, double mass_kg,
                                      double rho_kgm3, std::int64_t particleId) {
  // Ranges are contiguous, so a kind may only follow its own kind or an earlier one.
  assert(k != Kind::Fluid || (nWall == 0 && nDummy == 0));
  assert(k != Kind::Wall || nDummy == 0);
  // Every active field starts at zero but for the state the particle is given.
  forEachArray([](Array& a) { pushBack(a, 0.0); });
  const Eigen::Index i = size();
  for (int d = 0; d < D; ++d) {
    x()[d][i] = pos[d];
    v()[d][i] = vel[d];
    vPred()[d][i] = vel[d];
  }
  rho()[i] = rho_kgm3;
  rhoPred()[i] = rho_kgm3;
  m()[i] = mass_kg;
  kind.push_back(k);
  id.push_back(particleId);
  switch (k) {
    case Kind::Fluid: ++nFluid; break;
    case Kind::Wall: ++nWall; break;
    case Kind::Dummy: ++nDummy; break;
  }
  return size() - 1;
}

template <int D>
void ParticleStore<D>::removeFluid(std::vector<Eigen::Index> indices) {
  if (indices.empty()) return;
  std::vector<char> removed(static_cast<std::size_t>(size()), 0);
  Eigen::Index count = 0;
  for (Eigen::Index i : indices) {
    assert(i >= 0 && i < nOwned());
    if (!removed[static_cast<std::size_t>(i)]) { removed[static_cast<std::size_t>(i)] = 1; ++count; }
  }
  const Eigen::Index newSize = size() - count;
  forEachArray([&](Array& a) { compact(a, removed, newSize); });
  std::size_t k = 0;
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (!removed[i]) { kind[k] = kind[i]; id[k] = id[i]; ++k; }
  kind.resize(k);
  id.resize(k);
  nFluid -= count;  // nearestWall is relative to wallBegin(), so it stays valid
}

template <int D>
void ParticleStore<D>::permuteFluid(const std::vector<Eigen::Index>& order) {
  const Eigen::Index n = nOwned();
  assert(static_cast<Eigen::Index>(order.size()) == n);
  Array tmp(n);
  forEachArray([&](Array& a) {
    for (Eigen::Index k = 0; k < n; ++k) tmp[k] = a[order[static_cast<std::size_t>(k)]];
    a.head(n) = tmp;
  });
  std::vector<std::int64_t> idTmp(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) idTmp[static_cast<std::size_t>(k)] = id[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])];
  std::copy(idTmp.begin(), idTmp.end(), id.begin());
}

template <int D>
void ParticleStore<D>::resizeHalo(Eigen::Index count) {
  assert(count >= 0);
  if (count == nHalo) return;
  const Eigen::Index owned = nOwned(), boundary = nWall + nDummy, newSize = owned + count + boundary;
  forEachArray([&](Array& a) {
    Array next = Array::Zero(newSize);
    next.head(owned) = a.head(owned);
    next.tail(boundary) = a.tail(boundary);
    a = std::move(next);
  });
  const auto at = [](Eigen::Index i) { return static_cast<std::size_t>(i); };
  kind.erase(kind.begin() + static_cast<std::ptrdiff_t>(owned), kind.begin() + static_cast<std::ptrdiff_t>(nFluid));
  kind.insert(kind.begin() + static_cast<std::ptrdiff_t>(owned), at(count), Kind::Fluid);
  id.erase(id.begin() + static_cast<std::ptrdiff_t>(owned), id.begin() + static_cast<std::ptrdiff_t>(nFluid));
  id.insert(id.begin() + static_cast<std::ptrdiff_t>(owned), at(count), std::int64_t{-1});
  nFluid = owned + count;  // nearestWall is relative to wallBegin(), so it stays valid
  nHalo = count;
}

template <int D>
std::vector<std::string> ParticleStore<D>::fieldNames() const {
  std::vector<std::string> names;
  for (const FieldInfo& f : kFields)
    if (isActive(f.field)) names.emplace_back(f.name);
  names.insert(names.end(), {"kind", "id"});
  if (nWall > 0) names.push_back("nearest_wall");
  return names;
}

template <int D>
std::size_t ParticleStore<D>::bytesAllocated() const {
  std::size_t bytes = 0;
  for (const auto& field : columns_)
    for (const Array& a : field) bytes += static_cast<std::size_t>(a.size()) * sizeof(double);
  bytes += kind.size() * sizeof(Kind) + id.size() * sizeof(std::int64_t);
  bytes += nearestWall.size() * sizeof(std::int32_t);
  return bytes;
}

template struct ParticleStore<2>;
template struct ParticleStore<3>;

}  // namespace sph
