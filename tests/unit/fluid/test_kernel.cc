// SPDX-License-Identifier: LGPL-2.1-or-later
// Wendland C2 kernel: normalization, gradient reproduction, compact support,
// derivative, antisymmetry with R_ij.
#include "fluid/kernel_wendland_c2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fsi::sph;

namespace
{
  // Call f(x_j) for the points of a square lattice of spacing dx that
  // cover a disc of radius R + 2 dx around the origin.
  template <typename F>
  void
  for_lattice(const Real dx, const Real R, F f)
  {
    const int m = static_cast<int>(std::ceil(R / dx)) + 2;
    for (int a = -m; a <= m; ++a)
      for (int b = -m; b <= m; ++b)
        f(Vec2(a * dx, b * dx));
  }
} // namespace

TEST(WendlandC2Kernel, IntegratesToOneOnLattice)
{
  // The analytic integral is 1 (7/pi * 2 pi * 1/14). A lattice sum adds a
  // quadrature error that falls quickly with R/dx: measured (worst of the
  // two offsets) 5.1e-3 at R/dx = 3, 1.2e-3 at 4 and 5.1e-6 at 12. The bounds
  // sit about a factor 2 above; a wrong constant or exponent is off by O(1).
  const Real ratios[3] = {3., 4., 12.}, bounds[3] = {1e-2, 2.5e-3, 1e-5};
  for (int k = 0; k < 3; ++k)
    for (const Vec2 offset : {Vec2(0., 0.), Vec2(0.3, 0.1)})
      {
        const Real dx = 0.01, R = ratios[k] * dx;
        Real       sum = 0.;
        for_lattice(dx, R, [&](const Vec2 &xj) {
          sum += WendlandC2Kernel::value(norm(offset * dx - xj), R) * dx * dx;
        });
        EXPECT_NEAR(sum, 1., bounds[k]) << "R/dx = " << ratios[k];
      }
}

TEST(WendlandC2Kernel, ReproducesGradientOfLinearFieldOnLattice)
{
  // sum_j (phi_j - phi_i) grad_i W_ij omega_j = grad phi for a linear phi,
  // up to the lattice quadrature error (measured, relative to |grad phi|:
  // 2.0e-3 at R/dx = 3, 7.5e-4 at 4, 1.3e-6 at 12; bounds a factor 2 above).
  const Vec2 grad_phi(2.5, -1.25);
  const Real ratios[3] = {3., 4., 12.}, bounds[3] = {4e-3, 1.5e-3, 3e-6};
  for (int k = 0; k < 3; ++k)
    {
      const Real dx = 0.01, R = ratios[k] * dx;
      const Vec2 xi(0.2 * dx, -0.35 * dx);
      Vec2       sum;
      for_lattice(dx, R, [&](const Vec2 &xj) {
        const Real dphi = dot(grad_phi, xj - xi);
        sum += (dphi * dx * dx) * WendlandC2Kernel::gradient(xi - xj, R);
      });
      EXPECT_NEAR(sum.x, grad_phi.x, bounds[k] * norm(grad_phi)) << "R/dx = " << ratios[k];
      EXPECT_NEAR(sum.y, grad_phi.y, bounds[k] * norm(grad_phi)) << "R/dx = " << ratios[k];
    }
}

TEST(WendlandC2Kernel, HasCompactSupport)
{
  const Real R = 0.04;
  EXPECT_GT(WendlandC2Kernel::value(0., R), 0.);
  EXPECT_GT(WendlandC2Kernel::value(0.999 * R, R), 0.);
  EXPECT_EQ(WendlandC2Kernel::value(R, R), 0.);
  EXPECT_EQ(WendlandC2Kernel::value(1.5 * R, R), 0.);
  EXPECT_EQ(WendlandC2Kernel::gradient_factor(R * R, R), 0.);
  EXPECT_EQ(WendlandC2Kernel::gradient_factor(2. * R * R, R), 0.);
  EXPECT_LT(WendlandC2Kernel::gradient_factor(0.25 * R * R, R), 0.);
}

TEST(WendlandC2Kernel, GradientIsDerivativeOfValue)
{
  // Central differences of W: truncation error ~ h^2 W''' ~ 1e-8 relative
  // for h = 1e-6 R; 1e-6 leaves room for rounding.
  const Real R = 0.03;
  for (const Real s : {0.1, 0.3, 0.5, 0.8, 0.95})
    {
      const Real r = s * R, h = 1e-6 * R;
      const Real fd =
        (WendlandC2Kernel::value(r + h, R) - WendlandC2Kernel::value(r - h, R)) / (2. * h);
      EXPECT_NEAR(WendlandC2Kernel::radial_derivative(r, R), fd, 1e-6 * std::abs(fd));
      // grad W = dW/dr x/r, i.e. F = (dW/dr)/r.
      EXPECT_NEAR(WendlandC2Kernel::gradient_factor(r * r, R) * r, fd, 1e-6 * std::abs(fd));
    }
}

TEST(WendlandC2Kernel, GradientIsAntisymmetricWithMixedRadii)
{
  // grad_i W(x_i - x_j, R_ij) = -grad_j W(x_j - x_i, R_ji), bit for bit,
  // when R_ij = (R_i + R_j)/2: the pair forces cancel exactly.
  std::mt19937                         gen(42);
  std::uniform_real_distribution<Real> u(0., 1.);
  int                                  n_inside = 0;
  for (int k = 0; k < 1000; ++k)
    {
      const Vec2 xi(u(gen), u(gen)), xj(u(gen), u(gen));
      const Real Ri = 0.2 + u(gen), Rj = 0.2 + 0.5 * u(gen);
      const Vec2 gij = WendlandC2Kernel::gradient(xi - xj, 0.5 * (Ri + Rj));
      const Vec2 gji = WendlandC2Kernel::gradient(xj - xi, 0.5 * (Rj + Ri));
      EXPECT_EQ(gij.x, -gji.x);
      EXPECT_EQ(gij.y, -gji.y);
      n_inside += (norm_square(gij) > 0.);
    }
  EXPECT_GT(n_inside, 100); // the check saw pairs inside the support
}
