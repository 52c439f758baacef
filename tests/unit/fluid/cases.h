// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file cases.h
 * @brief Small SPH cases shared by the fluid unit tests.
 */
#ifndef FSI_TESTS_UNIT_FLUID_CASES_H
#define FSI_TESTS_UNIT_FLUID_CASES_H

#include "fluid/parameters.h"

#include <string>

namespace fsi::sph::test
{
  /** An open rectangular tank [0, length] x [0, height], listed so that
   * the fluid is on the left of each segment. */
  inline WallPolyline
  open_tank(const Real length, const Real height)
  {
    return {{{0., height}, {0., 0.}, {length, 0.}, {length, height}}};
  }

  /** A closed box [0, length] x [0, height]. */
  inline WallPolyline
  closed_box(const Real length, const Real height)
  {
    return {{{0., height}, {0., 0.}, {length, 0.}, {length, height}, {0., height}}};
  }

  /**
   * The n^2 = 2 dam break: a column L wide and 2L high against the left wall
   * of a tank 4L long (Koshizuka & Oka, Martin & Moyce), coarse
   * (L / dx = @p n_across). With @p wet_bed_layers > 0 the floor right of the
   * column carries a water layer of that many particle rows.
   */
  inline Parameters
  dam_break(const std::string &scheme, const Real L = 0.146, const int n_across = 15,
            const int wet_bed_layers = 0)
  {
    Parameters p;
    p.scheme              = scheme;
    p.reference_density   = 1000.;
    p.speed_of_sound      = 40.; // 10 U_max with U_max = 2 sqrt(2 g L)
    p.gravity             = {0., -9.81};
    p.particle_spacing    = L / n_across;
    p.kernel_radius_ratio = 4.;
    p.walls               = {open_tank(4. * L, 3. * L)};
    p.fluid_blocks        = {{{{0., 0.}, {L, 2. * L}}, {0., 0.}}};
    if (wet_bed_layers > 0)
      p.fluid_blocks.push_back(
        {{{L, 0.}, {4. * L, wet_bed_layers * p.particle_spacing}}, {0., 0.}});
    return p;
  }

  /** The Table-2 water column (0.1 m x 0.14 m, C_0 = 30 m/s, R/dx = 4) at
   * rest in a tank, with a probe "bottom" at (0.05, 0.02). */
  inline Parameters
  hydrostatic_column(const std::string &scheme, const Real dx)
  {
    Parameters p;
    p.scheme              = scheme;
    p.speed_of_sound      = 30.;
    p.particle_spacing    = dx;
    p.kernel_radius_ratio = 4.;
    p.walls               = {open_tank(0.1, 0.2)};
    p.fluid_blocks        = {{{{0., 0.}, {0.1, 0.14}}, {0., 0.}}};
    p.probes              = {{"bottom", {0.05, 0.02}}};
    return p;
  }
} // namespace fsi::sph::test

#endif
