// SPDX-License-Identifier: LGPL-2.1-or-later
// Linearized acoustic Riemann solver and limiters.
#include "fluid/riemann_solver.h"

#include <gtest/gtest.h>

#include <random>

using namespace fsi::sph;

TEST(LinearizedRiemannSolver, SatisfiesBothCharacteristicRelations)
{
  // Linear acoustics with impedance Z: the interface state lies on the
  // right-going characteristic of L (P + Z u) and the left-going one of R
  // (P - Z u). Exact up to rounding of terms of size Z |u| + |P|.
  std::mt19937                         gen(7);
  std::uniform_real_distribution<Real> u(-1., 1.);
  for (int k = 0; k < 100; ++k)
    {
      const Real Z  = 1000. * 30. * (1. + 0.1 * u(gen));
      const Real pl = 1e4 * u(gen), pr = 1e4 * u(gen);
      const Real ul = u(gen), ur = u(gen);
      const auto s   = solve_linearized_riemann(pl, ul, pr, ur, Z);
      const Real tol = 1e-12 * (1e4 + Z);
      EXPECT_NEAR(s.pressure + Z * s.velocity, pl + Z * ul, tol);
      EXPECT_NEAR(s.pressure - Z * s.velocity, pr - Z * ur, tol);
    }
}

TEST(LinearizedRiemannSolver, IsSymmetric)
{
  // Swapping the sides and reversing the axis gives the same P_e and -u_e,
  // bit for bit (needed for the pairwise conservation of eq. 33).
  std::mt19937                         gen(11);
  std::uniform_real_distribution<Real> u(-1., 1.);
  for (int k = 0; k < 100; ++k)
    {
      const Real Z  = 3e4;
      const Real pl = 1e3 * u(gen), pr = 1e3 * u(gen), ul = u(gen), ur = u(gen);
      const auto a = solve_linearized_riemann(pl, ul, pr, ur, Z);
      const auto b = solve_linearized_riemann(pr, -ur, pl, -ul, Z);
      EXPECT_EQ(a.pressure, b.pressure);
      EXPECT_EQ(a.velocity, -b.velocity);
    }
}

TEST(LinearizedRiemannSolver, SimpleAcousticStates)
{
  const Real Z = 1000. * 30.;
  // Uniform state: nothing happens.
  auto s = solve_linearized_riemann(500., 0.2, 500., 0.2, Z);
  EXPECT_DOUBLE_EQ(s.pressure, 500.);
  EXPECT_DOUBLE_EQ(s.velocity, 0.2);
  // Two streams colliding at +-1 m/s: P_e = Z, u_e = 0 (water hammer).
  s = solve_linearized_riemann(0., 1., 0., -1., Z);
  EXPECT_DOUBLE_EQ(s.pressure, Z);
  EXPECT_DOUBLE_EQ(s.velocity, 0.);
  // Pressure jump at rest: u_e = dP / (2Z), P_e = mean.
  s = solve_linearized_riemann(2e3, 0., 0., 0., Z);
  EXPECT_DOUBLE_EQ(s.pressure, 1e3);
  EXPECT_DOUBLE_EQ(s.velocity, 2e3 / (2. * Z));
}

TEST(SlopeLimiter, IsOddExactOnLinearDataAndZeroAtExtrema)
{
  for (const Limiter l : {Limiter::minmod, Limiter::van_leer})
    {
      EXPECT_EQ(limit_slope(0.3, 0.3, l), 0.3);
      EXPECT_EQ(limit_slope(0.3, -0.1, l), 0.);
      EXPECT_EQ(limit_slope(0.3, 0.1, l), -limit_slope(-0.3, -0.1, l));
      EXPECT_LE(limit_slope(0.3, 0.1, l), 2. * 0.1);
    }
  EXPECT_EQ(limit_slope(0.3, 0.1, Limiter::minmod), 0.1);
  EXPECT_DOUBLE_EQ(limit_slope(0.3, 0.1, Limiter::van_leer), 2. * 0.03 / 0.4);
}
