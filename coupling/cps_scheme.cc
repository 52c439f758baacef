// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file cps_scheme.cc
 * @brief The CPS step (section 2.3) and the placement of the solid's step.
 */
#include "coupling/cps_scheme.h"

#include <chrono>
#include <future>
#include <thread>

namespace fsi::coupling
{
  namespace
  {
    /** Adds the wall time of its scope to @p total, also when it throws. */
    struct Stopwatch
    {
      double                               &total;
      std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
      ~Stopwatch()
      {
        total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
    };
  } // namespace



  CpsScheme::CpsScheme(Coupler &coupler, sph::Solver &fluid, structure::Solid &solid,
                       dealii::TimerOutput &timer)
    : coupler(coupler)
    , fluid(fluid)
    , solid(solid)
    , timer(timer)
    , cores(std::thread::hardware_concurrency())
  {
  }



  CpsScheme::Placement
  CpsScheme::placement() const
  {
    const unsigned int fluid_threads = fluid.n_threads();
    // A distributed solid's collectives would run beside the fluid's on the
    // same ranks, from another thread: MPI is initialized for one thread at
    // a time (MPI_THREAD_SERIALIZED), and the two would not match.
    if (!coupler.parameters().concurrent_solid || coupler.parameters().step_mean_loads ||
        solid.is_distributed())
      return Placement::after_fluid;
    if (cores > fluid_threads)
      return Placement::own_thread;
    return fluid_threads > 1 ? Placement::fluid_team : Placement::after_fluid;
  }



  const char *
  CpsScheme::placement_description() const
  {
    switch (placement())
      {
        case Placement::own_thread:
          return "solid step concurrent (own thread)";
        case Placement::fluid_team:
          return "solid step concurrent (on a fluid thread)";
        case Placement::after_fluid:
        default:
          return coupler.parameters().step_mean_loads
                   ? "solid step after the fluid's, with its step-mean loads"
                   : "solid step after the fluid's";
      }
  }



  void
  CpsScheme::advance(const double dt)
  {
    using Scope = dealii::TimerOutput::Scope;
    {
      Scope section(timer, "coupling: panels and loads");
      coupler.send_panels();
    }
    fluid.begin_step(dt);
    const auto solid_step = [this, dt]() {
      Scope section(timer, "solid step");
      solid.advance(dt);
    };
    if (coupler.parameters().step_mean_loads)
      {
        // Sequential: the fluid's whole step, then the solid's with the
        // fluid's forces averaged over it.
        fluid.finish_step();
        {
          Scope section(timer, "coupling: panels and loads");
          coupler.send_loads(dt);
        }
        {
          Stopwatch stopwatch{solid_time};
          solid_step();
        }
        Scope section(timer, "coupling: panels and loads");
        coupler.book_step(dt);
        return;
      }
    {
      Scope section(timer, "coupling: panels and loads");
      coupler.send_loads(dt);
    }

    switch (placement())
      {
        case Placement::after_fluid:
          fluid.finish_step();
          {
            Stopwatch stopwatch{solid_time};
            solid_step();
          }
          break;
        case Placement::fluid_team:
          fluid.finish_step([this, &solid_step]() {
            Stopwatch stopwatch{solid_time};
            solid_step();
          });
          break;
        case Placement::own_thread:
          {
            std::future<void> step = std::async(std::launch::async, solid_step);
            try
              {
                fluid.finish_step();
              }
            catch (...)
              {
                step.wait();
                throw;
              }
            Stopwatch stopwatch{solid_time};
            step.get(); // rethrows a solid failure
          }
          break;
      }
    Scope section(timer, "coupling: panels and loads");
    coupler.book_step(dt);
  }
} // namespace fsi::coupling
