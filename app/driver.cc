// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file driver.cc
 * @brief Structure-only time loop (the coupled loop joins it with the fluid).
 */
#include "app/driver.h"

#include "app/history.h"
#include "app/progress.h"

#include <cmath>
#include <iomanip>

namespace fsi::app
{
  volatile bool interrupt_requested = false;

  Driver::Driver(const RunParameters &parameters, std::ostream &log)
    : prm(parameters)
    , log(log)
    , solid(std::make_unique<structure::Solid>(parameters.structure, log))
  {}



  std::vector<std::string>
  Driver::history_columns() const
  {
    std::vector<std::string> c = {"time",      "E_S_kin",        "E_S_el",       "E_S",
                                  "W_ext",     "W_imposed",      "E_S_dissipated",
                                  "von_mises_max"};
    for (const auto &m : prm.structure.monitor_points)
      {
        c.push_back(m.name + "_ux");
        c.push_back(m.name + "_uy");
      }
    return c;
  }



  std::vector<double>
  Driver::history_row() const
  {
    const auto &e = solid->energies();
    std::vector<double> r = {solid->time(), e.kinetic,   e.elastic,
                             e.total(),     e.w_ext,     e.w_imposed,
                             e.dissipated(solid->initial_total_energy()),
                             solid->compute_von_mises_max()};
    for (const auto &[name, d] : solid->compute_monitor_displacements())
      {
        r.push_back(d[0]);
        r.push_back(d[1]);
      }
    return r;
  }



  void
  Driver::write_fields()
  {
    if (!prm.output.write_fields)
      return;
    solid->write_output(prm.output.directory, n_field_outputs++, solid_pvd);
  }



  int
  Driver::run()
  {
    const double t_end = prm.simulation.end_time;
    solid->setup(0.);
    History  history(prm.output.directory, history_columns());
    Progress progress(prm.output.progress_interval, 0., t_end);

    history.add_row(history_row());
    write_fields();
    double       next_field   = prm.output.field_interval;
    double       next_history = prm.output.history_interval;
    unsigned int step         = 0;
    unsigned int newton_total = 0;
    int          status       = 0;
    const double dt0          = prm.simulation.time_step;

    while (solid->time() < t_end - 1e-6 * dt0)
      {
        if (interrupt_requested)
          {
            status = 130;
            break;
          }
        // Land exactly on the end time (the loop skips a sliver below 1e-6 dt).
        double dt = dt0;
        if (solid->time() + dt > t_end - 1e-6 * dt0)
          dt = t_end - solid->time();
        try
          {
            solid->advance(dt);
          }
        catch (const structure::NewtonFailure &e)
          {
            // The solid is back at the last converged state: write it, then stop.
            history.add_row(history_row());
            write_fields();
            history.write_hdf5();
            throw structure::NewtonFailure("step " + std::to_string(step + 1) + ": " + e.what());
          }
        ++step;
        newton_total += solid->last_step().newton_iterations;
        const double t   = solid->time();
        const double tol = 1e-9 * dt;
        const bool   last = t >= t_end - 1e-6 * dt0;
        if (t >= next_history - tol || last)
          {
            history.add_row(history_row());
            while (next_history <= t + tol)
              next_history += std::max(prm.output.history_interval, dt);
          }
        if (t >= next_field - tol || last)
          {
            write_fields();
            while (next_field <= t + tol)
              next_field += std::max(prm.output.field_interval, dt);
          }
        progress.update(step, t);
      }
    if (status == 130)
      {
        history.add_row(history_row());
        write_fields();
      }
    history.write_hdf5();
    progress.finish(step, solid->time());
    log << "steps: " << step << ", Newton iterations: " << newton_total
        << ", wall time: " << progress.elapsed() << " s\n";
    return status;
  }
} // namespace fsi::app
