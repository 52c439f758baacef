// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file fluid_prm_binding.h
 * @brief The only place where the "Fluid" section meets ParameterHandler
 *        (house style C5, rule 2): declares every sph::Parameters field with
 *        its default, pattern and unit, and reads it back.
 */
#ifndef FSI_APP_FLUID_PRM_BINDING_H
#define FSI_APP_FLUID_PRM_BINDING_H

#include "fluid/parameters.h"

#include <deal.II/base/parameter_handler.h>

namespace fsi::app
{
  /** Declares subsection "Fluid" (defaults from sph::Parameters). */
  void declare_fluid_parameters(dealii::ParameterHandler &prm);

  /**
   * Reads subsection "Fluid" and validates it. Throws EntryError with the
   * full path ("Fluid/Speed of sound") for a malformed list or a failed
   * sph::Parameters::validate().
   */
  sph::Parameters parse_fluid_parameters(dealii::ParameterHandler &prm);
} // namespace fsi::app

#endif
