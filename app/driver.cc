// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file driver.cc
 * @brief The time loop: structure alone, fluid alone, or both through the coupler.
 */
#include "app/driver.h"

#include "app/history.h"
#include "app/particle_output.h"
#include "app/progress.h"
#include "fluid/errors.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include <sys/resource.h>

namespace fsi::app
{
  volatile bool interrupt_requested = false;

  namespace
  {
    double
    seconds_since(const std::chrono::steady_clock::time_point t0)
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }

    /** The process's peak resident memory [MiB] (getrusage: KiB on Linux). */
    double
    peak_memory_mib()
    {
      rusage usage{};
      getrusage(RUSAGE_SELF, &usage);
      return static_cast<double>(usage.ru_maxrss) / 1024.;
    }
  } // namespace

  Driver::Driver(const RunParameters &parameters, std::ostream &log)
    : prm(parameters)
    , log(log)
  {
    if (prm.simulation.has_structure())
      solid = std::make_unique<structure::Solid>(parameters.structure, log);
    if (prm.simulation.has_fluid())
      fluid = std::make_unique<sph::Solver>(parameters.fluid);
    if (solid)
      solid->setup(0.);
    if (prm.simulation.is_coupled())
      {
        try
          {
            coupler = std::make_unique<coupling::Coupler>(parameters.coupling, *solid, *fluid);
          }
        catch (const coupling::InputError &e)
          {
            throw EntryError("Coupling/" + e.entry, e.what());
          }
      }
  }



  bool
  Driver::has_moving_walls() const
  {
    if (!fluid || coupler)
      return false;
    for (const auto &w : prm.fluid.walls)
      if (norm(w.velocity) > 0.)
        return true;
    return false;
  }



  Driver::MovingWallLoads
  Driver::moving_wall_loads() const
  {
    // Walls are the fluid's panel groups 0, 1, ... in the order of `Walls`.
    MovingWallLoads out;
    for (unsigned int w = 0; w < prm.fluid.walls.size(); ++w)
      {
        if (!(norm(prm.fluid.walls[w].velocity) > 0.))
          continue;
        const auto &loads  = fluid->panel_loads(w);
        const auto  panels = fluid->panel_kinematics(w);
        for (std::size_t k = 0; k < loads.size(); ++k)
          {
            out.force += loads[k].force_rk_mean;
            if (loads[k].n_averaged > 0 && loads[k].averaged_pressure > out.p_max)
              {
                out.p_max   = loads[k].averaged_pressure;
                out.p_max_x = 0.5 * (panels[k].x_begin.x + panels[k].x_end.x);
              }
          }
      }
    return out;
  }



  double
  Driver::time() const
  {
    return fluid ? fluid->time() : solid->time();
  }



  std::vector<std::string>
  Driver::history_columns() const
  {
    std::vector<std::string> c = {"time"};
    if (solid)
      {
        for (const char *n : {"E_S_kin", "E_S_el", "E_S", "W_ext", "W_imposed", "E_S_dissipated",
                              "von_mises_max"})
          c.push_back(n);
        for (const auto &m : prm.structure.monitor_points)
          {
            c.push_back(m.name + "_ux");
            c.push_back(m.name + "_uy");
          }
        for (const auto &m : prm.structure.monitor_deflections)
          c.push_back(m.name + "_deflection");
      }
    if (fluid)
      {
        for (const char *n : {"E_P", "E_K", "E_C", "E_V", "E_TOT", "E_M", "E_body_fluid",
                              "closure", "v_max", "front_x", "n_particles", "n_wall_bounces",
                              "E_wall_bounces"})
          c.push_back(n);
        for (const auto &p : prm.fluid.probes)
          c.push_back(p.name + "_p");
        if (has_moving_walls())
          for (const char *n : {"Fx", "Fy", "wall_p_max", "wall_p_max_x"})
            c.push_back(n);
      }
    if (coupler)
      for (const char *n : {"E_fluid_body", "E_body_fluid_wet", "E_interface", "E_FS", "dE_FS",
                            "E_outside", "epsilon", "Fx", "Fy", "Mz", "E_interface_over_E_TOT",
                            "E_interface_over_E_V"})
        c.push_back(n);
    if (coupler)
      for (const auto &p : prm.coupling.probes)
        c.push_back(p.name + "_p");
    return c;
  }



  std::vector<double>
  Driver::history_row() const
  {
    std::vector<double> r = {time()};
    sph::Diagnostics    d;
    if (fluid)
      d = fluid->diagnostics();
    if (solid)
      {
        const auto &e = solid->energies();
        for (const double x : {e.kinetic, e.elastic, e.total(), e.w_ext, e.w_imposed,
                               e.dissipated(solid->initial_total_energy()),
                               solid->compute_von_mises_max()})
          r.push_back(x);
        for (const auto &[name, d] : solid->compute_monitor_displacements())
          {
            r.push_back(d[0]);
            r.push_back(d[1]);
          }
        for (const auto &[name, w] : solid->compute_monitor_deflections())
          r.push_back(w);
      }
    if (fluid)
      {
        for (const double x : {d.E_P, d.E_K, d.E_C, d.E_V, d.E_TOT, d.E_M, d.E_body_fluid,
                               d.closure, d.v_max, d.front_x, double(d.n_particles),
                               double(d.n_wall_bounces), d.E_wall_bounces})
          r.push_back(x);
        for (const auto &[name, p] : fluid->probe_values())
          r.push_back(p);
        if (has_moving_walls())
          {
            const MovingWallLoads m = moving_wall_loads();
            for (const double x : {m.force.x, m.force.y, m.p_max, m.p_max_x})
              r.push_back(x);
          }
      }
    if (coupler)
      {
        // The ledger of section 2.4: E_FS = E_TOT + E_S, and
        // dE_FS = E_interface + E_outside - E_S_dissipated (doc/output.md).
        const auto   ie   = coupler->energies(d);
        const auto  &se   = solid->energies();
        const double E_FS = d.E_TOT + se.total();
        for (const double x :
             {ie.E_fluid_body, ie.E_body_fluid_wet, ie.E_interface, E_FS, E_FS - E_FS_at_start,
              se.w_imposed, ie.epsilon, ie.force.x, ie.force.y, ie.moment,
              d.E_TOT != 0. ? ie.E_interface / d.E_TOT : 0.,
              d.E_V != 0. ? ie.E_interface / d.E_V : 0.})
          r.push_back(x);
        for (const auto &[name, p] : coupler->probe_values())
          r.push_back(p);
      }
    return r;
  }



  void
  Driver::record(History &history)
  {
    history.add_row(history_row());
    if (!interface_loads.is_open())
      return;
    const double t = time();
    for (unsigned int p = 0; p < coupler->n_parts(); ++p)
      {
        const auto &panels = coupler->panels(p);
        const auto &F      = coupler->loads(p);
        const auto &I      = coupler->impulses(p);
        const auto &E      = coupler->panel_energies(p);
        for (std::size_t j = 0; j < panels.size(); ++j)
          {
            const sph::Vec2 mid = 0.5 * (panels[j].x_begin + panels[j].x_end);
            interface_loads << t << ',' << coupler->part_name(p) << ',' << j << ',' << mid.x
                            << ',' << mid.y << ',' << F[j].x << ',' << F[j].y << ',' << I[j].x
                            << ',' << I[j].y << ',' << E[j].body_fluid << ','
                            << E[j].bounces << ',' << E[j].ghost_force << ','
                            << E[j].fluid_body << '\n';
          }
      }
    interface_loads.flush();
  }



  void
  Driver::write_fields()
  {
    if (!prm.output.write_fields)
      return;
    if (solid)
      solid->write_output(prm.output.directory, n_field_outputs, solid_pvd);
    if (fluid)
      write_particles(*fluid, prm.output.directory, n_field_outputs, fluid_pvd);
    ++n_field_outputs;
  }



  void
  Driver::advance(const double dt)
  {
    if (coupler)
      {
        coupler->advance(dt);
        return;
      }
    if (solid)
      {
        const auto t0 = std::chrono::steady_clock::now();
        solid->advance(dt);
        solid_seconds += seconds_since(t0);
      }
    if (fluid)
      fluid->step(dt);
  }



  void
  Driver::report_times(const double wall) const
  {
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "time: ";
    double accounted = output_seconds;
    if (fluid)
      {
        const auto  &ph    = fluid->phase_times();
        const double total = ph.stage_setup + ph.ghosts + ph.cells + ph.gradients +
                             ph.interactions + ph.update;
        accounted += total;
        const auto pct = [&](const double x) { return total > 0. ? 100. * x / total : 0.; };
        line << "fluid " << total << " s (interactions " << pct(ph.interactions)
             << " %, gradients and lists " << pct(ph.gradients) << " %, ghosts "
             << pct(ph.ghosts) << " %, cells " << pct(ph.cells) << " %, stage setup "
             << pct(ph.stage_setup) << " %, update " << pct(ph.update) << " %), ";
      }
    if (solid)
      {
        const double s = coupler ? coupler->solid_seconds() : solid_seconds;
        accounted += s;
        line << "solid " << s << " s, ";
      }
    line << "output " << output_seconds << " s, other " << std::max(0., wall - accounted)
         << " s\n";
    log << line.str();
  }



  int
  Driver::run()
  {
    const double t_end = prm.simulation.end_time;
    if (fluid)
      {
        fluid->initialize();
        log << "Fluid: " << fluid->particles().n_owned() << " particles, scheme "
            << prm.fluid.scheme << ", dt = " << fluid->stable_time_step() << " s\n";
        if (!prm.fluid.resolution_zones.empty())
          {
            // Particles per resolution level (the spacing is R / (R/dx)).
            std::map<double, std::size_t> per_level;
            const auto                   &R = fluid->particles().radius;
            for (std::size_t i = 0; i < fluid->particles().n_owned(); ++i)
              ++per_level[R[i] / prm.fluid.kernel_radius_ratio];
            log << "Fluid: particles per level:";
            for (const auto &[dx, count] : per_level)
              log << " dx = " << dx << " m: " << count << ";";
            log << "\n";
          }
      }
    if (coupler)
      {
        coupler->initialize();
        E_FS_at_start = fluid->diagnostics().E_TOT + solid->energies().total();
        log << "Coupling: wet boundaries";
        for (const auto &w : prm.coupling.wet_boundaries)
          log << " '" << w << "'";
        log << ", " << prm.coupling.panels_per_face << " panel(s) per face, load method '"
            << prm.coupling.load_method_name << "', solid step ";
        switch (coupler->solid_thread())
          {
            case coupling::Coupler::SolidThread::own:
              log << "concurrent (own thread)\n";
              break;
            case coupling::Coupler::SolidThread::fluid_team:
              log << "concurrent (on a fluid thread)\n";
              break;
            case coupling::Coupler::SolidThread::none:
              log << "after the fluid's\n";
              break;
          }
      }
    History  history(prm.output.directory, history_columns());
    if (coupler && prm.output.interface_loads)
      {
        const std::string name = prm.output.directory + "/interface_loads.csv";
        interface_loads.open(name);
        if (!interface_loads)
          throw RunFailure("cannot write '" + name + "'");
        interface_loads << std::setprecision(10)
                        << "time,part,panel,x,y,Fx,Fy,Ix,Iy,W_bf,W_bounce,W_ghost_force,W_fb\n";
      }
    Progress progress(prm.output.progress_interval, 0., t_end);

    record(history);
    write_fields();
    double       next_field   = prm.output.field_interval;
    double       next_history = prm.output.history_interval;
    unsigned int step         = 0;
    unsigned int newton_total = 0, factorizations = 0;
    int          status       = 0;
    // The fluid's stable step is imposed (paper, section 2.3).
    const double dt0 = fluid ? fluid->stable_time_step() : prm.simulation.time_step;

    while (time() < t_end - 1e-6 * dt0)
      {
        if (interrupt_requested)
          {
            status = 130;
            break;
          }
        // Land exactly on the end time (the loop skips a sliver below 1e-6 dt).
        double dt = fluid ? fluid->stable_time_step() : dt0;
        if (time() + dt > t_end - 1e-6 * dt0)
          dt = t_end - time();
        try
          {
            advance(dt);
          }
        catch (const structure::NewtonFailure &e)
          {
            // The solid is back at the last converged state: write it, then stop.
            record(history);
            write_fields();
            history.write_hdf5();
            report_times(progress.elapsed());
            throw RunFailure("step " + std::to_string(step + 1) + ": " + e.what());
          }
        catch (const sph::RuntimeError &e)
          {
            record(history);
            write_fields();
            history.write_hdf5();
            report_times(progress.elapsed());
            throw RunFailure("step " + std::to_string(step + 1) + ": " + e.what());
          }
        ++step;
        if (solid)
          {
            newton_total += solid->last_step().newton_iterations;
            factorizations += solid->last_step().factorizations;
          }
        const double t    = time();
        const double tol  = 1e-9 * dt;
        const bool   last = t >= t_end - 1e-6 * dt0;
        const auto t_out = std::chrono::steady_clock::now();
        if (t >= next_history - tol || last)
          {
            record(history);
            while (next_history <= t + tol)
              next_history += std::max(prm.output.history_interval, dt);
          }
        if (t >= next_field - tol || last)
          {
            write_fields();
            while (next_field <= t + tol)
              next_field += std::max(prm.output.field_interval, dt);
          }
        output_seconds += seconds_since(t_out);
        progress.update(step, t);
      }
    if (status == 130)
      {
        record(history);
        write_fields();
      }
    history.write_hdf5();
    progress.finish(step, time());
    log << "steps: " << step;
    if (fluid)
      log << ", neighbour list rebuilds: " << fluid->phase_times().neighbor_list_builds;
    if (solid)
      log << ", Newton iterations: " << newton_total << ", factorizations: " << factorizations;
    log << ", wall time: " << progress.elapsed() << " s, peak memory: " << peak_memory_mib()
        << " MiB\n";
    report_times(progress.elapsed());
    return status;
  }
} // namespace fsi::app
