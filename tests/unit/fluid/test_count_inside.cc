// SPDX-License-Identifier: LGPL-2.1-or-later
// Solver::count_inside: the particles inside a body's outline (the history
// column particles_inside_bodies of coupled runs), against a direct count.
#include "fluid/solver.h"

#include "cases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

using namespace fsi::sph;

namespace
{
  using Outline = std::vector<std::array<Vec2, 2>>;

  /** The closed loop through @p corners, as segments. */
  Outline
  loop(const std::vector<Vec2> &corners)
  {
    Outline o;
    for (std::size_t k = 0; k < corners.size(); ++k)
      o.push_back({{corners[k], corners[(k + 1) % corners.size()]}});
    return o;
  }

  std::uint64_t
  count_in_box(const std::vector<Vec2> &x, const Vec2 &lo, const Vec2 &hi)
  {
    return static_cast<std::uint64_t>(std::count_if(x.begin(), x.end(), [&](const Vec2 &p) {
      return p.x > lo.x && p.x < hi.x && p.y > lo.y && p.y < hi.y;
    }));
  }

  /** The column of the dam break after @p steps steps (off the grid),
   * with the wall bounce tolerance @p tolerance. */
  Solver
  column(const int steps = 5, const Real tolerance = 0.)
  {
    Parameters p            = test::dam_break("Riemann");
    p.wall_bounce_tolerance = tolerance;
    Solver s(p);
    s.initialize();
    for (int k = 0; k < steps; ++k)
      s.step(s.stable_time_step());
    return s;
  }
} // namespace



TEST(CountInside, ARectangleCountsTheParticlesInsideIt)
{
  const Solver             s = column();
  const std::vector<Vec2> &x = s.particles().position;
  // Corners between the particle rows (dx = 0.146 / 15), so no particle
  // lies on the outline.
  const Vec2          lo(0.0231, 0.0417), hi(0.0873, 0.1579);
  const std::uint64_t expected = count_in_box(x, lo, hi);
  ASSERT_GT(expected, 50u);
  EXPECT_EQ(s.count_inside(loop({lo, {hi.x, lo.y}, hi, {lo.x, hi.y}})), expected);
  // Any orientation and order of the segments.
  Outline o = loop({lo, {lo.x, hi.y}, hi, {hi.x, lo.y}});
  std::reverse(o.begin(), o.end());
  std::swap(o[0][0], o[0][1]);
  EXPECT_EQ(s.count_inside(o), expected);
}



TEST(CountInside, AConcaveBodyAndTwoBodiesCountTheirUnion)
{
  const Solver             s = column();
  const std::vector<Vec2> &x = s.particles().position;
  // An L: the box A = [0.02, 0.06] x [0.03, 0.20] with the foot
  // B = [0.06, 0.13] x [0.03, 0.08]; a second body C apart from it.
  const Vec2 a0(0.0213, 0.0311), a1(0.0613, 0.2011), b1(0.1313, 0.0811);
  const Vec2 c0(0.0813, 0.1211), c1(0.1213, 0.1811);
  Outline    o = loop({a0, {b1.x, a0.y}, b1, {a1.x, b1.y}, a1, {a0.x, a1.y}});
  const auto c = loop({c0, {c1.x, c0.y}, c1, {c0.x, c1.y}});
  o.insert(o.end(), c.begin(), c.end());
  const std::uint64_t expected =
    count_in_box(x, a0, a1) + count_in_box(x, {a1.x, a0.y}, b1) + count_in_box(x, c0, c1);
  ASSERT_GT(count_in_box(x, {a1.x, a0.y}, b1), 10u);
  ASSERT_GT(count_in_box(x, c0, c1), 10u);
  EXPECT_EQ(s.count_inside(o), expected);
  EXPECT_EQ(s.count_inside({}), 0u);
}



TEST(CountInside, AParticleWithinTheBounceSlackOfTheOutlineIsNotCounted)
{
  // The grid at t = 0 (dx = 0.146 / 15, particles at (k + 1/2) dx), a
  // rectangle whose right edge runs 0.02 dx inside the column x = 4.5 dx:
  // with `Wall bounce tolerance` 0.05 those particles lie within the slack
  // (0.05 dx) of the outline, as a particle on a wet face that the solid's
  // step left a sliver inside, and are not counted; with 0 they are.
  const Real dx = 0.146 / 15.;
  const Vec2 lo(0.5 * dx - 0.3 * dx, 0.5 * dx - 0.3 * dx), hi(4.52 * dx, 10.3 * dx);
  const auto box = loop({lo, {hi.x, lo.y}, hi, {lo.x, hi.y}});
  // Columns 0-4 (x = 0.5 ... 4.5 dx), rows 0-9.
  EXPECT_EQ(column(0, 0.).count_inside(box), 50u);
  EXPECT_EQ(column(0, 0.05).count_inside(box), 40u);
}
