// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file particle_generator.h
 * @brief Fill the fluid blocks of the parameters with particles at rest in
 * hydrostatic equilibrium, with the spacing of the resolution zones.
 */
#ifndef FSI_FLUID_PARTICLE_GENERATOR_H
#define FSI_FLUID_PARTICLE_GENERATOR_H

#include "fluid/parameters.h"
#include "fluid/particle_set.h"

namespace fsi::sph
{
  /**
   * Particle generator for rectangular fluid blocks.
   *
   * Each block is filled with a square lattice of cell-centred particles.
   * Inside a resolution zone the zone's spacing is used, on a lattice that
   * starts at the lower corner of (zone intersected with block); a coarser
   * particle whose square cell would overlap a finer nested zone is left out.
   * Zone edges should therefore lie on the lattice of the enclosing spacing
   * (else a gap narrower than one coarse cell remains along the edge).
   *
   * Every particle gets R_i = (R/Delta x) Delta x_i, the hydrostatic pressure
   * P_i = rho_0 g . (x_i - x_top) of its block (x_top: the block's highest
   * corner), rho_i from the inverse of eq. (8), m_i = rho_i Delta x_i^2, so
   * that omega_i = Delta x_i^2, and v_i = the block's velocity.
   */
  class ParticleGenerator
  {
  public:
    /** @param[in] parameters validated parameters */
    explicit ParticleGenerator(const Parameters &parameters);

    /** The spacing that applies at @p x: that of the innermost zone
     * containing x, else Parameters::particle_spacing [m]. */
    Real
    spacing_at(const Vec2 &x) const;

    /** About how many particles generate() makes (to within a few per
     * cent, from the spacing at the centres of a 256 x 256 grid per block),
     * without making them. */
    Real
    estimated_count() const;

    /** Generate the particles of all blocks. */
    ParticleSet
    generate() const;

  private:
    const Parameters &prm;
  };
} // namespace fsi::sph

#endif
