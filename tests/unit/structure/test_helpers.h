// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file test_helpers.h
 * @brief Building structure::Parameters from prm text in unit tests.
 */
#pragma once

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
