// SPDX-License-Identifier: LGPL-2.1-or-later
// The crossing check's panel index (fluid/panel_sweep.h): every panel a path
// crosses (crossing_depth() < 0, tested against every pair) is among the
// index's candidates for that path, for fixed, translating, turning and
// stretching panels; and the index prunes (a path meets a few panels, not
// all of them).
#include "fluid/panel_sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace fsi::sph;

namespace
{
  PanelGeometry
  geometry(const Vec2 &a, const Vec2 &b)
  {
    PanelGeometry g;
    g.a       = a;
    g.b       = b;
    g.length  = norm(b - a);
    g.tangent = (b - a) / g.length;
    g.normal  = left_normal(g.tangent);
    g.group   = 0;
    return g;
  }

  Vec2
  rotate(const Vec2 &x, const Vec2 &c, const Real angle)
  {
    const Real cs = std::cos(angle), sn = std::sin(angle);
    const Vec2 r = x - c;
    return c + Vec2(cs * r.x - sn * r.y, sn * r.x + cs * r.y);
  }

  /** Panels of a wavy chain (short, like the plate's) plus a few long walls,
   * moved in one step by a translation, a turn about a far point and a
   * stretch, each scaled by @p motion. */
  void
  make_panels(std::mt19937_64 &rng, const Real motion, std::vector<PanelGeometry> &before,
              std::vector<PanelGeometry> &after)
  {
    std::uniform_real_distribution<Real> u(-1., 1.);
    before.clear();
    after.clear();
    const int  n_chain = 300;
    const Vec2 centre(u(rng), 5. * u(rng));
    const Real turn    = 0.05 * motion * u(rng);
    const Vec2 shift   = motion * 0.01 * Vec2(u(rng), u(rng));
    const Real stretch = 1. + 0.01 * motion * u(rng);
    Vec2       prev(0., 0.);
    for (int k = 0; k <= n_chain; ++k)
      {
        const Vec2 x(0.002 * k, 0.02 * std::sin(0.05 * k));
        if (k > 0)
          {
            before.push_back(geometry(prev, x));
            after.push_back(geometry(rotate(stretch * prev, centre, turn) + shift,
                                     rotate(stretch * x, centre, turn) + shift));
          }
        prev = x;
      }
    // Long fixed walls around.
    const Vec2 corners[4] = {{-0.5, 0.5}, {-0.5, -0.5}, {1.1, -0.5}, {1.1, 0.5}};
    for (int k = 0; k < 3; ++k)
      {
        before.push_back(geometry(corners[k], corners[k + 1]));
        after.push_back(before.back());
      }
  }
} // namespace

TEST(PanelSweep, EveryCrossedPanelIsACandidate)
{
  std::mt19937_64                      rng(7);
  std::uniform_real_distribution<Real> u(-1., 1.), w01(0., 1.);
  std::size_t                          crossings = 0;
  for (const Real motion : {0., 0.1, 1., 4.})
    for (int trial = 0; trial < 6; ++trial)
      {
        std::vector<PanelGeometry> before, after;
        make_panels(rng, motion, before, after);
        std::vector<Vec2> x0, x1;
        // Paths through panels (wet side at the start, dry side at the end,
        // near the ends too), and random short paths everywhere.
        for (std::size_t k = 0; k < before.size(); ++k)
          for (int j = 0; j < 8; ++j)
            {
              const Real s  = -0.1 + 1.2 * w01(rng);
              const Vec2 p0 = before[k].a + s * (before[k].b - before[k].a);
              const Vec2 p1 = after[k].a + s * (after[k].b - after[k].a);
              x0.push_back(p0 + 1e-4 * w01(rng) * before[k].normal + 1e-4 * Vec2(u(rng), u(rng)));
              x1.push_back(p1 - 1e-4 * w01(rng) * after[k].normal + 1e-4 * Vec2(u(rng), u(rng)));
            }
        for (int j = 0; j < 4000; ++j)
          {
            const Vec2 p(0.3 + 0.8 * u(rng), 0.5 * u(rng));
            x0.push_back(p);
            x1.push_back(p + 0.003 * Vec2(u(rng), u(rng)));
          }
        SweptPanelIndex index;
        index.build(before, after, x0, x1, x0.size());
        std::vector<std::uint32_t> near;
        for (std::size_t i = 0; i < x0.size(); ++i)
          {
            index.candidates(i, near);
            ASSERT_TRUE(std::is_sorted(near.begin(), near.end()));
            for (std::size_t k = 0; k < before.size(); ++k)
              if (crossing_depth(before[k], after[k], x0[i], x1[i]) < 0.)
                {
                  ++crossings;
                  ASSERT_TRUE(std::binary_search(near.begin(), near.end(), k))
                    << "path " << i << " crosses panel " << k << " (motion " << motion
                    << ") but is not given it";
                }
          }
      }
  EXPECT_GT(crossings, 10000u); // the test does exercise crossings
}

TEST(PanelSweep, APathMeetsAFewPanelsNotAll)
{
  std::mt19937_64            rng(11);
  std::vector<PanelGeometry> before, after;
  make_panels(rng, 1., before, after);
  std::uniform_real_distribution<Real> u(-1., 1.);
  std::vector<Vec2>                    x0, x1;
  for (int j = 0; j < 20000; ++j)
    {
      const Vec2 p(0.3 + 0.8 * u(rng), 0.5 * u(rng));
      x0.push_back(p);
      x1.push_back(p + 1e-4 * Vec2(u(rng), u(rng)));
    }
  SweptPanelIndex index;
  index.build(before, after, x0, x1, x0.size());
  std::vector<std::uint32_t> near;
  std::size_t                total = 0;
  for (std::size_t i = 0; i < x0.size(); ++i)
    {
      index.candidates(i, near);
      total += near.size();
    }
  const double mean = static_cast<double>(total) / x0.size();
  // 303 panels; the three walls span the grid, the chain a strip of it.
  EXPECT_LT(mean, 10.) << "mean candidates per path " << mean;
}

TEST(PanelSweep, AShrinkingPanelIsGivenToEveryPath)
{
  // No bound holds for a panel that shrinks to a point in the step: it is in
  // every cell.
  std::vector<PanelGeometry> before = {geometry({0., 0.}, {1., 0.})};
  std::vector<PanelGeometry> after  = {geometry({0.5, 0.}, {0.5 + 1e-9, 0.})};
  const std::vector<Vec2>    x0 = {{5., 5.}, {-3., 2.}}, x1 = {{5., 5.1}, {-3., 2.1}};
  SweptPanelIndex            index;
  index.build(before, after, x0, x1, 2);
  std::vector<std::uint32_t> near;
  for (std::size_t i = 0; i < 2; ++i)
    {
      index.candidates(i, near);
      EXPECT_EQ(near.size(), 1u);
    }
}

TEST(PanelSweep, TheCrossingPointIsWithinTheBoundOfTheSweptPanel)
{
  // Large turns and stretches in one step, where the crossing point of the
  // interpolated distances does leave the hull of the panel's four end
  // points: it stays within crossing_offset_bound() of it.
  std::mt19937_64                      rng(3);
  std::uniform_real_distribution<Real> u(-1., 1.);
  Real                                 largest_offset = 0.;
  std::size_t                          crossings      = 0;
  for (int trial = 0; trial < 400000; ++trial)
    {
      const Vec2 a0(u(rng), u(rng)), b0 = a0 + Vec2(u(rng), u(rng));
      if (norm(b0 - a0) < 0.05)
        continue;
      const Vec2          c(2. * u(rng), 2. * u(rng));
      const Real          turn = 0.5 * u(rng), stretch = 1. + 0.3 * u(rng);
      const Vec2          a1 = rotate(c + stretch * (a0 - c), c, turn);
      const Vec2          b1 = rotate(c + stretch * (b0 - c), c, turn);
      const PanelGeometry g0 = geometry(a0, b0), g1        = geometry(a1, b1);
      const Vec2          x0(3. * u(rng), 3. * u(rng)), x1 = x0 + Vec2(2. * u(rng), 2. * u(rng));
      if (!(crossing_depth(g0, g1, x0, x1) < 0.))
        continue;
      ++crossings;
      const Real d0 = dot(x0 - a0, g0.normal), d1 = dot(x1 - a1, g1.normal);
      const Vec2 xc = x0 + d0 / (d0 - d1) * (x1 - x0);
      const Vec2 lo(std::min({a0.x, b0.x, a1.x, b1.x}), std::min({a0.y, b0.y, a1.y, b1.y}));
      const Vec2 hi(std::max({a0.x, b0.x, a1.x, b1.x}), std::max({a0.y, b0.y, a1.y, b1.y}));
      const Real out = std::max({lo.x - xc.x, xc.x - hi.x, lo.y - xc.y, xc.y - hi.y, Real(0.)});
      largest_offset = std::max(largest_offset, out);
      ASSERT_LE(out, crossing_offset_bound(g0, g1, norm(x1 - x0)) + 1e-12) << "trial " << trial;
    }
  EXPECT_GT(crossings, 1000u);
  EXPECT_GT(largest_offset, 0.01); // the bound is needed
}

TEST(PanelSweep, ATranslatingPanelNeedsNoMargin)
{
  const PanelGeometry g0 = geometry({0., 0.}, {1., 0.2});
  const PanelGeometry g1 = geometry({0.3, -0.1}, {1.3, 0.1});
  EXPECT_EQ(crossing_offset_bound(g0, g1, 0.5), 0.);
}
