// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file kernel_wendland_c2.cc
 * @brief Kernel value and radial derivative of the Wendland C2 kernel.
 */
#include "fluid/kernel_wendland_c2.h"

namespace fsi::sph
{
  Real
  WendlandC2Kernel::value(const Real r, const Real R)
  {
    const Real s = r / R;
    if (s >= 1.)
      return 0.;
    const Real q = 1. - s;
    // doc/theory/sph.md eq. (K1)
    return normalization / (R * R) * q * q * q * q * (1. + 4. * s);
  }



  Real
  WendlandC2Kernel::radial_derivative(const Real r, const Real R)
  {
    const Real s = r / R;
    if (s >= 1.)
      return 0.;
    const Real q = 1. - s;
    // d/dr [(1-s)^4 (1+4s)] = -20 s (1-s)^3 / R
    return -gradient_constant / (R * R * R) * s * q * q * q;
  }
} // namespace fsi::sph
