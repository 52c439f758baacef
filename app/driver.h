// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file driver.h
 * @brief The time loop of a run: owns the solvers, the history and the output schedule.
 */
#ifndef FSI_APP_DRIVER_H
#define FSI_APP_DRIVER_H

#include "app/run_parameters.h"
#include "coupling/coupler.h"
#include "coupling/cps_scheme.h"
#include "fluid/solver.h"
#include "structure/solid.h"

#include <deal.II/base/timer.h>

#include <csignal>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fsi::app
{
  class History;

  /** Set by SIGINT/SIGTERM: the loop stops after the current step and writes what it has. */
  extern volatile std::sig_atomic_t interrupt_requested;

  /** A solver failure during the run (Newton, a particle through a wall): exit status 1. */
  class RunFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /** A solver failed during a step ("step N, t = T s: what"); the last
   * consistent state has been written. fsi exits with status 3. */
  class StepFailure : public RunFailure
  {
  public:
    using RunFailure::RunFailure;
  };



  class Driver
  {
  public:
    /**
     * Builds the solvers named by Simulation/Solvers and, for a coupled run,
     * sets the solid up and checks the wet boundaries (may throw input
     * errors; writes nothing).
     */
    Driver(const RunParameters &parameters, std::ostream &log);

    /**
     * Runs to the end time, writing into the (already created) output
     * directory. Returns 0, or 130 if interrupted. Throws RunFailure after
     * writing the last consistent state.
     */
    int
    run();

  private:
    double
    time() const;
    /** A fluid-only run with a wall of non-zero velocity (history Fx, Fy, wall_p_max[_x]). */
    bool
    has_moving_walls() const;
    /** The history row now: the time, then each module's columns (name, unit, value). */
    HistoryColumns
    history_row() const;
    void
    write_fields();
    /** A row of history.csv, and of interface_loads.csv if asked for. */
    void
    record(History &history);
    /** Initialize the solvers (particles, wet panels), open interface_loads.csv,
     * and write the log's lines on the case. */
    void
    setup();
    /** One step of the solvers (coupled: the CPS step). */
    void
    advance(const double dt);
    /** After a solver failure: the last consistent state into the history and
     * the fields, the HDF5 history and the time line. */
    void
    write_last_state(History &history, const double wall);
    /** One line: steps, neighbour list rebuilds, Newton iterations, wall time, memory. */
    void
    report_counters(const unsigned int steps, const double wall) const;
    /** One line: where the wall time of the run went (fluid phases, solid, output). */
    void
    report_times(const double wall) const;

    const RunParameters                         prm;
    std::ostream                               &log;
    std::unique_ptr<structure::Solid>           solid;
    std::unique_ptr<sph::Solver>                fluid;
    std::unique_ptr<coupling::Coupler>          coupler;
    std::unique_ptr<coupling::CpsScheme>        cps;
    std::vector<std::pair<double, std::string>> solid_pvd, fluid_pvd;
    unsigned int                                n_field_outputs = 0;
    std::ofstream                               interface_loads; ///< open if Output/Interface loads
    /** Wall time by section (app, coupling, structure), a table at the end
     * of log.txt; the fluid keeps its own phase times. */
    mutable dealii::TimerOutput timer;
    unsigned long long          newton_total   = 0; ///< Newton iterations so far
    unsigned long long          factorizations = 0; ///< matrix factorizations so far
  };
} // namespace fsi::app

#endif
