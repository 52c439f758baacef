// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file run_parameters.cc
 * @brief Declares and parses the top-level sections.
 */
#include "app/run_parameters.h"

#include "app/fluid_prm_binding.h"

#include <deal.II/base/utilities.h>

namespace fsi::app
{
  using dealii::ParameterHandler;
  namespace Patterns = dealii::Patterns;

  void
  RunParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Simulation");
    prm.declare_entry("End time", "1", Patterns::Double(0.), "Simulated end time [s].");
    prm.declare_entry("Time step", "1e-4", Patterns::Double(0.),
                      "Time step [s] of structure-only runs (a fluid imposes its own).");
    prm.declare_entry("Solvers", "structure", Patterns::Selection("structure|fluid|coupled"),
                      "What runs: the structure alone (section Structure), the fluid alone "
                      "(section Fluid), or both coupled through the wet boundaries of section "
                      "Coupling (the fluid's stable time step is imposed on the solid).");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    prm.declare_entry("Directory", "output", Patterns::Anything(),
                      "Output directory (created if needed; relative to the working directory).");
    prm.declare_entry("Field output interval", "0.01", Patterns::Double(0.),
                      "Simulated time between VTU field files [s]; 0 = every step.");
    prm.declare_entry("History interval", "0", Patterns::Double(0.),
                      "Simulated time between rows of history.csv / history.h5 [s]; 0 = every "
                      "step.");
    prm.declare_entry("Write fields", "true", Patterns::Bool(), "Write the VTU/PVD series.");
    prm.declare_entry("Interface loads", "false", Patterns::Bool(),
                      "Coupled runs: also write interface_loads.csv, the fluid's load on each "
                      "wet panel (and its impulse since t = 0, for time averages) at every "
                      "history row.");
    prm.declare_entry("Progress interval", "2", Patterns::Double(0.),
                      "Wall time between progress lines on stderr [s]; 0 = none.");
    prm.declare_entry("Checkpoint interval", "0", Patterns::Double(0.),
                      "Simulated time between checkpoints (DIR/checkpoints/, HDF5; the two "
                      "newest are kept) [s]; 0 = none on simulated time. `fsi CASE.prm "
                      "--restart` goes on from the newest.");
    prm.declare_entry("Checkpoint wall interval", "30", Patterns::Double(0.),
                      "Wall time between checkpoints [min]; 0 = none on wall time. With either "
                      "interval, a checkpoint is also written at the end of the run; SIGINT and "
                      "SIGTERM always write one.");
    prm.leave_subsection();

    prm.enter_subsection("Structure");
    structure::Parameters::declare_parameters(prm);
    prm.leave_subsection();

    prm.enter_subsection("Fluid");
    declare_fluid_parameters(prm);
    prm.leave_subsection();

    prm.enter_subsection("Coupling");
    coupling::Parameters::declare_parameters(prm);
    prm.leave_subsection();
  }



  void
  RunParameters::parse_parameters(ParameterHandler &prm, const std::string &input_dir)
  {
    prm.enter_subsection("Simulation");
    simulation.end_time  = prm.get_double("End time");
    simulation.time_step = prm.get_double("Time step");
    simulation.solvers   = prm.get("Solvers");
    prm.leave_subsection();
    if (!(simulation.end_time > 0.))
      throw InputError("Simulation/End time", "must be positive");
    if (!(simulation.time_step > 0.))
      throw InputError("Simulation/Time step", "must be positive");

    prm.enter_subsection("Output");
    output.directory               = prm.get("Directory");
    output.field_interval          = prm.get_double("Field output interval");
    output.history_interval        = prm.get_double("History interval");
    output.write_fields            = prm.get_bool("Write fields");
    output.interface_loads         = prm.get_bool("Interface loads");
    output.progress_interval       = prm.get_double("Progress interval");
    output.checkpoint_interval     = prm.get_double("Checkpoint interval");
    output.checkpoint_wall_minutes = prm.get_double("Checkpoint wall interval");
    prm.leave_subsection();
    if (output.directory.empty())
      throw InputError("Output/Directory", "must not be empty");

    if (simulation.has_structure())
      {
        prm.enter_subsection("Structure");
        try
          {
            structure.parse_parameters(prm, input_dir);
          }
        catch (const InputError &e)
          {
            prm.leave_subsection();
            throw e.within("Structure");
          }
        prm.leave_subsection();
      }
    if (simulation.has_fluid())
      {
        prm.enter_subsection("Fluid");
        try
          {
            fluid = parse_fluid_parameters(prm);
          }
        catch (const InputError &e)
          {
            prm.leave_subsection();
            throw e.within("Fluid");
          }
        prm.leave_subsection();
      }
    if (simulation.is_coupled())
      {
        prm.enter_subsection("Coupling");
        try
          {
            coupling.parse_parameters(prm);
          }
        catch (const InputError &e)
          {
            prm.leave_subsection();
            throw e.within("Coupling");
          }
        prm.leave_subsection();
      }
  }
} // namespace fsi::app
