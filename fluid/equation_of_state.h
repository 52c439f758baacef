// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file equation_of_state.h
 * @brief Tait equation of state, paper eq. (8).
 */
#ifndef FSI_FLUID_EQUATION_OF_STATE_H
#define FSI_FLUID_EQUATION_OF_STATE_H

#include "fluid/types.h"

#include <cmath>

namespace fsi::sph
{
  /**
   * Tait equation of state with exponent 7, paper eq. (8):
   * P = rho_0 C_0^2 / 7 [ (rho / rho_0)^7 - 1 ].
   * Header-only: it is evaluated for every particle at every RK stage.
   */
  class TaitEquationOfState
  {
  public:
    /**
     * @param[in] reference_density rho_0 [kg/m^3], > 0
     * @param[in] speed_of_sound C_0 [m/s], > 0
     */
    TaitEquationOfState(const Real reference_density, const Real speed_of_sound)
      : rho0(reference_density)
      , c0(speed_of_sound)
      , b(reference_density * speed_of_sound * speed_of_sound / 7.)
    {
    }

    /** Pressure [Pa] at density rho [kg/m^3], eq. (8). */
    Real
    pressure(const Real rho) const
    {
      const Real r  = rho / rho0;
      const Real r2 = r * r;
      return b * (r2 * r2 * r2 * r - 1.);
    }

    /** Density [kg/m^3] at pressure p [Pa], inverse of eq. (8). Requires
     * p > -rho_0 C_0^2 / 7 (the density would vanish). */
    Real
    density(const Real p) const
    {
      return rho0 * std::pow(1. + p / b, 1. / 7.);
    }

    /** Speed of sound c = sqrt(dP/drho) = C_0 (rho/rho_0)^3 [m/s]. */
    Real
    sound_speed(const Real rho) const
    {
      const Real r = rho / rho0;
      return c0 * r * r * r;
    }

    /** rho_0 [kg/m^3]. */
    Real
    reference_density() const
    {
      return rho0;
    }

    /** C_0 [m/s]. */
    Real
    reference_sound_speed() const
    {
      return c0;
    }

  private:
    Real rho0;
    Real c0;
    Real b; ///< rho_0 C_0^2 / 7
  };
} // namespace fsi::sph

#endif
