// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file solid_fixtures.h
 * @brief Fixtures shared by the structure and coupling unit tests: Parameters from prm text, a coarse gate, a relative comparison.
 */
#ifndef FSI_TESTS_COMMON_SOLID_FIXTURES_H
#define FSI_TESTS_COMMON_SOLID_FIXTURES_H

#include "structure/parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace fsi::structure::testing
{
  /** Parameters of the "Structure" section from the body of that section. */
  inline Parameters
  make_parameters(const std::string &structure_body)
  {
    return Parameters::from_string(structure_body);
  }

  /** A coarse Antoci gate (79 x 5 mm, Q2, 8 x 2 cells, rotated to hang from
   * (0.1, 0.2)) with a velocity field linear in x and y, hence linear on
   * every face: the fixture of the interface and panel-map tests. */
  inline const char *const gate_with_linear_velocity = R"(
set Finite element degree = 2
set Initial velocity = 0.3 + 2*x - 1.5*y; -0.7 + 0.5*x + 3*y
subsection Mesh
  set Length = 0.079
  set Thickness = 0.005
  set Subdivisions along length = 8
  set Subdivisions across thickness = 2
  set Origin = 0.1, 0.2
  set Rotation angle = -90
end
subsection Material
  set Model = linear elastic
  set Density = 1100
  set Young's modulus = 12e6
  set Poisson's ratio = 0.4
end
)";

  /** |a - b| <= rtol |b| (or <= rtol when b == 0). */
  inline ::testing::AssertionResult
  relative_near(const double a, const double b, const double rtol)
  {
    const double scale = std::abs(b) > 0. ? std::abs(b) : 1.;
    if (std::abs(a - b) <= rtol * scale)
      return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << a << " vs " << b << ": relative difference "
                                         << std::abs(a - b) / scale << " > " << rtol;
  }
} // namespace fsi::structure::testing

#endif
