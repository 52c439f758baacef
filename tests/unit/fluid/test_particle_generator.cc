// SPDX-License-Identifier: LGPL-2.1-or-later
// Particle generator (hydrostatic blocks, nested resolution zones), the
// particle container's reorder(), and a mixed-resolution run.
#include "fluid/equation_of_state.h"
#include "fluid/particle_generator.h"
#include "fluid/solver.h"

#include "cases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace fsi::sph;

TEST(ParticleGenerator, FillsABlockWithAHydrostaticLattice)
{
  const Parameters  p = test::hydrostatic_column("Riemann", 0.005);
  const ParticleSet s = ParticleGenerator(p).generate();
  ASSERT_EQ(s.n_owned(), 20u * 28u);
  const TaitEquationOfState eos(p.reference_density, p.speed_of_sound);
  Real                      area = 0.;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    {
      area += s.volume[i];
      // P = rho_0 g (H - y), rho from eq. (8), omega = dx^2, R = 4 dx.
      const Real p_exact = 1000. * 9.81 * (0.14 - s.position[i].y);
      EXPECT_NEAR(s.pressure[i], p_exact, 1e-9 * p_exact);
      EXPECT_NEAR(eos.pressure(s.density[i]), s.pressure[i], 1e-9 * (p_exact + 1.));
      EXPECT_DOUBLE_EQ(s.radius[i], 0.02);
    }
  // The volumes tile the block: 0.1 x 0.14 m^2 (rounding only).
  EXPECT_NEAR(area, 0.1 * 0.14, 1e-14);
}

TEST(ParticleGenerator, NestedZonesHaveTheirOwnSpacingAndTileTheBlock)
{
  Parameters p  = test::dam_break("Riemann");
  const Real dx = p.particle_spacing, L = 0.146;
  // Edges on the coarser lattice: [0, 8dx] x [0, 6dx] at dx/2, inside it
  // [0, 4dx] x [0, 2dx] at dx/4.
  p.resolution_zones = {{{{0., 0.}, {8. * dx, 6. * dx}}, 0.5 * dx},
                        {{{0., 0.}, {4. * dx, 2. * dx}}, 0.25 * dx}};
  ASSERT_NO_THROW(p.validate());
  const ParticleGenerator gen(p);
  EXPECT_DOUBLE_EQ(gen.spacing_at({0.5 * dx, 0.5 * dx}), 0.25 * dx);
  EXPECT_DOUBLE_EQ(gen.spacing_at({6. * dx, 0.5 * dx}), 0.5 * dx);
  EXPECT_DOUBLE_EQ(gen.spacing_at({10. * dx, 10. * dx}), dx);
  const ParticleSet           s = gen.generate();
  std::map<long, std::size_t> count; // by R / dx in quarters
  Real                        area = 0.;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    {
      ++count[std::lround(4. * s.radius[i] / (4. * dx))];
      area += s.volume[i];
    }
  // Coarse: 15 x 30 - 8 x 6; medium: 16 x 12 - 8 x 4; fine: 16 x 8.
  EXPECT_EQ(count[4], 15u * 30u - 48u);
  EXPECT_EQ(count[2], 16u * 12u - 32u);
  EXPECT_EQ(count[1], 16u * 8u);
  EXPECT_NEAR(area, L * 2. * L, 1e-12 * L * L);
}

TEST(ParticleSet, ReorderPermutesEveryField)
{
  ParticleSet s;
  for (int k = 0; k < 5; ++k)
    s.add_owned({Real(k), 0.}, {0., Real(k)}, 1000. + k, 10. * k, 2. + k, 0.1 * (k + 1));
  s.reorder({4, 2, 0, 1, 3});
  const std::uint32_t expected[5] = {4, 2, 0, 1, 3};
  for (int k = 0; k < 5; ++k)
    {
      const Real e = expected[k];
      EXPECT_EQ(s.id[k], expected[k]);
      EXPECT_EQ(s.position[k].x, e);
      EXPECT_EQ(s.velocity[k].y, e);
      EXPECT_EQ(s.density[k], 1000. + e);
      EXPECT_EQ(s.pressure[k], 10. * e);
      EXPECT_EQ(s.mass[k], 2. + e);
      EXPECT_EQ(s.volume[k], (2. + e) / (1000. + e));
      EXPECT_EQ(s.radius[k], 0.1 * (e + 1));
    }
}

TEST(VariableResolution, MixedRadiiKeepTheEnergyClosureAndTheForceBalance)
{
  // The dam break with the lower half of the column at dx/2: fine and coarse
  // particles interact through R_ij = (R_i + R_j)/2, which keeps every pair
  // term antisymmetric, so eq. (28) still closes to round-off and the panel
  // forces still balance the boundary force on the fluid.
  Parameters p       = test::dam_break("Riemann");
  const Real dx      = p.particle_spacing;
  p.resolution_zones = {{{{0., 0.}, {15. * dx, 14. * dx}}, 0.5 * dx}};
  Solver s(p);
  s.initialize();
  EXPECT_EQ(s.diagnostics().n_particles, 15u * 16u + 30u * 28u);
  Real max_closure = 0., max_em = 0., max_f_err = 0., f_scale = 0.;
  for (int k = 0; k < 300; ++k)
    {
      s.step(s.stable_time_step());
      const Diagnostics d = s.diagnostics();
      max_closure         = std::max(max_closure, std::abs(d.closure));
      max_em              = std::max(max_em, std::abs(d.E_M));
      Vec2 f;
      for (const PanelLoad &l : s.panel_loads(0))
        {
          f += l.force;
          f_scale = std::max(f_scale, norm(l.force));
        }
      max_f_err = std::max(max_f_err, norm(f + d.boundary_force));
    }
  const Diagnostics d = s.diagnostics();
  std::printf("mixed radii: t = %.3f s, max|closure|/max|E_M| = %.2e, E_K = %.3f J/m, "
              "force balance error %.2e N/m (forces up to %.2e)\n",
              d.time, max_closure / max_em, d.E_K, max_f_err, f_scale);
  EXPECT_LE(max_closure, 1e-6 * max_em);
  EXPECT_LE(max_f_err, 1e-9 * f_scale);
  EXPECT_GT(d.E_K, 0.05 * max_em); // the column did collapse
}
