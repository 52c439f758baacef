// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file test_modified_newton.cc
 * @brief Modified Newton (Nonlinear solver/Tangent = when slow) against full
 *        Newton on the rubber gate: the same steps to the solver tolerance,
 *        with fewer factorizations.
 *
 * The Antoci gate of bench/structure_step (neo-Hookean, three-field, nu =
 * 0.4999, Q2 40 x 4) under the hydrostatic pressure of the 0.14 m column
 * applied at t = 0, Newmark alpha_s = -0.3, dt = 5e-5 s (the coupled case's
 * fluid step): a dynamic bending in which the tangent changes with every
 * step.
 */
#include "common/antoci_gate_case.h"
#include "common/solid_fixtures.h"
#include "structure/solid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>

using namespace fsi::structure;
using fsi::structure::testing::make_parameters;

namespace
{
  struct GateRun
  {
    dealii::Vector<double> u, v;
    unsigned int           iterations     = 0;
    unsigned int           factorizations = 0;
    double                 elastic = 0., kinetic = 0.;
  };

  GateRun
  run(const std::string &tangent, const unsigned int steps)
  {
    std::ostringstream log;
    Solid solid(make_parameters(fsi::testing::antoci_gate_case("neo-Hookean", tangent)), log);
    solid.setup();
    GateRun r;
    for (unsigned int k = 0; k < steps; ++k)
      {
        solid.advance(5e-5);
        r.iterations += solid.last_step().newton_iterations;
        r.factorizations += solid.last_step().factorizations;
      }
    r.u       = solid.displacement();
    r.v       = solid.velocity();
    r.elastic = solid.energies().elastic;
    r.kinetic = solid.energies().kinetic;
    return r;
  }

  /** max_i |a_i - b_i| */
  double
  max_difference(const dealii::Vector<double> &a, const dealii::Vector<double> &b)
  {
    dealii::Vector<double> d(a);
    d -= b;
    return d.linfty_norm();
  }
} // namespace



TEST(ModifiedNewton, SameStepsAsFullNewtonWithFewerFactorizations)
{
  // 400 steps = 0.02 s: the free end moves by 44 mm at up to 2.4 m/s (no
  // water holds it back).
  const GateRun full = run("every iteration", 400);
  const GateRun mod  = run("when slow", 400);

  const double du = max_difference(mod.u, full.u), u_scale = full.u.linfty_norm();
  const double dv = max_difference(mod.v, full.v), v_scale = full.v.linfty_norm();
  std::cout << "full Newton: " << full.iterations << " iterations, " << full.factorizations
            << " factorizations; modified: " << mod.iterations << " iterations, "
            << mod.factorizations << " factorizations; max |du| = " << du
            << " m of max |u| = " << u_scale << " m, max |dv| = " << dv << " m/s of " << v_scale
            << " m/s\n";
  // Full Newton factorizes at every iteration.
  EXPECT_EQ(full.factorizations, full.iterations);
  // The runs agree to the Newton tolerance (relative residual 1e-8), far
  // below the motion itself (measured: 7e-10 of max |u|, 8e-9 of max |v|).
  EXPECT_GT(u_scale, 1e-3);
  EXPECT_LE(du, 1e-7 * u_scale);
  EXPECT_LE(dv, 1e-7 * v_scale);
  EXPECT_TRUE(fsi::structure::testing::relative_near(mod.elastic, full.elastic, 1e-7));
  EXPECT_TRUE(fsi::structure::testing::relative_near(mod.kinetic, full.kinetic, 1e-7));
  // At most half the factorizations (measured: 478 against 1173, with 1893
  // residual-only iterations against 1173 full ones).
  EXPECT_LE(2 * mod.factorizations, full.factorizations)
    << mod.factorizations << " against " << full.factorizations << " in 400 steps";
}
