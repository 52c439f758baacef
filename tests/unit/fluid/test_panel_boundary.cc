// SPDX-License-Identifier: LGPL-2.1-or-later
// Ghost particles: mirror geometry at corners and joints, ghost velocity and
// pressure (eqs. 16-17), eq. (1) averaging and the wall crossing check.
#include "fluid/errors.h"
#include "fluid/panel_boundary.h"
#include "fluid/solver.h"

#include "cases.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsi::sph;

namespace
{
  struct OneParticle
  {
    std::vector<Vec2> x, v;
    std::vector<Real> rho, p, omega, R;

    OneParticle(const Vec2 &pos, const Vec2 &vel, const Real radius)
      : x{pos}
      , v{vel}
      , rho{1000.}
      , p{500.}
      , omega{1e-4}
      , R{radius}
    {
    }
  };

  GhostSet
  ghosts_of(const PanelBoundary &pb, const OneParticle &q, const Vec2 &g = Vec2(0., -9.81),
            std::vector<ExactSum> *psum = nullptr, std::vector<std::uint64_t> *pcount = nullptr)
  {
    std::vector<PanelGeometry> geo;
    pb.geometry_at(0., geo);
    PanelBoundary::GhostOptions opt;
    opt.gravity      = g;
    opt.cutoff_extra = q.R[0];
    GhostSet           gs;
    const ParticleView one{q.x.data(), q.v.data(), q.rho.data(), q.p.data(), q.omega.data(),
                           q.R.data(), 1};
    pb.build_ghosts(geo, one, opt, gs, psum, pcount);
    return gs;
  }

  PanelBoundary
  corner_walls()
  {
    // Left wall downwards, then the bottom to the right: fluid in x, y > 0.
    PanelBoundary pb;
    pb.add_group({{{0., 1.}, {0., 0.}, {}, {}}, {{0., 0.}, {1., 0.}, {}, {}}});
    return pb;
  }
} // namespace

TEST(PanelBoundary, MirrorsAcrossBothWallsAndTheCornerNearACorner)
{
  const PanelBoundary pb = corner_walls();
  const OneParticle   q({0.1, 0.2}, {0.3, -0.4}, 0.5);
  const GhostSet      gs = ghosts_of(pb, q);
  ASSERT_EQ(gs.size(), 3u);
  // Across the left wall, across the bottom, across both (the corner).
  const Vec2 expected[3] = {{-0.1, 0.2}, {0.1, -0.2}, {-0.1, -0.2}};
  for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(gs.position[k].x, expected[k].x, 1e-15);
      EXPECT_NEAR(gs.position[k].y, expected[k].y, 1e-15);
    }
  // eq. (17) at a fixed wall: the normal velocity is reversed.
  EXPECT_NEAR(gs.velocity[0].x, -0.3, 1e-15);
  EXPECT_NEAR(gs.velocity[0].y, -0.4, 1e-15);
  EXPECT_NEAR(gs.velocity[1].x, 0.3, 1e-15);
  EXPECT_NEAR(gs.velocity[1].y, 0.4, 1e-15);
  EXPECT_NEAR(gs.velocity[2].x, -0.3, 1e-15);
  EXPECT_NEAR(gs.velocity[2].y, 0.4, 1e-15);
  // eq. (16): P_G = P_i - rho_i (g.n) [(x_i - x_G).n]; zero across the
  // vertical wall, rho g 2d across the bottom and the corner.
  EXPECT_NEAR(gs.pressure[0], 500., 1e-12);
  EXPECT_NEAR(gs.pressure[1], 500. + 1000. * 9.81 * 0.4, 1e-9);
  EXPECT_NEAR(gs.pressure[2], 500. + 1000. * 9.81 * 0.4, 1e-9);
  EXPECT_EQ(gs.panel_b[0], -1);
  EXPECT_EQ(gs.panel_b[2], 1);
}

TEST(PanelBoundary, OneGhostAwayFromTheCornerAndNoneOutOfReach)
{
  const PanelBoundary pb = corner_walls();
  EXPECT_EQ(ghosts_of(pb, OneParticle({0.8, 0.1}, {}, 0.3)).size(), 1u);
  // Ghosts only for d < (R_i + cutoff_extra)/2 = 0.1 here: none at d = 0.15.
  EXPECT_EQ(ghosts_of(pb, OneParticle({0.8, 0.15}, {}, 0.1)).size(), 0u);
  // On the dry side: no ghost.
  EXPECT_EQ(ghosts_of(pb, OneParticle({0.8, -0.05}, {}, 0.3)).size(), 0u);
}

TEST(PanelBoundary, OneGhostAtAJointOfCollinearOrNearlyCollinearPanels)
{
  PanelBoundary flat;
  flat.add_group({{{0., 0.}, {0.5, 0.}, {}, {}}, {{0.5, 0.}, {1., 0.}, {}, {}}});
  // Exactly above the joint: the first panel's end point is excluded.
  EXPECT_EQ(ghosts_of(flat, OneParticle({0.5, 0.1}, {}, 0.3)).size(), 1u);
  // A concave 10 degree kink: the particle projects onto both panels, but
  // only the closer panel mirrors it.
  PanelBoundary kink;
  const Real    a = 10. * M_PI / 180.;
  kink.add_group({{{0., 0.}, {0.5, 0.}, {}, {}},
                  {{0.5, 0.}, {0.5 + 0.5 * std::cos(a), 0.5 * std::sin(a)}, {}, {}}});
  const GhostSet gs = ghosts_of(kink, OneParticle({0.49, 0.1}, {}, 0.3));
  ASSERT_EQ(gs.size(), 1u);
  EXPECT_EQ(gs.panel_a[0], 0); // d_0 = 0.1 < d_1 = 0.1 cos a + 0.01 sin a = 0.1002
}

TEST(PanelBoundary, BesideOneFaceOfABodyTheGhostsOfTheNextFaceAreNotSeen)
{
  // A body's upstream face (up along x = 0), its top (y = 1) and its
  // downstream face (down along x = 1): fluid on the left of each panel, two
  // convex 90 degree corners. Kernel radius 0.3, so a particle up to 0.15
  // behind a line still sees that line's ghosts.
  PanelBoundary body;
  body.add_group(
    {{{0., 0.}, {0., 1.}, {}, {}}, {{0., 1.}, {1., 1.}, {}, {}}, {{1., 1.}, {1., 0.}, {}, {}}});
  std::vector<PanelGeometry> geo;
  body.geometry_at(0., geo);
  const Real behind = 0.15;
  for (const bool open : {false, true})
    {
      SCOPED_TRACE(open ? "open ends" : "closed ends");
      // Beside the upstream face, 0.01 below the top's line: its own face's
      // ghosts, not those of the water over the top (they fill the same
      // corner of the body and can be as close as zero).
      EXPECT_TRUE(PanelBoundary::sees_ghost(geo, 0, Vec2(-0.01, 0.99), behind, open));
      EXPECT_FALSE(PanelBoundary::sees_ghost(geo, 1, Vec2(-0.01, 0.99), behind, open));
      // Over the top near either corner: the top's ghosts only.
      EXPECT_TRUE(PanelBoundary::sees_ghost(geo, 1, Vec2(0.01, 1.01), behind, open));
      EXPECT_FALSE(PanelBoundary::sees_ghost(geo, 0, Vec2(0.01, 1.01), behind, open));
      EXPECT_FALSE(PanelBoundary::sees_ghost(geo, 2, Vec2(0.99, 1.01), behind, open));
      // A sliver just inside the top, away from the corners: the top's.
      EXPECT_TRUE(PanelBoundary::sees_ghost(geo, 1, Vec2(0.5, 0.99), behind, open));
      // Farther than 'behind' beyond a line: never.
      EXPECT_FALSE(PanelBoundary::sees_ghost(geo, 1, Vec2(0.5, 0.8), behind, open));
    }
  // In the wedge of the corner (above the top's line, left of the face's):
  // with closed ends both faces' ghosts (a kernel-wide wall), with open
  // ends neither (off the chain at a convex joint).
  for (const std::int32_t p : {0, 1})
    {
      EXPECT_TRUE(PanelBoundary::sees_ghost(geo, p, Vec2(-0.01, 1.01), behind, false));
      EXPECT_FALSE(PanelBoundary::sees_ghost(geo, p, Vec2(-0.01, 1.01), behind, true));
    }

  // At a concave corner (a tank's) and at a joint of a flat wall, a particle
  // near one wall still sees the ghosts of the other: unchanged.
  const PanelBoundary        tank = corner_walls();
  std::vector<PanelGeometry> tank_geo;
  tank.geometry_at(0., tank_geo);
  for (const bool open : {false, true})
    {
      EXPECT_TRUE(PanelBoundary::sees_ghost(tank_geo, 0, Vec2(0.1, 0.02), behind, open));
      EXPECT_TRUE(PanelBoundary::sees_ghost(tank_geo, 1, Vec2(0.02, 0.1), behind, open));
    }
  PanelBoundary flat;
  flat.add_group({{{0., 0.}, {0.5, 0.}, {}, {}}, {{0.5, 0.}, {1., 0.}, {}, {}}});
  std::vector<PanelGeometry> flat_geo;
  flat.geometry_at(0., flat_geo);
  for (const bool open : {false, true})
    EXPECT_TRUE(PanelBoundary::sees_ghost(flat_geo, 1, Vec2(0.3, -0.01), behind, open));
}

TEST(PanelBoundary, InTheWedgeOfAConvexJointAParticleGetsItsPointImage)
{
  // The body of the test above, its top moving at V: a particle in the
  // wedge outside the corner (0, 1) gets, with point images (`Free wall
  // ends = open`), the ghost x_G = 2 c - x_i, v_G = 2 V - v_i, P_G by
  // eq. (16); without them, none (the open ends of the old rule left the
  // corner without any wall: a particle walked into the body there).
  const Vec2    V(0.2, -0.1);
  PanelBoundary body;
  body.add_group(
    {{{0., 0.}, {0., 1.}, V, V}, {{0., 1.}, {1., 1.}, V, V}, {{1., 1.}, {1., 0.}, V, V}});
  std::vector<PanelGeometry> geo;
  body.geometry_at(0., geo);
  const OneParticle           q({-0.03, 1.04}, {0.5, -0.5}, 0.3);
  PanelBoundary::GhostOptions opt;
  opt.gravity      = {0., -9.81};
  opt.cutoff_extra = q.R[0];
  const ParticleView one{q.x.data(), q.v.data(), q.rho.data(), q.p.data(), q.omega.data(),
                         q.R.data(), 1};
  GhostSet           gs;
  body.build_ghosts(geo, one, opt, gs, nullptr, nullptr);
  EXPECT_EQ(gs.size(), 0u);
  opt.point_images = true;
  body.build_ghosts(geo, one, opt, gs, nullptr, nullptr);
  ASSERT_EQ(gs.size(), 1u);
  EXPECT_NEAR(gs.position[0].x, 0.03, 1e-15);
  EXPECT_NEAR(gs.position[0].y, 0.96, 1e-15);
  EXPECT_NEAR(gs.velocity[0].x, 2. * V.x - 0.5, 1e-15);
  EXPECT_NEAR(gs.velocity[0].y, 2. * V.y + 0.5, 1e-15);
  EXPECT_NEAR(gs.pressure[0], 500. + 1000. * 9.81 * 0.08, 1e-9);
  EXPECT_EQ(gs.panel_a[0], 0);
  EXPECT_EQ(gs.panel_b[0], 1);
  EXPECT_TRUE(PanelBoundary::is_point_image(geo, 0, 1));
  // Seen only from the same wedge: not from beside either face.
  EXPECT_TRUE(PanelBoundary::in_joint_wedge(geo, 0, 1, Vec2(-0.05, 1.01)));
  EXPECT_FALSE(PanelBoundary::in_joint_wedge(geo, 0, 1, Vec2(-0.05, 0.99)));
  EXPECT_FALSE(PanelBoundary::in_joint_wedge(geo, 0, 1, Vec2(0.01, 1.05)));
  // A concave corner (the tank's) has no point image: its double mirror.
  const PanelBoundary        tank = corner_walls();
  std::vector<PanelGeometry> tank_geo;
  tank.geometry_at(0., tank_geo);
  EXPECT_FALSE(PanelBoundary::is_point_image(tank_geo, 0, 1));
  // Out of reach of the joint (|x - c| >= the cutoff): none.
  const OneParticle  far({-0.25, 1.25}, {}, 0.3);
  const ParticleView far_view{
    far.x.data(), far.v.data(), far.rho.data(), far.p.data(), far.omega.data(), far.R.data(), 1};
  body.build_ghosts(geo, far_view, opt, gs, nullptr, nullptr);
  EXPECT_EQ(gs.size(), 0u);
}

TEST(PanelBoundary, GhostVelocityIsMirroredAboutTheWallVelocity)
{
  // A vertical piston at x = 0 moving with +1 m/s (fluid at x > 0), eq. (17):
  // v_G.n = 2 V.n - v.n, tangential part kept.
  PanelBoundary pb;
  pb.add_group({{{0., 1.}, {0., 0.}, {1., 0.}, {1., 0.}}});
  const GhostSet gs = ghosts_of(pb, OneParticle({0.05, 0.5}, {0.25, 0.7}, 0.3));
  ASSERT_EQ(gs.size(), 1u);
  EXPECT_NEAR(gs.velocity[0].x, 2. * 1. - 0.25, 1e-15);
  EXPECT_NEAR(gs.velocity[0].y, 0.7, 1e-15);
  EXPECT_NEAR(gs.wall_a[0].x, 2., 1e-15);
}

TEST(PanelBoundary, AveragesPressureOverParticlesWithinRadiusOnWetSide)
{
  const PanelBoundary        pb = corner_walls();
  std::vector<ExactSum>      psum;
  std::vector<std::uint64_t> pcount;
  ghosts_of(pb, OneParticle({0.8, 0.1}, {}, 0.3), Vec2(), &psum, &pcount);
  ASSERT_EQ(psum.size(), 2u);
  EXPECT_EQ(pcount[0], 0u); // 0.8 from the left wall > R
  EXPECT_EQ(pcount[1], 1u);
  EXPECT_EQ(psum[1].value(), 500.);
}

TEST(PanelBoundary, DetectsAParticleCrossingAPanel)
{
  const PanelBoundary        pb = corner_walls();
  std::vector<PanelGeometry> geo;
  pb.geometry_at(0., geo);
  const std::vector<Vec2>          before = {{0.5, 0.01}}, after = {{0.5, -0.01}};
  const std::vector<std::uint32_t> id = {17};
  try
    {
      pb.check_crossing(geo, geo, before, after, id, 1, 0.25);
      FAIL() << "no error for a crossing particle";
    }
  catch (const RuntimeError &e)
    {
      const std::string m = e.what();
      EXPECT_NE(m.find("particle 17"), std::string::npos) << m;
      EXPECT_NE(m.find("t = 0.25"), std::string::npos) << m;
      EXPECT_NE(m.find("x = 0.5"), std::string::npos) << m;
    }
  // Moving parallel to the wall or beyond its end is no crossing.
  const std::vector<Vec2> beyond_before = {{1.5, 0.01}}, beyond_after = {{1.5, -0.01}};
  EXPECT_NO_THROW(pb.check_crossing(geo, geo, beyond_before, beyond_after, id, 1, 0.));
}

TEST(PanelBoundary, RejectsAZeroLengthPanel)
{
  PanelBoundary pb;
  EXPECT_THROW(pb.add_group({{{0., 0.}, {0., 0.}, {}, {}}}), InputError);
}

TEST(SolverInterface, PanelGroupsGetIdsAfterTheWallsAndBadCallsThrow)
{
  Parameters p = test::dam_break("Riemann");
  Solver     s(p);
  s.initialize();
  EXPECT_EQ(s.n_panel_groups(), 1u); // the tank polyline
  const unsigned int g = s.add_panel_group({{{0.3, 0.2}, {0.3, 0.1}, {}, {}}});
  EXPECT_EQ(g, 1u);
  EXPECT_EQ(s.panel_loads(g).size(), 1u);
  EXPECT_EQ(s.panel_kinematics(0).size(), 3u);
  // Wrong group, wrong panel count, zero length, no time step.
  EXPECT_THROW(s.set_panel_kinematics(5, {}), RuntimeError);
  EXPECT_THROW(s.set_panel_kinematics(g, {}), RuntimeError);
  EXPECT_THROW(s.set_panel_kinematics(g, {{{0.3, 0.2}, {0.3, 0.2}, {}, {}}}), RuntimeError);
  EXPECT_THROW(s.panel_loads(7), RuntimeError);
  EXPECT_THROW(s.step(0.), RuntimeError);
  EXPECT_THROW(s.step(-1e-4), RuntimeError);
  // A panel that moves with 1 m/s keeps moving when not reset.
  s.set_panel_kinematics(g, {{{0.3, 0.2}, {0.3, 0.1}, {1., 0.}, {1., 0.}}});
  const Real dt = s.stable_time_step();
  s.step(dt);
  EXPECT_NEAR(s.panel_kinematics(g)[0].x_begin.x, 0.3 + dt, 1e-15);
  EXPECT_NEAR(s.time(), dt, 1e-18);
}
