// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file antoci_gate_case.h
 * @brief The Antoci gate alone (Table 2: 79 x 5 mm, rho = 1100, Q2 40 x 4,
 * clamped at its top, E = 12 MPa, nu = 0.4999, Newmark alpha_s = -0.3)
 * under the hydrostatic pressure of the 0.14 m column applied at t = 0: the
 * "Structure" section for bench/structure_step and the modified-Newton unit
 * test.
 */
#ifndef FSI_TESTS_COMMON_ANTOCI_GATE_CASE_H
#define FSI_TESTS_COMMON_ANTOCI_GATE_CASE_H

#include <string>

namespace fsi::testing
{
  /** @p model: Material/Model; @p tangent: Nonlinear solver/Tangent. */
  inline std::string
  antoci_gate_case(const std::string &model, const std::string &tangent = "every iteration")
  {
    return R"(
set Finite element degree = 2
subsection Nonlinear solver
  set Tangent = )" +
           tangent + R"(
end
subsection Mesh
  set Length = 0.079
  set Thickness = 0.005
  set Subdivisions along length = 40
  set Subdivisions across thickness = 4
  set Origin = 0.1, 0.079
  set Rotation angle = -90
end
subsection Material
  set Model = )" +
           model + R"(
  set Density = 1100
  set Young's modulus = 12e6
  set Poisson's ratio = 0.4999
end
subsection Time integration
  set Scheme = Newmark
  set Alpha s = -0.3
end
subsection Boundary conditions
  set Clamped = left
  set Pressure boundaries = bottom
  set Pressure = 1000*9.81*(0.14 - y)
end
)";
  }
} // namespace fsi::testing

#endif
