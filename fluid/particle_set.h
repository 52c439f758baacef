// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file particle_set.h
 * @brief Structure-of-arrays storage of the fluid particles.
 */
#ifndef FSI_FLUID_PARTICLE_SET_H
#define FSI_FLUID_PARTICLE_SET_H

#include "fluid/types.h"

#include <cstdint>
#include <vector>

namespace fsi::sph
{
  /**
   * The fluid particles as a structure of arrays. Entries [0, n_owned()) are
   * owned by this process; entries [n_owned(), size()) are halo copies of
   * particles owned by a neighbouring sub-domain. Without MPI there is no
   * halo, but every loop that updates particles runs over the owned range
   * only, and every loop that gathers neighbour data reads the whole range,
   * so that a later domain decomposition only has to fill the halo.
   *
   * The volume is omega_i = m_i / rho_i (the mass is constant, eq. (32)).
   */
  class ParticleSet
  {
  public:
    /** Flags of a particle. */
    enum Flag : std::uint8_t
    {
      fluid = 0,
      halo  = 1
    };

    /** Append an owned particle (only while there is no halo). */
    void
    add_owned(const Vec2 &x, const Vec2 &v, Real rho, Real p, Real mass, Real radius);

    /** Number of owned particles. */
    std::size_t
    n_owned() const
    {
      return owned;
    }

    /** Number of halo particles. */
    std::size_t
    n_halo() const
    {
      return position.size() - owned;
    }

    /** Owned plus halo particles. */
    std::size_t
    size() const
    {
      return position.size();
    }

    /** Remove every halo particle. */
    void
    clear_halo();

    /**
     * Permute the owned particles: after the call, the particle at index k is
     * the one that was at permutation[k]. @p permutation must be a
     * permutation of [0, n_owned()). Requires an empty halo.
     */
    void
    reorder(const std::vector<ParticleIndex> &permutation);

    /** Keep the owned particles at the ascending indices @p selection (in
     * their order) and drop the others: a rank's share of the particles
     * (doc/theory/parallel.md). Requires an empty halo. */
    void
    keep(const std::vector<ParticleIndex> &selection);

    std::vector<Vec2>          position; ///< x_i [m]
    std::vector<Vec2>          velocity; ///< v_i [m/s]
    std::vector<Real>          density;  ///< rho_i [kg/m^3]
    std::vector<Real>          pressure; ///< P_i [Pa], from eq. (8)
    std::vector<Real>          volume;   ///< omega_i = m_i / rho_i [m^2]
    std::vector<Real>          mass;     ///< m_i [kg/m] (per unit depth)
    std::vector<Real>          radius;   ///< kernel support radius R_i [m]
    std::vector<std::uint8_t>  flags;    ///< Flag
    std::vector<std::uint32_t> id;       ///< creation index, kept by reorder()

  private:
    /** Particle k becomes the one at permutation[k], for k < its size. */
    void
    reorder_or_select(const std::vector<ParticleIndex> &permutation);

    std::size_t owned = 0;
  };
} // namespace fsi::sph

#endif
