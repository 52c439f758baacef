// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file parameters.h
 * @brief Section "Coupling" of a case file: which FE boundary parts are wet,
 *        how they become SPH panels and how the fluid loads are computed.
 */
#ifndef FSI_COUPLING_PARAMETERS_H
#define FSI_COUPLING_PARAMETERS_H

#include "common/input_error.h"

#include <deal.II/base/parameter_handler.h>

#include "coupling/instability_monitor.h"
#include <stdexcept>

#include <string>
#include <vector>

namespace fsi::coupling
{
  /** Input errors of the coupling: fsi::InputError, the path relative to
   * the "Coupling" section (common/input_error.h). */
  using fsi::InputError;

  /** The three load transfers of the paper. */
  enum class LoadMethod
  {
    averaged_pressure,  ///< eq. (1): F_k = -P_k S_k n_k
    force_conservative, ///< eqs. (42)-(44): ghost forces of the first RK stage
    energy_conservative ///< eqs. (45)-(49): (1 + epsilon) x the eq. (44) forces
  };

  /** A pressure probe attached to a wet face: it moves with the body. */
  struct BodyProbe
  {
    std::string name;           ///< history column NAME_p
    double      x = 0., y = 0.; ///< reference position on a wet face [m]
  };

  struct Parameters
  {
    /** Boundary parts of the FE mesh in contact with the fluid. */
    std::vector<std::string> wet_boundaries;
    /** SPH panels per FE face (each face split into equal straight panels). */
    unsigned int panels_per_face  = 1;
    LoadMethod   load_method      = LoadMethod::force_conservative;
    std::string  load_method_name = "force conservative";
    /** |epsilon| bound of eq. (49). */
    double epsilon_limit = 0.15;
    /** `Energy balance`: eq. (48) balances E_fluid/body against E_body/fluid
     * of all the fluid's boundaries (false, the paper's eq. (4)) or of the
     * wet panels only (true; doc/theory/coupling.md section 3). */
    bool balance_wet_panels = false;
    /** `Energy correction steps` N: eq. (48) closes the accumulated gap in
     * one step (N = 1, the paper) or a 1/N part of it at each step. */
    unsigned int correction_steps = 1;
    /** `Load time level = step mean`: the solid's step takes the fluid's
     * eq. (44) forces averaged with the RK4 weights over the fluid's step
     * (the forces whose work the fluid did), so it steps after the fluid;
     * false (`first stage`, the paper's CPS): the forces of the first RK
     * stage, at t^n, and the solid may step while the fluid does stages
     * 2-4. doc/theory/coupling.md section 2. */
    bool step_mean_loads = false;
    /** Advance the solid while the fluid does RK stages 2-4 (CpsScheme::advance). */
    bool concurrent_solid = true;
    /** `Probes`: pressure probes on the wet faces, moving with them. */
    std::vector<BodyProbe> probes;
    /** `Instability ...`: when the coupling is called unstable. */
    InstabilityCriteria instability;
    /** `Stop on instability`: stop the run (exit 3) when it is. */
    bool stop_on_instability = false;

    /** Declares the entries of section "Coupling" in the current subsection
     * (the caller enters it, as for reading). */
    static void
    declare_parameters(dealii::ParameterHandler &prm);
    /** Reads the entered subsection "Coupling"; throws InputError (path
     * relative to "Coupling"). */
    void
    parse_parameters(dealii::ParameterHandler &prm);
  };
} // namespace fsi::coupling

#endif
