// SPDX-License-Identifier: LGPL-2.1-or-later
// Wall slivers: a particle that ends a step a sliver beyond a wall is put
// back (mirrored position, reflected relative normal velocity) with its
// energy change reported; farther beyond, the crossing check still stops.
// The step of a particle that approaches a wall is bounded so that it ends
// at most a sliver beyond it.
#include "fluid/errors.h"
#include "fluid/panel_boundary.h"
#include "fluid/solver.h"

#include "cases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace fsi::sph;

namespace
{
  PanelBoundary
  floor_moving_up(const Real w)
  {
    // A floor from x = 0 to 1, fluid above, moving with vertical speed w.
    PanelBoundary pb;
    pb.add_group({{{0., 0.}, {1., 0.}, {0., w}, {0., w}}});
    return pb;
  }
} // namespace

TEST(WallBounce, PutsASliverBackWithAnElasticBounceOnAFixedWall)
{
  const PanelBoundary        pb = floor_moving_up(0.);
  std::vector<PanelGeometry> geo;
  pb.geometry_at(0., geo);
  const std::vector<Vec2> before = {{0.5, 1e-4}, {0.25, 0.2}};
  std::vector<Vec2>       after  = {{0.5, -1e-6}, {0.25, 0.1}};
  std::vector<Vec2>       v      = {{1., -0.1}, {0., -1.}};
  const std::vector<Real> mass = {2., 3.}, slack = {1e-5, 1e-5};
  const Vec2              g(0., -9.81);
  const auto              b = pb.bounce_slivers(geo, geo, before, after, v, mass, slack, g, 2);
  EXPECT_EQ(b.n_bounced, 1u);
  EXPECT_FALSE(b.deeper_crossing);
  EXPECT_DOUBLE_EQ(after[0].x, 0.5);
  EXPECT_DOUBLE_EQ(after[0].y, 1e-6);
  EXPECT_DOUBLE_EQ(v[0].x, 1.);
  EXPECT_DOUBLE_EQ(v[0].y, 0.1);
  // The other particle is untouched.
  EXPECT_EQ(after[1].y, 0.1);
  EXPECT_EQ(v[1].y, -1.);
  // A fixed wall: kinetic energy kept; the particle rose by 2e-6 m.
  EXPECT_NEAR(b.dE_K.value(), 0., 1e-15);
  EXPECT_NEAR(b.dE_P.value(), 2. * 9.81 * 2e-6, 1e-15);
  ASSERT_EQ(b.panel_energy.size(), 1u);
  EXPECT_NEAR(b.panel_energy[0].value(), b.dE_K.value() + b.dE_P.value(), 1e-18);
  const std::vector<std::uint32_t> id = {0, 1};
  EXPECT_NO_THROW(pb.check_crossing(geo, geo, before, after, id, 2, 0.));
}



TEST(WallBounce, ReflectsTheVelocityRelativeToAMovingWall)
{
  const PanelBoundary        pb = floor_moving_up(0.2);
  std::vector<PanelGeometry> geo;
  pb.geometry_at(0., geo);
  const std::vector<Vec2> before = {{0.5, 1e-4}};
  std::vector<Vec2>       after  = {{0.5, -1e-6}};
  std::vector<Vec2>       v      = {{0., -0.1}};
  const auto b = pb.bounce_slivers(geo, geo, before, after, v, {1.}, {1e-5}, Vec2(), 1);
  EXPECT_EQ(b.n_bounced, 1u);
  // Relative normal velocity -0.3 becomes +0.3: v = 0.2 + 0.3.
  EXPECT_NEAR(v[0].y, 0.5, 1e-15);
  EXPECT_NEAR(b.dE_K.value(), 0.5 * (0.25 - 0.01), 1e-15);
}



TEST(WallBounce, LeavesFartherCrossingsToTheCrossingCheck)
{
  const PanelBoundary        pb = floor_moving_up(0.);
  std::vector<PanelGeometry> geo;
  pb.geometry_at(0., geo);
  const std::vector<Vec2> before = {{0.5, 1e-4}};
  std::vector<Vec2>       after  = {{0.5, -1e-4}};
  std::vector<Vec2>       v      = {{0., -1.}};
  const auto b = pb.bounce_slivers(geo, geo, before, after, v, {1.}, {1e-5}, Vec2(), 1);
  EXPECT_EQ(b.n_bounced, 0u);
  EXPECT_TRUE(b.deeper_crossing);
  EXPECT_EQ(after[0].y, -1e-4);
  EXPECT_THROW(pb.check_crossing(geo, geo, before, after, {7}, 1, 0.), RuntimeError);
}



TEST(WallApproach, BoundsTheStepByTheDistanceAndSlackOverTheSpeedOfApproach)
{
  // Floor y = 0 on [0, 1] moving up at 0.5 m/s; R = 0.04, slack 0.0125 R.
  const PanelBoundary        pb = floor_moving_up(0.5);
  std::vector<PanelGeometry> geo;
  pb.geometry_at(0., geo);
  const auto dt_of = [&](const Vec2 &x, const Vec2 &v) {
    const std::vector<Vec2> xs{x}, vs{v};
    const std::vector<Real> R{0.04};
    const ParticleView      one{xs.data(), vs.data(), nullptr, nullptr, nullptr, R.data(), 1};
    return PanelBoundary::approach_time_step(geo, one, 0.0125, 0.5);
  };
  const Real inf = std::numeric_limits<Real>::infinity();
  // d = 0.002, slack 5e-4, approach 2 + 0.5 m/s relative to the floor.
  EXPECT_NEAR(dt_of({0.5, 0.002}, {0.3, -2.}), 0.5 * 0.0025 / 2.5, 1e-16);
  // Rising slower than the floor: the floor catches up at 0.1 m/s.
  EXPECT_NEAR(dt_of({0.5, 0.002}, {0., 0.4}), 0.5 * 0.0025 / 0.1, 1e-15);
  // Rising faster: moving away from it.
  EXPECT_EQ(dt_of({0.5, 0.002}, {0., 0.6}), inf);
  // Beyond R, beside the panel, or on its dry side: no bound.
  EXPECT_EQ(dt_of({0.5, 0.041}, {0., -2.}), inf);
  EXPECT_EQ(dt_of({1.01, 0.002}, {0., -2.}), inf);
  EXPECT_EQ(dt_of({0.5, -0.002}, {0., -2.}), inf);
  // Of several particles the smallest bound, the same in any order.
  const std::vector<Vec2> xs{{0.2, 0.01}, {0.5, 0.002}, {0.7, 0.03}};
  const std::vector<Vec2> vs{{0., -4.}, {0., -2.}, {0., 1.}};
  const std::vector<Real> R(3, 0.04);
  const ParticleView      three{xs.data(), vs.data(), nullptr, nullptr, nullptr, R.data(), 3};
  EXPECT_NEAR(PanelBoundary::approach_time_step(geo, three, 0.0125, 0.5),
              std::min(0.5 * 0.0105 / 4.5, 0.5 * 0.0025 / 2.5), 1e-16);
}



namespace
{
  /** One particle at (0.5, 0.005), dx/2 above the floor of a tank, shot at
   * it at 20 m/s: R = 0.04, dt of eq. (9) 5e-4 s, in which it would move
   * 0.01 m, twice its distance to the floor. */
  Parameters
  particle_shot_at_the_floor(const Real approach_factor)
  {
    Parameters p;
    p.scheme               = "Riemann";
    p.speed_of_sound       = 30.;
    p.gravity              = {0., 0.};
    p.particle_spacing     = 0.01;
    p.kernel_radius_ratio  = 4.;
    p.walls                = {test::open_tank(1., 1.)};
    p.fluid_blocks         = {{{{0.495, 0.}, {0.505, 0.01}}, {0., -20.}}};
    p.wall_approach_factor = approach_factor;
    return p;
  }
} // namespace

TEST(WallApproach, AParticleShotAtTheFloorNeverEndsAStepBeyondIt)
{
  Solver fast(particle_shot_at_the_floor(0.));
  fast.initialize();
  EXPECT_NEAR(fast.stable_time_step(), 5e-4, 1e-15);
  EXPECT_THROW(fast.step(fast.stable_time_step()), RuntimeError);

  Solver bounded(particle_shot_at_the_floor(0.5));
  bounded.initialize();
  // 0.5 (d + 0.05 dx) / v_n.
  EXPECT_NEAR(bounded.stable_time_step(), 0.5 * 0.0055 / 20., 1e-15);
  for (int s = 0; s < 40; ++s)
    {
      ASSERT_NO_THROW(bounded.step(bounded.stable_time_step())) << "step " << s;
      EXPECT_GT(bounded.particles().position[0].y, 0.) << "step " << s;
    }
  // It came back up: the floor (its ghost, or a bounce) turned it round.
  EXPECT_GT(bounded.particles().velocity[0].y, 0.);
}
