// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file driver.h
 * @brief The time loop of a run: owns the solvers, the history and the output schedule.
 */
#pragma once

#include "app/run_parameters.h"
#include "structure/solid.h"

#include <fstream>
#include <memory>

namespace fsi::app
{
  /** Set by SIGINT/SIGTERM: the loop stops after the current step and writes what it has. */
  extern volatile bool interrupt_requested;

  class Driver
  {
  public:
    /** Builds the solvers from @p parameters (may throw input errors; writes nothing). */
    Driver(const RunParameters &parameters, std::ostream &log);

    /**
     * Runs to the end time, writing into the (already created) output
     * directory. Returns 0, or 130 if interrupted. Throws
     * structure::NewtonFailure after writing the last consistent state.
     */
    int run();

  private:
    std::vector<std::string> history_columns() const;
    std::vector<double>      history_row() const;
    void                     write_fields();

    const RunParameters                prm;
    std::ostream                      &log;
    std::unique_ptr<structure::Solid> solid;
    std::vector<std::pair<double, std::string>> solid_pvd;
    unsigned int                      n_field_outputs = 0;
  };
} // namespace fsi::app
