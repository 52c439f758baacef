// SPDX-License-Identifier: LGPL-2.1-or-later
// Recursive coordinate bisection (fluid/decomposition.h): balance by count
// and by weight, boxes that hold their points, complete halos, the same cuts
// for the same points in any order, and degenerate point sets.
#include "fluid/decomposition.h"
#include "fluid/errors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace fsi::sph;

namespace
{
  std::vector<Vec2>
  lattice(const int nx, const int ny, const Real h, const Vec2 &origin)
  {
    std::vector<Vec2> x;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        x.emplace_back(origin.x + (i + 0.5) * h, origin.y + (j + 0.5) * h);
    return x;
  }

  bool
  inside(const Decomposition::Box &b, const Vec2 &x)
  {
    return b.lo.x <= x.x && x.x < b.hi.x && b.lo.y <= x.y && x.y < b.hi.y;
  }
} // namespace

TEST(Decomposition, BalancesALatticeByCountForAnyNumberOfParts)
{
  // A dam-break column: 200 x 100 particles.
  const auto              x = lattice(200, 100, 0.01, Vec2(0., 0.));
  const std::vector<Real> w(x.size(), 1.);
  for (unsigned int n = 1; n <= 7; ++n)
    {
      SCOPED_TRACE(n);
      const Decomposition d = Decomposition::bisect(x, w, n);
      ASSERT_EQ(d.n_parts(), n);
      // Cuts fall between lattice lines: at most one line (200 or 100
      // particles) off the ideal share of 20000 / n.
      EXPECT_LE(d.imbalance(x, w), 1. + 200. * n / 20000.);
      for (std::size_t i = 0; i < x.size(); ++i)
        ASSERT_TRUE(inside(d.box(d.owner(x[i])), x[i]));
    }
}

TEST(Decomposition, BalancesResolutionZonesByWeightNotByCount)
{
  // Fine particles (spacing 1 mm, 40 pairs each) on the left, coarse ones
  // (4 mm, 16 times fewer per area, the same 40 pairs each but here weighted
  // as 4 times the work) on the right: by count the fine side dominates.
  auto       x      = lattice(100, 100, 0.001, Vec2(0., 0.));
  const auto c      = lattice(25, 25, 0.004, Vec2(0.1, 0.));
  const auto n_fine = x.size();
  x.insert(x.end(), c.begin(), c.end());
  std::vector<Real> w(x.size(), 40.);
  for (std::size_t i = n_fine; i < x.size(); ++i)
    w[i] = 160.;
  const std::vector<Real> ones(x.size(), 1.);
  for (unsigned int n : {2u, 3u, 4u})
    {
      SCOPED_TRACE(n);
      const Decomposition by_weight = Decomposition::bisect(x, w, n);
      EXPECT_LE(by_weight.imbalance(x, w), 1.03);
      const Decomposition by_count = Decomposition::bisect(x, ones, n);
      EXPECT_GT(by_count.imbalance(x, w), by_weight.imbalance(x, w));
    }
}

TEST(Decomposition, HaloHoldsEveryOutsidePointOfAPairAcrossABoundary)
{
  std::mt19937                         gen(7);
  std::uniform_real_distribution<Real> u(0., 1.);
  std::vector<Vec2>                    x(3000);
  std::vector<Real>                    w(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    {
      x[i] = Vec2(2. * u(gen), u(gen) * u(gen)); // denser near y = 0
      w[i] = 1. + u(gen);
    }
  const Real reach = 0.05;
  for (unsigned int n : {2u, 3u, 4u})
    {
      SCOPED_TRACE(n);
      const Decomposition                   d     = Decomposition::bisect(x, w, n);
      const auto                            owner = d.owners(x);
      std::vector<std::vector<std::size_t>> halos(n);
      for (unsigned int p = 0; p < n; ++p)
        {
          halos[p] = d.halo(p, x, reach);
          EXPECT_TRUE(std::is_sorted(halos[p].begin(), halos[p].end()));
          for (const std::size_t j : halos[p])
            EXPECT_NE(owner[j], p);
        }
      std::size_t pairs_across = 0;
      for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = 0; j < x.size(); ++j)
          if (owner[i] != owner[j] && norm_square(x[i] - x[j]) < reach * reach)
            {
              ++pairs_across;
              const auto &h = halos[owner[i]];
              ASSERT_TRUE(std::binary_search(h.begin(), h.end(), j))
                << "point " << j << " is missing from the halo of part " << owner[i];
            }
      EXPECT_GT(pairs_across, 100u);
    }
}

TEST(Decomposition, TheSameCutsForThePointsInAnyOrder)
{
  std::mt19937                         gen(11);
  std::uniform_real_distribution<Real> u(0., 1.);
  std::vector<Vec2>                    x(500);
  std::vector<Real>                    w(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    {
      x[i] = Vec2(u(gen), 0.5 * u(gen));
      w[i] = u(gen);
    }
  std::vector<std::size_t> perm(x.size());
  std::iota(perm.begin(), perm.end(), std::size_t(0));
  std::shuffle(perm.begin(), perm.end(), gen);
  std::vector<Vec2> xp(x.size());
  std::vector<Real> wp(x.size());
  for (std::size_t k = 0; k < x.size(); ++k)
    {
      xp[k] = x[perm[k]];
      wp[k] = w[perm[k]];
    }
  const Decomposition a = Decomposition::bisect(x, w, 5), b = Decomposition::bisect(xp, wp, 5);
  for (unsigned int p = 0; p < 5; ++p)
    {
      EXPECT_EQ(a.box(p).lo.x, b.box(p).lo.x);
      EXPECT_EQ(a.box(p).lo.y, b.box(p).lo.y);
      EXPECT_EQ(a.box(p).hi.x, b.box(p).hi.x);
      EXPECT_EQ(a.box(p).hi.y, b.box(p).hi.y);
    }
}

TEST(Decomposition, DegeneratePointSetsStillGiveEveryPartABox)
{
  // All points at one place: one part holds them, the others are empty.
  const std::vector<Vec2> same(10, Vec2(0.3, 0.2));
  const std::vector<Real> w(10, 1.);
  const Decomposition     d = Decomposition::bisect(same, w, 3);
  ASSERT_EQ(d.n_parts(), 3u);
  EXPECT_DOUBLE_EQ(d.imbalance(same, w), 3.);
  // A column of points (one x): cut across y instead.
  std::vector<Vec2> column;
  for (int k = 0; k < 8; ++k)
    column.emplace_back(1., 0.1 * k);
  const std::vector<Real> wc(8, 1.);
  EXPECT_DOUBLE_EQ(Decomposition::bisect(column, wc, 2).imbalance(column, wc), 1.);
  // No points: four boxes that still cover the plane.
  const Decomposition none = Decomposition::bisect({}, {}, 4);
  ASSERT_EQ(none.n_parts(), 4u);
  for (const Vec2 &p : {Vec2(-1e30, 0.), Vec2(1e30, -1e30), Vec2(0., 0.), Vec2(1., 1e30)})
    EXPECT_TRUE(inside(none.box(none.owner(p)), p));

  EXPECT_THROW(Decomposition::bisect(same, w, 0), RuntimeError);
  EXPECT_THROW(Decomposition::bisect(same, std::vector<Real>(3, 1.), 2), RuntimeError);
  EXPECT_THROW(Decomposition::bisect(same, std::vector<Real>(10, -1.), 2), RuntimeError);
}
