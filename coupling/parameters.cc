// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file parameters.cc
 * @brief Declaration and parsing of the "Coupling" section.
 */
#include "coupling/parameters.h"

#include "common/input_error.h"

#include <deal.II/base/patterns.h>
#include <deal.II/base/point.h>

#include <utility>
#include <vector>

namespace fsi::coupling
{
  namespace Patterns = dealii::Patterns;
  namespace Tools    = dealii::Patterns::Tools;

  // The list entries' types (their grammar is Patterns::Tools::Convert's).
  using Names       = std::vector<std::string>;
  using NamedPoints = std::vector<std::pair<std::string, dealii::Point<2>>>;

  void
  Parameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Wet boundaries", "", *Tools::Convert<Names>::to_pattern(),
                      "Comma-separated boundary parts of the structure mesh that the fluid "
                      "wets (each FE face becomes SPH panels).");
    prm.declare_entry("Panels per face", "1", Patterns::Integer(1, 64),
                      "SPH panels per FE face (equal straight sub-panels).");
    prm.declare_entry("Load method", "force conservative",
                      Patterns::Selection(
                        "averaged pressure|force conservative|energy conservative"),
                      "Fluid load on the panels: 'averaged pressure' (eq. 1), 'force "
                      "conservative' (eqs. 42-44, ghost forces of the first RK stage) or "
                      "'energy conservative' (eqs. 45-49).");
    prm.declare_entry("Epsilon limit", "0.15", Patterns::Double(0., 1.),
                      "Bound on |epsilon| of the energy-conservative loads (eq. 49).");
    prm.declare_entry("Energy balance", "all boundaries",
                      Patterns::Selection("all boundaries|wet panels"),
                      "What the energy-conservative loads balance E_fluid/body against (eq. 48): "
                      "E_body/fluid of 'all boundaries' of the fluid (the paper's eq. 4) or of "
                      "the 'wet panels' only (the rigid walls' share is no work of the solid's "
                      "loads; doc/theory/coupling.md section 3).");
    prm.declare_entry("Energy correction steps", "1", Patterns::Integer(1),
                      "The energy-conservative loads close 1/N of the accumulated gap "
                      "E_body/fluid - E_fluid/body at each step (eq. 48 with the gap divided by "
                      "N; the gap then decays as (1 - 1/N)^n). 1 = the paper's eq. 48.");
    prm.declare_entry("Load time level", "first stage",
                      Patterns::Selection("first stage|step mean"),
                      "Which fluid forces the solid's step takes (force and energy conservative "
                      "loads): 'first stage', those of the fluid's first RK stage, at the start "
                      "of the step (the paper's parallel CPS procedure), or 'step mean', those "
                      "averaged with the RK4 weights over the fluid's step, whose work the fluid "
                      "did (a sequential procedure: the solid steps after the fluid; half a step "
                      "less lag; doc/theory/coupling.md section 2).");
    prm.declare_entry("Concurrent solid", "true", Patterns::Bool(),
                      "Advance the solid while the fluid does RK stages 2-4 (the parallel CPS "
                      "procedure of section 2.3): on a core of its own if the fluid's threads "
                      "leave one free, else on one of the fluid's threads during stage 2. "
                      "Results are the same either way. A distributed solid (Structure/Linear "
                      "solver) always steps after the fluid.");
    prm.declare_entry("Probes", "", *Tools::Convert<NamedPoints>::to_pattern(),
                      "Pressure probes attached to the wet faces (history columns NAME_p): "
                      "'NAME: x, y' items separated by ';', (x, y) a point of a wet face in the "
                      "reference configuration [m]; each moves with the face it lies on, and "
                      "reads the fluid's pressure there (Shepard-normalized, as Fluid/Probes).");
    prm.declare_entry("Instability threshold", "0.1", Patterns::Double(0.),
                      "The coupling is called unstable (paper, section 5) when |E_interface / "
                      "E_TOT| exceeds this; 0 = not checked. One warning line on stderr and in "
                      "log.txt, once per run.");
    prm.declare_entry("Instability growth", "2", Patterns::Double(0.),
                      "... or when |E_interface| grows by more than this factor within "
                      "`Instability window`, once |E_interface / E_TOT| >= `Instability floor`; "
                      "0 = not checked. (The Antoci gate at 2 mm: the averaged-pressure HHT run "
                      "grows by 2 within 2 ms from t = 8 ms, its Newton fails at 16 ms; the "
                      "force-conservative run grows by at most 1.3.)");
    prm.declare_entry("Instability window", "0.002", Patterns::Double(0.),
                      "The time span of `Instability growth` [s].");
    prm.declare_entry("Instability floor", "0.001", Patterns::Double(0.),
                      "|E_interface / E_TOT| below which its growth is not checked (it grows "
                      "from 0 at the first impact).");
    prm.declare_entry("Stop on instability", "false", Patterns::Bool(),
                      "Stop the run (exit status 3, the state reached written with a checkpoint) "
                      "when the coupling is called unstable.");
  }



  void
  Parameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    wet_boundaries = Tools::Convert<Names>::to_value(prm.get("Wet boundaries"));
    if (wet_boundaries.empty())
      throw InputError("Wet boundaries", "a coupled run needs at least one wet boundary part");
    for (std::size_t i = 0; i < wet_boundaries.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (wet_boundaries[i] == wet_boundaries[j])
          throw InputError("Wet boundaries", "'" + wet_boundaries[i] + "' is listed twice");
    panels_per_face    = prm.get_integer("Panels per face");
    load_method_name   = prm.get("Load method");
    load_method        = load_method_name == "averaged pressure"    ? LoadMethod::averaged_pressure
                         : load_method_name == "force conservative" ? LoadMethod::force_conservative
                                                                    : LoadMethod::energy_conservative;
    epsilon_limit      = prm.get_double("Epsilon limit");
    balance_wet_panels = prm.get("Energy balance") == "wet panels";
    correction_steps   = static_cast<unsigned int>(prm.get_integer("Energy correction steps"));
    step_mean_loads    = prm.get("Load time level") == "step mean";
    if (step_mean_loads && load_method == LoadMethod::averaged_pressure)
      throw InputError("Load time level",
                       "'step mean' takes the eq. (44) forces over the fluid's step; the "
                       "averaged pressure of eq. (1) is that of the first RK stage (use 'first "
                       "stage' or Load method = force/energy conservative)");
    concurrent_solid      = prm.get_bool("Concurrent solid");
    instability.threshold = prm.get_double("Instability threshold");
    instability.growth    = prm.get_double("Instability growth");
    instability.window    = prm.get_double("Instability window");
    instability.floor     = prm.get_double("Instability floor");
    stop_on_instability   = prm.get_bool("Stop on instability");
    if (instability.growth > 0. && instability.growth <= 1.)
      throw InputError("Instability growth", "must be above 1 (or 0: not checked)");
    probes.clear();
    for (const auto &[name, position] : Tools::Convert<NamedPoints>::to_value(prm.get("Probes")))
      {
        if (name.empty() || name.find_first_of(" ,\t\"") != std::string::npos)
          throw InputError("Probes", "a probe name must be one word, got '" + name + "'");
        for (const auto &other : probes)
          if (other.name == name)
            throw InputError("Probes", "probe name '" + name + "' is used twice");
        probes.push_back({name, position[0], position[1]});
      }
  }
} // namespace fsi::coupling
