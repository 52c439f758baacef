// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file parameters.cc
 * @brief Declaration and parsing of the "Coupling" section.
 */
#include "coupling/parameters.h"

#include "structure/parameters.h"

#include <stdexcept>

namespace fsi::coupling
{
  namespace Patterns = dealii::Patterns;

  void
  Parameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Wet boundaries", "", Patterns::Anything(),
                      "Comma-separated boundary parts of the structure mesh that the fluid "
                      "wets (each FE face becomes SPH panels).");
    prm.declare_entry("Panels per face", "1", Patterns::Integer(1, 64),
                      "SPH panels per FE face (equal straight sub-panels).");
    prm.declare_entry("Load method", "force conservative",
                      Patterns::Selection("averaged pressure|force conservative|energy conservative"),
                      "Fluid load on the panels: 'averaged pressure' (eq. 1), 'force "
                      "conservative' (eqs. 42-44, ghost forces of the first RK stage) or "
                      "'energy conservative' (eqs. 45-49).");
    prm.declare_entry("Epsilon limit", "0.15", Patterns::Double(0., 1.),
                      "Bound on |epsilon| of the energy-conservative loads (eq. 49).");
    prm.declare_entry("Concurrent solid", "true", Patterns::Bool(),
                      "Advance the solid while the fluid does RK stages 2-4 (the parallel CPS "
                      "procedure of section 2.3): on a core of its own if the fluid's threads "
                      "leave one free, else on one of the fluid's threads during stage 2. "
                      "Results are the same either way.");
    prm.declare_entry("Probes", "", Patterns::Anything(),
                      "Pressure probes attached to the wet faces (history columns NAME_p): "
                      "'NAME: x, y' items separated by ';', (x, y) a point of a wet face in the "
                      "reference configuration [m]; each moves with the face it lies on, and "
                      "reads the fluid's pressure there (Shepard-normalized, as Fluid/Probes).");
  }



  void
  Parameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    wet_boundaries.clear();
    for (const auto &name : structure::split_list(prm.get("Wet boundaries"), ','))
      if (!name.empty())
        wet_boundaries.push_back(name);
    if (wet_boundaries.empty())
      throw InputError("Wet boundaries", "a coupled run needs at least one wet boundary part");
    for (std::size_t i = 0; i < wet_boundaries.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (wet_boundaries[i] == wet_boundaries[j])
          throw InputError("Wet boundaries", "'" + wet_boundaries[i] + "' is listed twice");
    panels_per_face  = prm.get_integer("Panels per face");
    load_method_name = prm.get("Load method");
    load_method      = load_method_name == "averaged pressure"  ? LoadMethod::averaged_pressure :
                       load_method_name == "force conservative" ? LoadMethod::force_conservative :
                                                                  LoadMethod::energy_conservative;
    epsilon_limit    = prm.get_double("Epsilon limit");
    concurrent_solid = prm.get_bool("Concurrent solid");
    probes.clear();
    for (const auto &item : structure::split_list(prm.get("Probes"), ';'))
      {
        const auto colon = item.find(':');
        const auto xy    = colon == std::string::npos ? std::vector<std::string>()
                                                      : structure::split_list(item.substr(colon + 1), ',');
        if (xy.size() != 2)
          throw InputError("Probes", "expected 'NAME: x, y', got '" + item + "'");
        BodyProbe probe;
        probe.name = structure::trim(item.substr(0, colon));
        if (probe.name.empty() || probe.name.find_first_of(" ,\t\"") != std::string::npos)
          throw InputError("Probes", "a probe name must be one word, got '" + probe.name + "'");
        for (const auto &other : probes)
          if (other.name == probe.name)
            throw InputError("Probes", "probe name '" + probe.name + "' is used twice");
        try
          {
            std::size_t used_x = 0, used_y = 0;
            probe.x = std::stod(xy[0], &used_x);
            probe.y = std::stod(xy[1], &used_y);
            if (used_x != xy[0].size() || used_y != xy[1].size())
              throw std::invalid_argument(item);
          }
        catch (const std::exception &)
          {
            throw InputError("Probes", "probe '" + probe.name + "': '" +
                                         item.substr(colon + 1) + "' is not two numbers");
          }
        probes.push_back(probe);
      }
  }
} // namespace fsi::coupling
