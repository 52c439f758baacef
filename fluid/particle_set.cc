// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file particle_set.cc
 * @brief ParticleSet: appending and permuting particles.
 */
#include "fluid/particle_set.h"

#include "fluid/errors.h"

namespace fsi::sph
{
  namespace
  {
    template <typename T>
    void
    permute(std::vector<T> &data, const std::vector<ParticleIndex> &perm)
    {
      std::vector<T> tmp(perm.size());
      for (std::size_t k = 0; k < perm.size(); ++k)
        tmp[k] = data[perm[k]];
      data.swap(tmp);
    }
  } // namespace



  void
  ParticleSet::add_owned(const Vec2 &x, const Vec2 &v, const Real rho, const Real p, const Real m,
                         const Real R)
  {
    SPH_ASSERT(n_halo() == 0, "owned particles must be added before the halo");
    id.push_back(static_cast<std::uint32_t>(position.size()));
    position.push_back(x);
    velocity.push_back(v);
    density.push_back(rho);
    pressure.push_back(p);
    volume.push_back(m / rho);
    mass.push_back(m);
    radius.push_back(R);
    flags.push_back(fluid);
    ++owned;
  }



  void
  ParticleSet::clear_halo()
  {
    position.resize(owned);
    velocity.resize(owned);
    density.resize(owned);
    pressure.resize(owned);
    volume.resize(owned);
    mass.resize(owned);
    radius.resize(owned);
    flags.resize(owned);
    id.resize(owned);
  }



  void
  ParticleSet::reorder(const std::vector<ParticleIndex> &permutation)
  {
    SPH_ASSERT(n_halo() == 0, "reorder() requires an empty halo");
    SPH_ASSERT(permutation.size() == owned, "permutation of the wrong size");
    reorder_or_select(permutation);
  }



  void
  ParticleSet::reorder_or_select(const std::vector<ParticleIndex> &permutation)
  {
    permute(position, permutation);
    permute(velocity, permutation);
    permute(density, permutation);
    permute(pressure, permutation);
    permute(volume, permutation);
    permute(mass, permutation);
    permute(radius, permutation);
    permute(flags, permutation);
    permute(id, permutation);
    owned = permutation.size();
  }



  void
  ParticleSet::keep(const std::vector<ParticleIndex> &selection)
  {
    SPH_ASSERT(n_halo() == 0, "keep() requires an empty halo");
    for (std::size_t k = 0; k < selection.size(); ++k)
      SPH_ASSERT(selection[k] < owned && (k == 0 || selection[k - 1] < selection[k]),
                 "the selection must be ascending owned indices");
    reorder_or_select(selection);
  }
} // namespace fsi::sph
