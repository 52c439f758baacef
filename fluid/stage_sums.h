// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file stage_sums.h
 * @brief The sums over particles of an RK stage (boundary force, panel
 * forces and powers), exact, so that they do not depend on how the particles
 * are split between threads (or ranks).
 */
#ifndef FSI_FLUID_STAGE_SUMS_H
#define FSI_FLUID_STAGE_SUMS_H

#include "fluid/communicator.h"
#include "fluid/exact_sum.h"
#include "fluid/types.h"

#include <cstddef>
#include <vector>

namespace fsi::sph
{
  /**
   * Each particle adds its contributions (at the first stage its part of the
   * boundary force; per panel its ghost pairs' force and power, summed over
   * each run of a panel's ghosts in its list) to the sums of
   * the thread that treats it; the threads' sums are merged after the sweep.
   * The merged sums are the exact sums of the same contributions for any
   * number of threads, rounded once when read (doc/theory/parallel.md,
   * section 5.2).
   */
  struct StageSums
  {
    ExactSum              boundary_x, boundary_y;
    std::vector<ExactSum> force_x, force_y, power; ///< per panel

    /** Every sum zero, with @p n_panels panels. */
    void
    clear(const std::size_t n_panels)
    {
      boundary_x.clear();
      boundary_y.clear();
      force_x.resize(n_panels);
      force_y.resize(n_panels);
      power.resize(n_panels);
      for (std::size_t k = 0; k < n_panels; ++k)
        {
          force_x[k].clear();
          force_y[k].clear();
          power[k].clear();
        }
    }

    /** Adds the terms of @p other, @p times times (an RK4 weight: exact). */
    void
    merge(const StageSums &other, const int times = 1)
    {
      for (int t = 0; t < times; ++t)
        {
          boundary_x.merge(other.boundary_x);
          boundary_y.merge(other.boundary_y);
          for (std::size_t k = 0; k < force_x.size(); ++k)
            {
              force_x[k].merge(other.force_x[k]);
              force_y[k].merge(other.force_y[k]);
              power[k].merge(other.power[k]);
            }
        }
    }

    /** Every sum over the ranks of @p comm (exact). */
    void
    reduce(Communicator &comm)
    {
      comm.sum(&boundary_x, 1);
      comm.sum(&boundary_y, 1);
      comm.sum(force_x.data(), force_x.size());
      comm.sum(force_y.data(), force_y.size());
      comm.sum(power.data(), power.size());
    }

    Vec2
    boundary() const
    {
      return {boundary_x.value(), boundary_y.value()};
    }

    Vec2
    force(const std::size_t k) const
    {
      return {force_x[k].value(), force_y[k].value()};
    }
  };
} // namespace fsi::sph

#endif
