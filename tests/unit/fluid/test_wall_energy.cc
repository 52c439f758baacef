// SPDX-License-Identifier: LGPL-2.1-or-later
// Ghost pairs and the wall's energy (doc/theory/sph.md, "Ghost pairs and the
// wall's energy"): the power the ghosts give the fluid, eq. (40), against the
// work of the eq. (44) panel loads, for walls with free ends, thin walls and
// curved walls.
#include "fluid/solver.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>

using namespace fsi::sph;

namespace
{
  /** A wall x = x_w + bow (y - y_mid)^2 from y_top down to y_bottom in @p n
   * panels (the fluid on the +x side; straight for bow = 0), moving with
   * the velocity @p V. */
  std::vector<PanelKinematics>
  wall(const Real x_w, const Real y_top, const Real y_bottom, const int n, const Vec2 &V,
       const Real bow = 0.)
  {
    const Real y_mid = 0.5 * (y_top + y_bottom);
    const auto at    = [&](const Real y) { return Vec2(x_w + bow * (y - y_mid) * (y - y_mid), y); };
    std::vector<PanelKinematics> w;
    for (int k = 0; k < n; ++k)
      w.push_back({at(y_top - (y_top - y_bottom) * k / n),
                   at(y_top - (y_top - y_bottom) * (k + 1) / n), V, V});
    return w;
  }

  struct WallRun
  {
    Real               E_bf; ///< E_body/fluid at the end [J/m]
    Real               work; ///< minus the work of the eq. (44) loads at the wall's velocity [J/m]
    Real               E_K0; ///< E_K at t = 0 [J/m]
    Real               max_E_bf;  ///< max |E_body/fluid| over the run [J/m]
    Real               closure;   ///< eq. (28) at the end [J/m]
    Real               E_bounces; ///< the wall bounces' part of E_bf [J/m]
    unsigned long long n_bounces; ///< their number
  };

  /** Steps @p s to @p t_end; before each step @p set(kinematics, t) may
   * change the group @p g's panels (returns true if it did). Books minus the
   * work of the eq. (44) loads at the panels' mean velocities. */
  template <class Set>
  WallRun
  run_until(Solver &s, const unsigned int g, const Real t_end, const Set &set)
  {
    WallRun r{0., 0., s.diagnostics().E_K, 0., 0., 0., 0};
    while (s.time() < t_end - 1e-12)
      {
        auto kin = s.panel_kinematics(g);
        if (set(kin, s.time()))
          s.set_panel_kinematics(g, kin);
        const Real dt = s.stable_time_step();
        s.step(dt);
        for (std::size_t k = 0; k < kin.size(); ++k)
          r.work -=
            dt * dot(s.panel_loads(g)[k].force_rk_mean, 0.5 * (kin[k].v_begin + kin[k].v_end));
        r.max_E_bf = std::max(r.max_E_bf, std::abs(s.diagnostics().E_body_fluid));
      }
    r.E_bf      = s.diagnostics().E_body_fluid;
    r.closure   = s.diagnostics().closure;
    r.E_bounces = s.diagnostics().E_wall_bounces;
    r.n_bounces = s.diagnostics().n_wall_bounces;
    return r;
  }

  /** Water (a block [0, 0.2] x [0.1, 0.3] with velocity @p u, no gravity)
   * along the wall @p w for 0.05 s. */
  WallRun
  run_along(const std::string &scheme, const std::vector<PanelKinematics> &w, const Vec2 &u,
            const std::string &free_wall_ends = "open",
            const std::string &ghost_mirror   = "own panel")
  {
    Parameters p;
    p.scheme              = scheme;
    p.free_wall_ends      = free_wall_ends;
    p.ghost_mirror        = ghost_mirror;
    p.gravity             = {0., 0.};
    p.speed_of_sound      = 20.;
    p.particle_spacing    = 0.01;
    p.kernel_radius_ratio = 3.;
    p.fluid_blocks        = {{{{0., 0.1}, {0.2, 0.3}}, u}};
    Solver s(p);
    s.initialize();
    const unsigned int g = s.add_panel_group(w);
    return run_until(s, g, 0.05, [](std::vector<PanelKinematics> &, Real) { return false; });
  }
} // namespace



TEST(WallEnergy, WaterStreamingPastTheFreeEndsOfAFixedWallGainsNothingWithOpenEnds)
{
  // A fixed straight wall of three panels with two free ends (nothing
  // continues it), the water streaming onto it and past its ends, no
  // gravity. A fixed wall does no work. With `Free wall ends = open` the
  // ghost pairs give the fluid none either: a particle sees the ghosts of a
  // chain of panels only if its own projection falls on the chain
  // (PanelBoundary::sees_ghost), so that beyond a free end no particle meets
  // the mirror image of one whose own mirror image it does not have. With
  // `closed` (the default) the particles past the ends meet the ghosts of
  // those beside them: the test requires E_bf above 1e-3 of E_K(0) then
  // (measured 3.1e-2 for Riemann, 3.0e-2 for delta-SPH after 0.05 s), so that
  // the open rule is what it checks.
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    {
      const auto    w      = wall(0., 0.25, 0.15, 3, Vec2());
      const WallRun open   = run_along(scheme, w, Vec2(-1., 0.), "open");
      const WallRun closed = run_along(scheme, w, Vec2(-1., 0.), "closed");
      std::printf("[ %s ] E_K(0) = %.4e J/m, max |E_bf| = %.3e J/m (%.2e of E_K(0)) with open "
                  "ends, %.3e J/m (%.2e) with closed ends; closure %.2e J/m\n",
                  scheme.c_str(), open.E_K0, open.max_E_bf, open.max_E_bf / open.E_K0,
                  closed.max_E_bf, closed.max_E_bf / closed.E_K0, open.closure);
      EXPECT_LE(open.max_E_bf, 1e-12 * open.E_K0);
      EXPECT_LE(std::abs(open.closure), 1e-12 * open.E_K0);
      EXPECT_GT(closed.max_E_bf, 1e-3 * closed.E_K0);
    }
}



TEST(WallEnergy, WaterBeyondAThinWallDoesNotFeelTheFluidMirroredOnItsOtherSide)
{
  // A thin fixed wall (x = 0, fluid on the +x side) with water on both
  // sides, no gravity: the wet-side block moves onto the wall, the dry-side
  // block rests 34 mm behind it, farther than a kernel radius (R = 30 mm)
  // from the wet-side water but within one of its ghosts. A particle behind
  // a wall's line by more than half its kernel radius does not see that
  // wall's ghosts (either `Free wall ends`), so the loads on the wall are
  // those without the dry-side block. (Without that rule: -194.6 against -233.1
  // N/m after 20 steps. Fluid particles closer than R on the two sides of a
  // thin wall still see each other: doc/theory/sph.md, section 9.)
  for (const std::string ends : {"closed", "open"})
    {
      const auto run = [&](const bool dry_block) {
        Parameters p;
        p.scheme              = "Riemann";
        p.free_wall_ends      = ends;
        p.gravity             = {0., 0.};
        p.speed_of_sound      = 20.;
        p.particle_spacing    = 0.01;
        p.kernel_radius_ratio = 3.;
        p.fluid_blocks        = {{{{0., 0.}, {0.1, 0.1}}, {-0.5, 0.}}};
        if (dry_block)
          p.fluid_blocks.push_back({{{-0.134, 0.}, {-0.034, 0.1}}, {0., 0.}});
        Solver s(p);
        s.initialize();
        const unsigned int g = s.add_panel_group(wall(0., 0.15, -0.05, 4, Vec2()));
        for (int k = 0; k < 20; ++k)
          s.step(s.stable_time_step());
        Vec2 F;
        for (const PanelLoad &l : s.panel_loads(g))
          F += l.force;
        return F;
      };
      const Vec2 alone = run(false), beside = run(true);
      std::printf("[ %s ] load on the wall: wet side alone (%.9e, %.9e) N/m, with the dry-side "
                  "block (%.9e, %.9e) N/m\n",
                  ends.c_str(), alone.x, alone.y, beside.x, beside.y);
      EXPECT_LT(alone.x, 0.); // the water pushes the wall towards -x
      EXPECT_NEAR(beside.x, alone.x,
                  1e-12 * std::abs(alone.x)); // the same but for the order of the sums
      EXPECT_NEAR(beside.y, alone.y, 1e-12 * std::abs(alone.x)); // 0 but for round-off
    }
}



TEST(WallEnergy, AMovingStraightWallWithOpenEndsGivesTheFluidTheWorkOfItsLoads)
{
  // The same wall in ten panels moving into the water at 0.5 m/s while the
  // water streams along it and past its lower end: the ghosts give the
  // fluid exactly the work of the eq. (44) forces at the wall's velocity
  // (their mirror pairs cancel but for the wall's part of v_G), besides the
  // energy of the wall bounces (which exchange no force). The rule is that
  // of the chain, not of each panel: with the free ends of each of the ten
  // panels (a first version of it) E_bf missed that work by 1.4 %.
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    {
      const WallRun r = run_along(scheme, wall(0., 0.35, -0.05, 10, Vec2(0.5, 0.)), Vec2(0., -1.));
      std::printf("[ %s ] E_bf = %.9e J/m (of it %llu wall bounces %.3e J/m), work of the "
                  "loads = %.9e J/m, closure %.2e J/m\n",
                  scheme.c_str(), r.E_bf, r.n_bounces, r.E_bounces, r.work, r.closure);
      EXPECT_GT(r.E_bf, 0.); // the wall pushed the water
      // Round-off (Riemann: no particle crosses the wall line). The
      // particles that cross it within a step, less than their bounce slack,
      // are put back at its end (delta-SPH: 4 bounces, 1.3 % of E_bf); during
      // the stages they spend a sliver beyond the line they still see the
      // ghosts of the others (PanelBoundary::sees_ghost's `behind`, so that
      // the wall pushes them back) without a ghost of their own: measured 4 %
      // of the bounces' energy.
      const Real tol = r.n_bounces == 0 ? 1e-10 * r.max_E_bf : 0.1 * std::abs(r.E_bounces);
      EXPECT_NEAR(r.work, r.E_bf - r.E_bounces, tol);
      EXPECT_LE(std::abs(r.closure), 1e-10 * r.max_E_bf);
    }
}



TEST(WallEnergy, ACurvedFixedWallExchangesEnergyThatFallsWithTheSpacing)
{
  // What remains (doc/theory/sph.md section 4): a fixed wall bowed to a
  // radius of curvature rho = 0.3 m (40 panels), the water streaming along
  // it at 1 m/s, no gravity. Neighbours mirrored across two panels at an
  // angle do not make mirror pairs, and the fixed wall gives the fluid
  // energy: measured 5.9e-3 of E_K(0) in 0.05 s at dx = 10 mm (R = 30 mm =
  // rho / 10) and 1.4e-3 at 5 mm, as (R / rho)^2. The test requires it to be
  // there (above 1e-3) and to fall with the spacing by at least 1.5, so that
  // a change of the ghosts at joints shows here.
  Real share[2];
  for (int level = 0; level < 2; ++level)
    {
      Parameters p;
      p.scheme              = "Riemann";
      p.free_wall_ends      = "open";
      p.gravity             = {0., 0.};
      p.speed_of_sound      = 20.;
      p.particle_spacing    = level == 0 ? 0.01 : 0.005;
      p.kernel_radius_ratio = 3.;
      p.fluid_blocks        = {{{{0., 0.}, {0.2, 0.3}}, {0., -1.}}};
      Solver s(p);
      s.initialize();
      // x = -bow (y - 0.15)^2 - 1 mm: curvature 2 bow at the middle.
      s.add_panel_group(wall(-0.001, 0.35, -0.05, 40, Vec2(), -1. / (2. * 0.3)));
      const Real ek0     = s.diagnostics().E_K;
      Real       max_ebf = 0.;
      while (s.time() < 0.05 - 1e-12)
        {
          s.step(s.stable_time_step());
          max_ebf = std::max(max_ebf, std::abs(s.diagnostics().E_body_fluid));
        }
      share[level] = max_ebf / ek0;
      std::printf("dx = %.3f m: max |E_bf| = %.3e of E_K(0), closure %.2e J/m\n",
                  p.particle_spacing, share[level], s.diagnostics().closure);
    }
  EXPECT_GT(share[0], 1e-3);
  EXPECT_GT(share[0], 1.5 * share[1]);
}



TEST(WallEnergy, WithPairPlanesACurvedFixedWallExchangesNoEnergy)
{
  // The curved wall of the test above (rho = 10 R, 40 panels) with `Ghost
  // mirror = pair plane`: a particle and the ghost of a neighbour mirrored
  // across another panel are mirrored across the plane they share with
  // their mirror pair, so the pairs cancel and the fixed wall gives the
  // fluid nothing (own panels: 5.9e-3 of E_K(0)).
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    {
      const WallRun r = run_along(scheme, wall(-0.001, 0.35, -0.05, 40, Vec2(), -1. / (2. * 0.3)),
                                  Vec2(0., -1.), "open", "pair plane");
      std::printf("[ %s ] max |E_bf| = %.3e of E_K(0) (%llu wall bounces, %.3e J/m), closure "
                  "%.2e J/m\n",
                  scheme.c_str(), r.max_E_bf / r.E_K0, r.n_bounces, r.E_bounces, r.closure);
      // What the wall bounces exchange is theirs (booked, no force).
      EXPECT_LE(std::abs(r.E_bf - r.E_bounces), 1e-12 * r.E_K0);
      if (r.n_bounces == 0)
        {
          EXPECT_LE(r.max_E_bf, 1e-12 * r.E_K0);
        }
      EXPECT_LE(std::abs(r.closure), 1e-12 * r.E_K0);
    }
}



TEST(WallEnergy, WithPairPlanesATurningBentWallGivesTheFluidTheWorkOfItsLoads)
{
  // A bent wall (rho = 10 R, 20 panels) turning about its lower end at
  // 2 rad/s into the water, which streams along it: the wall velocity
  // varies along each panel and the panels meet at angles. With own panels
  // the two pairs of a mirror pair see different wall velocities, and with
  // Riemann-SPH's impedance rho_0 C_0 that costs much: E_bf misses the work
  // of the eq. (44) loads by 23 % (2.809 against 2.274 J/m). With pair
  // planes it is that work at the panels' mean velocities, to 2e-9 of it
  // (Riemann, no bounce) and 2e-8 (delta-SPH, 6 wall bounces of 0.07 J/m
  // each: the bounced particles spend stages a sliver behind the wall, where
  // their own ghost, seen by the others, keeps the pairs in mirror pairs;
  // without it 6e-3, 6 % of the bounces' energy).
  const Real                   omega = 2.;
  std::vector<PanelKinematics> w     = wall(-0.001, 0.35, -0.05, 20, Vec2(), -1. / (2. * 0.3));
  const Vec2                   pivot = w.back().x_end;
  for (PanelKinematics &k : w)
    {
      const auto v = [&](const Vec2 &x) { return omega * Vec2(x.y - pivot.y, -(x.x - pivot.x)); };
      k.v_begin    = v(k.x_begin);
      k.v_end      = v(k.x_end);
    }
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    {
      const WallRun pp       = run_along(scheme, w, Vec2(0., -1.), "open", "pair plane");
      const WallRun own      = run_along(scheme, w, Vec2(0., -1.), "open", "own panel");
      const Real    pp_miss  = pp.E_bf - pp.E_bounces - pp.work;
      const Real    own_miss = own.E_bf - own.E_bounces - own.work;
      std::printf("[ %s ] work of the loads %.6e J/m; E_bf - bounces misses it by %.3e (pair "
                  "planes, %llu bounces of %.3e J/m) and by %.3e (own panels, %llu bounces)\n",
                  scheme.c_str(), pp.work, pp_miss / pp.work, pp.n_bounces, pp.E_bounces,
                  own_miss / own.work, own.n_bounces);
      EXPECT_GT(pp.work, 0.); // the wall pushed the water
      EXPECT_LE(std::abs(pp_miss), 1e-7 * pp.work);
      if (scheme == "Riemann")
        {
          EXPECT_GT(std::abs(own_miss), 1e-2 * own.work);
        }
      EXPECT_LE(std::abs(pp.closure), 1e-10 * pp.max_E_bf);
    }
}



TEST(WallEnergy, WaterBetweenAFloorAndAWallAboveItGainsNothingWithPairPlanes)
{
  // A fixed floor and, above it, the lower end of a fixed wall leaning 10
  // degrees downstream (its face towards the water, its end 25 mm above the
  // floor, R = 30 mm):
  // the water streams at 1 m/s against the wall and out under it, no
  // gravity. A particle near both the floor and the wall's face has ghosts
  // across both and, with own panels, their double mirror image, which the
  // particles near it see whether or not they have one of their own; and
  // a rotation by other than 180 degrees (the floor and a wall that does
  // not meet it need not be at 90 degrees) makes no mirror pairs anyway.
  // With pair planes two panels that do not meet make no corner: the fixed
  // walls give the fluid nothing (the Antoci gate's lip over the floor:
  // 0.05 J/m of its E_interface at 1 mm each on the lip and the floor).
  // With own panels: 3.8e-7 of E_K(0) (Riemann) and 3.2e-4 (delta-SPH).
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    {
      Real               share[2];
      unsigned long long bounces[2];
      for (int k = 0; k < 2; ++k)
        {
          Parameters p;
          p.scheme              = scheme;
          p.free_wall_ends      = "open";
          p.ghost_mirror        = k == 0 ? "pair plane" : "own panel";
          p.gravity             = {0., 0.};
          p.speed_of_sound      = 20.;
          p.particle_spacing    = 0.01;
          p.kernel_radius_ratio = 3.;
          p.fluid_blocks        = {{{{0., 0.}, {0.19, 0.1}}, {1., 0.}}};
          Solver s(p);
          s.initialize();
          s.add_panel_group({{Vec2(-0.1, 0.), Vec2(0.6, 0.), Vec2(), Vec2()}});
          s.add_panel_group({{Vec2(0.2, 0.025), Vec2(0.25, 0.3), Vec2(), Vec2()}});
          const Real ek0     = s.diagnostics().E_K;
          Real       max_ebf = 0.;
          while (s.time() < 0.05 - 1e-12)
            {
              s.step(s.stable_time_step());
              max_ebf = std::max(max_ebf, std::abs(s.diagnostics().E_body_fluid -
                                                   s.diagnostics().E_wall_bounces));
            }
          share[k]   = max_ebf / ek0;
          bounces[k] = s.diagnostics().n_wall_bounces;
        }
      std::printf("[ %s ] max |E_bf - bounces| = %.3e of E_K(0) with pair planes (%llu "
                  "bounces), %.3e with own panels (%llu)\n",
                  scheme.c_str(), share[0], bounces[0], share[1], bounces[1]);
      EXPECT_LE(share[0], 1e-12);
      EXPECT_GT(share[1], 1e-7);
    }
}



TEST(WallEnergy, WaterThrownAtTheCornerOfABodyStaysOutAndGainsNothing)
{
  // A fixed square body [-0.1, 0] x [0.05, 0.2] (its outline clockwise:
  // fluid on the left of every panel, four convex corners), a block of
  // water thrown at its corner (0, 0.2) at 1 m/s along the diagonal, no
  // gravity, open ends. The water in the wedge outside the corner meets its
  // point images (PanelBoundary::GhostOptions::point_images), seen from the
  // wedge only: the pairs come in mirror pairs and the fixed body gives the
  // fluid no energy (round-off), and no particle enters it. Without the
  // point images (the open ends before them) the corner was no wall at all:
  // the particles aimed at it ran into the body behind the faces' lines,
  // 21 (Riemann) and 16 (delta-SPH) times put back by the wall bounce, and
  // in the stages they spent there the body gave the fluid 8.7e-3 and
  // 3.9e-3 of E_K(0) (closed ends: 1.0e-1 and 1.5e-2). Measured with them:
  // Riemann 8e-19 and no bounce; delta-SPH 8.4e-5, its two bounces (a
  // particle a sliver beyond a face sees the others' ghosts during the
  // stages without a ghost of its own, as in the test above).
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    {
      Parameters p;
      p.scheme              = scheme;
      p.free_wall_ends      = "open";
      p.gravity             = {0., 0.};
      p.speed_of_sound      = 20.;
      p.particle_spacing    = 0.01;
      p.kernel_radius_ratio = 3.;
      p.fluid_blocks        = {{{{0., 0.2}, {0.06, 0.26}}, {-1., -1.}}};
      Solver s(p);
      s.initialize();
      const std::vector<Vec2>          corners = {{-0.1, 0.2}, {0., 0.2}, {0., 0.05}, {-0.1, 0.05}};
      std::vector<PanelKinematics>     body;
      std::vector<std::array<Vec2, 2>> outline;
      for (std::size_t k = 0; k < corners.size(); ++k)
        {
          body.push_back({corners[k], corners[(k + 1) % 4], Vec2(), Vec2()});
          outline.push_back({{corners[k], corners[(k + 1) % 4]}});
        }
      s.add_panel_group(body);
      const Real    ek0     = s.diagnostics().E_K;
      Real          max_ebf = 0.;
      std::uint64_t inside  = 0;
      while (s.time() < 0.06 - 1e-12)
        {
          s.step(s.stable_time_step());
          max_ebf = std::max(max_ebf, std::abs(s.diagnostics().E_body_fluid));
          inside  = std::max(inside, s.count_inside(outline));
        }
      std::printf("[ %s ] max |E_bf| = %.3e of E_K(0), at most %llu particles inside, closure "
                  "%.2e J/m, %llu wall bounces %.3e J/m\n",
                  scheme.c_str(), max_ebf / ek0, static_cast<unsigned long long>(inside),
                  s.diagnostics().closure, s.diagnostics().n_wall_bounces,
                  s.diagnostics().E_wall_bounces);
      EXPECT_EQ(inside, 0u);
      if (scheme == "Riemann")
        {
          EXPECT_EQ(s.diagnostics().n_wall_bounces, 0u);
          EXPECT_LE(max_ebf, 1e-12 * ek0);
        }
      else
        EXPECT_LE(max_ebf, 1e-3 * ek0);
    }
}



namespace
{
  /** Water at rest over a floor whose panels carry a standing wave of
   * normal velocity A sin(2 pi x / lambda) sin(omega t) (no gravity):
   * E_body/fluid and the work of the eq. (44) loads over @p t_end. */
  WallRun
  run_over_wave(const std::string &scheme, const std::string &ghost_mirror, const Real lambda,
                const Real omega, const Real t_end)
  {
    Parameters p;
    p.scheme              = scheme;
    p.free_wall_ends      = "open";
    p.ghost_mirror        = ghost_mirror;
    p.gravity             = {0., 0.};
    p.speed_of_sound      = 20.;
    p.particle_spacing    = 0.005;
    p.kernel_radius_ratio = 3.;
    p.fluid_blocks        = {{{{0., 0.}, {0.3, 0.1}}, {0., 0.}}};
    Solver s(p);
    s.initialize();
    const Real                   A = 0.05, len = 0.00375; // R / 4, as the gate's panels
    std::vector<PanelKinematics> floor;
    for (Real x = -0.05; x < 0.35 - 1e-9; x += len)
      floor.push_back({Vec2(x, 0.), Vec2(x + len, 0.), Vec2(), Vec2()});
    const unsigned int g = s.add_panel_group(floor);
    const auto         V = [&](const Vec2 &x, const Real t) {
      return Vec2(0., A * std::sin(2. * M_PI * x.x / lambda) * std::sin(omega * t));
    };
    return run_until(s, g, t_end, [&](std::vector<PanelKinematics> &kin, const Real t) {
      for (auto &k : kin)
        {
          k.v_begin = V(k.x_begin, t);
          k.v_end   = V(k.x_end, t);
        }
      return true;
    });
  }
} // namespace



TEST(WallEnergy, AShortWaveOfTheWallGivesTheFluidTheWorkOfItsLoadsWithPairPlanes)
{
  // A floor in panels of R/4 (as the Antoci gate's) carrying a standing
  // wave of normal velocity, 0.05 m/s at 200 Hz, of wavelength 2.5 R, 5 R
  // and 10 R, under water at rest (no gravity), for 0.05 s. The panels
  // turn and their velocity varies along each: with own panels the mirror
  // pairs do not cancel and E_bf misses the work of the eq. (44) loads by
  // 0.4 to 15 % (measured, both schemes); with pair planes (and the point
  // images at the joints that the wave makes convex taking the same wall
  // velocity) by round-off. The fluid takes more work from the shortest
  // wave with pair planes (Riemann 4.48e-2 against 4.43e-2 J/m, 24 % more
  // with delta-SPH): its load follows the wall more closely
  // (doc/theory/coupling.md section 2).
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    for (const Real lambda : {0.0375, 0.075, 0.15})
      {
        const WallRun pp  = run_over_wave(scheme, "pair plane", lambda, 2. * M_PI * 200., 0.05);
        const WallRun own = run_over_wave(scheme, "own panel", lambda, 2. * M_PI * 200., 0.05);
        std::printf("[ %s, lambda %.4f ] work of the loads %.6e J/m (own panels %.6e): E_bf "
                    "misses it by %.3e of it with pair planes, by %.3e with own panels (%llu, "
                    "%llu bounces)\n",
                    scheme.c_str(), lambda, pp.work, own.work, (pp.E_bf - pp.work) / pp.work,
                    (own.E_bf - own.work) / own.work, pp.n_bounces, own.n_bounces);
        EXPECT_GT(pp.work, 0.);
        EXPECT_LE(std::abs(pp.E_bf - pp.work), 1e-12 * pp.work);
        EXPECT_GT(std::abs(own.E_bf - own.work), 1e-3 * own.work);
        EXPECT_LE(std::abs(pp.closure), 1e-12 * pp.work);
      }
}
