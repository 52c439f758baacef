// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file cps_scheme.h
 * @brief The conventional parallel staggered (CPS) step of the paper's
 *        section 2.3 (Fig. 3): one object that takes the coupled system from
 *        t^n to t^{n+1}, and where the solid's step runs.
 */
#ifndef FSI_COUPLING_CPS_SCHEME_H
#define FSI_COUPLING_CPS_SCHEME_H

#include "coupling/coupler.h"
#include "fluid/solver.h"
#include "structure/solid.h"

#include <deal.II/base/timer.h>

namespace fsi::coupling
{
  /**
   * One coupled step of size dt (the fluid's time step imposed on the solid):
   *
   *  1. the solid's wet faces at t^n become the fluid's panels (N), which
   *     move with their t^n velocities during the fluid's step;
   *  2. the fluid's first RK4 stage (the state at t^n) gives the loads;
   *  3. the loads go to the solid through N^T (the load method), held over
   *     the step;
   *  4. the solid's step to t^{n+1} and the fluid's stages 2-4 run
   *     concurrently, or one after the other (`Concurrent solid`);
   *  5. the step is added to the interface ledger.
   *
   * The results do not depend on where the solid runs (placement()).
   */
  class CpsScheme
  {
  public:
    /** Where the solid's step runs. */
    enum class Placement
    {
      after_fluid, ///< after the fluid's stages 2-4 (no concurrency)
      own_thread,  ///< a thread of its own during the fluid's stages 2-4 (a core to spare)
      fluid_team   ///< an OpenMP task of the fluid's team during stage 2 (no core to spare)
    };

    /** @p timer gets the sections "coupling: panels and loads" and "solid
     * step" (on whichever thread the solid's step runs). */
    CpsScheme(Coupler &coupler, sph::Solver &fluid, structure::Solid &solid,
              dealii::TimerOutput &timer);

    /** The coupled step from the current time to the current time + @p dt.
     * A failure of either solver is rethrown once the other is done with
     * its part of the step. */
    void
    advance(const double dt);

    /** The choice advance() makes from `Concurrent solid`, the fluid's
     * threads and the machine's cores. */
    Placement
    placement() const;

    /** A line for the log: where the solid's step runs. */
    const char *
    placement_description() const;

    /** Wall time of the solid's steps so far [s]: on a thread of its own,
     * the time the fluid waited for it after its RK stages; in the fluid's
     * team or after the fluid, its whole time (the fluid's phase times leave
     * it out). */
    double
    solid_seconds() const
    {
      return solid_time;
    }

  private:
    Coupler             &coupler;
    sph::Solver         &fluid;
    structure::Solid    &solid;
    dealii::TimerOutput &timer;
    /** The machine's cores (read once: std::thread::hardware_concurrency()
     * reads the system at every call). */
    unsigned int cores      = 0;
    double       solid_time = 0.;
  };
} // namespace fsi::coupling

#endif
