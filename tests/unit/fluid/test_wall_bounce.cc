// SPDX-License-Identifier: LGPL-2.1-or-later
// Wall slivers: a particle that ends a step a sliver beyond a wall is put
// back (mirrored position, reflected relative normal velocity) with its
// energy change reported; farther beyond, the crossing check still stops.
#include "fluid/errors.h"
#include "fluid/panel_boundary.h"

#include <gtest/gtest.h>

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
  EXPECT_NEAR(b.dE_K, 0., 1e-15);
  EXPECT_NEAR(b.dE_P, 2. * 9.81 * 2e-6, 1e-15);
  ASSERT_EQ(b.panel_energy.size(), 1u);
  EXPECT_NEAR(b.panel_energy[0], b.dE_K + b.dE_P, 1e-18);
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
  EXPECT_NEAR(b.dE_K, 0.5 * (0.25 - 0.01), 1e-15);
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
