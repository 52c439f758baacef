// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file particle_output.h
 * @brief VTU files of the SPH particles, written with deal.II's DataOutBase
 *        (so fluid/ stays free of output formats).
 */
#ifndef FSI_APP_PARTICLE_OUTPUT_H
#define FSI_APP_PARTICLE_OUTPUT_H

#include "fluid/solver.h"

#include <string>
#include <utility>
#include <vector>

namespace fsi::app
{
  /**
   * Writes DIR/particles_NNNNN.vtu (point data: velocity, pressure, density,
   * volume, mass) and rewrites DIR/particles.pvd with @p records.
   */
  void
  write_particles(const sph::Solver &fluid, const std::string &directory, const unsigned int index,
                  std::vector<std::pair<double, std::string>> &records);
} // namespace fsi::app

#endif
