// SPDX-License-Identifier: LGPL-2.1-or-later
// Tait equation of state, eq. (8): forward/inverse, reference state, c.
#include "fluid/equation_of_state.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsi::sph;

TEST(TaitEquationOfState, ForwardAndInverseAgree)
{
  const TaitEquationOfState eos(1000., 30.);
  EXPECT_EQ(eos.pressure(1000.), 0.);
  // Round trip through pow(., 1/7): relative 1e-13 is a few ulps.
  for (const Real rho : {950., 990., 1000.5, 1010., 1100.})
    EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-13 * rho);
  for (const Real p : {-5e4, -10., 0., 1177.2, 2e5})
    EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-9 * (std::abs(p) + 1.));
  // eq. (8) at rho = 1.01 rho_0 by hand: 1000 * 900 / 7 * (1.01^7 - 1).
  EXPECT_NEAR(eos.pressure(1010.), 1000. * 900. / 7. * (std::pow(1.01, 7) - 1.), 1e-9);
}

TEST(TaitEquationOfState, SoundSpeedIsSqrtOfDerivative)
{
  // c^2 = dP/drho; central difference with step 1e-4 kg/m^3 is accurate to
  // ~1e-9 relative here.
  const TaitEquationOfState eos(1000., 88.6);
  for (const Real rho : {990., 1000., 1030.})
    {
      const Real h  = 1e-4;
      const Real dp = (eos.pressure(rho + h) - eos.pressure(rho - h)) / (2. * h);
      EXPECT_NEAR(eos.sound_speed(rho), std::sqrt(dp), 1e-7 * std::sqrt(dp));
    }
  EXPECT_EQ(eos.sound_speed(1000.), 88.6);
}
