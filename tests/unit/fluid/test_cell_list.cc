// SPDX-License-Identifier: LGPL-2.1-or-later
// Cell list and neighbour list against brute force, with mixed radii.
#include "fluid/cell_list.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace fsi::sph;

namespace
{
  struct RandomCloud
  {
    std::vector<Vec2> x;
    std::vector<Real> R;
  };

  RandomCloud
  make_cloud(const std::size_t n, const unsigned seed)
  {
    std::mt19937                         gen(seed);
    std::uniform_real_distribution<Real> u(0., 1.);
    RandomCloud                          c;
    for (std::size_t k = 0; k < n; ++k)
      {
        c.x.emplace_back(u(gen), 0.5 * u(gen));
        // Three resolutions, factor 2 apart, as with resolution zones.
        const int level = static_cast<int>(3. * u(gen));
        c.R.push_back(0.01 * (1 << level));
      }
    return c;
  }
} // namespace

TEST(CellList, FindsTheSameNeighborsAsBruteForceWithMixedRadii)
{
  const RandomCloud c    = make_cloud(3000, 1234);
  const Real        Rmax = *std::max_element(c.R.begin(), c.R.end());
  CellList          cells;
  cells.build(c.x, c.x.size(), Rmax);
  std::size_t total = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    {
      std::vector<ParticleIndex> found, brute;
      cells.find_neighbors(c.x, c.R, static_cast<ParticleIndex>(i), found);
      for (std::size_t j = 0; j < c.x.size(); ++j)
        {
          const Real Rij = 0.5 * (c.R[i] + c.R[j]);
          if (j != i && norm_square(c.x[i] - c.x[j]) < Rij * Rij)
            brute.push_back(static_cast<ParticleIndex>(j));
        }
      std::sort(found.begin(), found.end());
      ASSERT_EQ(found, brute) << "particle " << i;
      total += found.size();
    }
  EXPECT_GT(total, 10000u); // the cloud is dense enough to test something
}

TEST(NeighborList, MatchesCellListAndIsSymmetric)
{
  const RandomCloud c = make_cloud(2000, 99);
  CellList          cells;
  cells.build(c.x, c.x.size(), 0.04);
  NeighborList list;
  list.build(cells, c.x, c.R, c.x.size());
  std::size_t                             total = 0;
  std::vector<std::vector<ParticleIndex>> nb(c.x.size());
  for (std::size_t i = 0; i < c.x.size(); ++i)
    {
      nb[i].assign(list.begin(i), list.end(i));
      std::vector<ParticleIndex> ref;
      cells.find_neighbors(c.x, c.R, static_cast<ParticleIndex>(i), ref);
      // The cell list's neighbours j < i, then those j > i, each in cell
      // order; upper(i) is the first j > i.
      std::stable_partition(ref.begin(), ref.end(), [i](const ParticleIndex j) { return j < i; });
      ASSERT_EQ(nb[i], ref);
      const auto n_lower =
        std::count_if(ref.begin(), ref.end(), [i](const ParticleIndex j) { return j < i; });
      ASSERT_EQ(list.upper(i) - list.begin(i), n_lower);
      ASSERT_EQ(list.split(i), list.end(i)); // no ghosts here
      total += nb[i].size();
    }
  EXPECT_EQ(list.n_pairs(), total);
  // R_ij = R_ji: j sees i whenever i sees j.
  for (std::size_t i = 0; i < c.x.size(); ++i)
    for (const ParticleIndex j : nb[i])
      EXPECT_NE(std::find(nb[j].begin(), nb[j].end(), i), nb[j].end());
}

TEST(NeighborList, VerletSkinListHoldsEveryNeighborAfterMovesBelowHalfTheSkin)
{
  // The solver's candidate list: pairs within R_ij + skin at the build. After
  // every point has moved by less than skin/2, filtering the candidates by
  // r_ij < R_ij gives exactly the neighbours of a fresh search.
  const RandomCloud c    = make_cloud(2000, 7);
  const Real        Rmax = *std::max_element(c.R.begin(), c.R.end());
  const Real        skin = 0.15 * Rmax;
  CellList          cells;
  cells.build(c.x, c.x.size(), Rmax + skin);
  NeighborList candidates;
  candidates.build(cells, c.x, c.R, c.x.size(), skin);

  std::mt19937                         gen(3);
  std::uniform_real_distribution<Real> u(-1., 1.);
  std::vector<Vec2>                    moved = c.x;
  for (auto &x : moved)
    {
      Vec2 d(u(gen), u(gen));
      if (norm(d) > 1.)
        d = d / norm(d);
      x += (0.499 * skin) * d;
    }
  CellList fresh;
  fresh.build(moved, moved.size(), Rmax);
  std::size_t n_candidates = 0, n_found = 0;
  for (std::size_t i = 0; i < moved.size(); ++i)
    {
      std::vector<ParticleIndex> filtered, ref;
      for (const ParticleIndex *j = candidates.begin(i); j != candidates.end(i); ++j)
        {
          const Real Rij = 0.5 * (c.R[i] + c.R[*j]);
          if (norm_square(moved[i] - moved[*j]) < Rij * Rij)
            filtered.push_back(*j);
        }
      fresh.find_neighbors(moved, c.R, static_cast<ParticleIndex>(i), ref);
      std::sort(filtered.begin(), filtered.end());
      std::sort(ref.begin(), ref.end());
      ASSERT_EQ(filtered, ref) << "particle " << i;
      n_candidates += candidates.end(i) - candidates.begin(i);
      n_found += ref.size();
    }
  EXPECT_GT(n_found, 10000u);
  EXPECT_GT(n_candidates, n_found); // the skin adds candidates
}

TEST(CellList, RejectsAHugeBoundingBox)
{
  std::vector<Vec2> x = {{0., 0.}, {1e6, 1e6}};
  CellList          cells;
  EXPECT_THROW(cells.build(x, 2, 0.01, 1000000), std::runtime_error);
}

// Graded cells (resolution zones): cells of the finest radius, a particle
// visits only the cells that can hold a neighbour (by each cell's largest
// radius). Radii 1:16 as in the Scolan wedge's levels; with a relative skin
// the pairs within (1 + ratio) R_ij.
TEST(CellList, GradedCellsFindTheSameNeighborsAsBruteForceWithRadiiOneToSixteen)
{
  std::mt19937                         gen(77);
  std::uniform_real_distribution<Real> u(0., 1.);
  RandomCloud                          c;
  for (std::size_t k = 0; k < 4000; ++k)
    {
      const Vec2 x(u(gen), 0.5 * u(gen));
      c.x.push_back(x);
      // Fine near the origin, coarser outwards (five levels, factor 2).
      const int level = std::min(4, static_cast<int>(8. * norm(x)));
      c.R.push_back(0.004 * (1 << level));
    }
  const Real ratio = 0.15;
  CellList   cells;
  cells.build_graded(c.x, c.R, c.x.size(), 0.004);
  ASSERT_TRUE(cells.graded());
  std::size_t total = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    {
      std::vector<ParticleIndex> found, brute;
      cells.find_neighbors(c.x, c.R, static_cast<ParticleIndex>(i), found, 0., ratio);
      for (std::size_t j = 0; j < c.x.size(); ++j)
        {
          const Real Rij = 0.5 * (c.R[i] + c.R[j]) * (1. + ratio);
          if (j != i && norm_square(c.x[i] - c.x[j]) < Rij * Rij)
            brute.push_back(static_cast<ParticleIndex>(j));
        }
      // Cell order is row-major: sorting both compares the sets.
      std::sort(found.begin(), found.end());
      ASSERT_EQ(found, brute) << "particle " << i;
      total += found.size();
    }
  EXPECT_GT(total, 20000u);
}

// Issue 18, plan step 2 (doc/theory/parallel.md, section 2, conditions 1-2):
// the lists depend on the points' global indices only, not on where each
// point is stored. The same cloud (fluid points, then "ghost" points that
// are neighbours but not targets) is stored once in gid order and once with
// its fluid part shuffled, keeping each point's gid; the cells and every
// list, mapped back through the storage permutation, are the same, in the
// same order, for uniform cells with a Verlet skin and for graded cells.
TEST(NeighborList, DependsOnTheGlobalIndicesOnlyNotOnTheStorageOrder)
{
  const std::size_t                    n_fluid = 2000, n_ghosts = 300;
  const RandomCloud                    fluid = make_cloud(n_fluid, 2024);
  RandomCloud                          ref   = fluid;
  std::mt19937                         gen(5);
  std::uniform_real_distribution<Real> u(0., 1.);
  for (std::size_t k = 0; k < n_ghosts; ++k) // a row of ghosts below y = 0
    {
      ref.x.emplace_back(u(gen), -0.02 * u(gen));
      ref.R.push_back(0.02);
    }
  // Storage position k of the shuffled set holds point perm[k] of ref.
  std::vector<ParticleIndex> perm(n_fluid + n_ghosts);
  for (std::size_t k = 0; k < perm.size(); ++k)
    perm[k] = static_cast<ParticleIndex>(k);
  std::shuffle(perm.begin(), perm.begin() + n_fluid, gen);
  RandomCloud                shuffled;
  std::vector<std::uint32_t> gid;
  for (const ParticleIndex p : perm)
    {
      shuffled.x.push_back(ref.x[p]);
      shuffled.R.push_back(ref.R[p]);
      gid.push_back(p);
    }
  PointLayout layout;
  layout.gid     = gid.data();
  layout.n_fluid = n_fluid;

  for (const bool graded : {false, true})
    {
      SCOPED_TRACE(graded ? "graded cells" : "uniform cells");
      const Real skin = graded ? 0. : 0.006, ratio = graded ? 0.15 : 0.;
      CellList   cells_ref, cells_shuffled;
      if (graded)
        {
          cells_ref.build_graded(ref.x, ref.R, ref.x.size(), 0.01);
          cells_shuffled.build_graded(shuffled.x, shuffled.R, shuffled.x.size(), 0.01, 0,
                                      gid.data());
        }
      else
        {
          cells_ref.build(ref.x, ref.x.size(), 0.04 + skin);
          cells_shuffled.build(shuffled.x, shuffled.x.size(), 0.04 + skin, 0, 1, gid.data());
        }
      ASSERT_EQ(cells_ref.cell_start, cells_shuffled.cell_start);
      for (std::size_t k = 0; k < cells_ref.sorted.size(); ++k)
        ASSERT_EQ(perm[cells_shuffled.sorted[k]], cells_ref.sorted[k]) << "cell entry " << k;

      NeighborList list_ref, list_shuffled;
      list_ref.build(cells_ref, ref.x, ref.R, n_fluid, skin, ratio);
      list_shuffled.build(cells_shuffled, shuffled.x, shuffled.R, n_fluid, skin, ratio, layout);
      std::size_t n_upper = 0, n_ghost_pairs = 0;
      for (std::size_t k = 0; k < n_fluid; ++k)
        {
          const ParticleIndex        i = perm[k];
          std::vector<ParticleIndex> mapped;
          for (const ParticleIndex *j = list_shuffled.begin(k); j != list_shuffled.end(k); ++j)
            mapped.push_back(perm[*j]);
          ASSERT_EQ(mapped, std::vector<ParticleIndex>(list_ref.begin(i), list_ref.end(i)))
            << "particle " << i;
          ASSERT_EQ(list_shuffled.upper(k) - list_shuffled.begin(k),
                    list_ref.upper(i) - list_ref.begin(i));
          ASSERT_EQ(list_shuffled.split(k) - list_shuffled.begin(k),
                    list_ref.split(i) - list_ref.begin(i));
          n_upper += list_ref.split(i) - list_ref.upper(i);
          n_ghost_pairs += list_ref.end(i) - list_ref.split(i);
        }
      // The lists hold upper fluid pairs and ghost pairs to compare.
      EXPECT_GT(n_upper, 5000u);
      EXPECT_GT(n_ghost_pairs, 100u);
      // Without the gids the shuffled lists would differ: the test can tell.
      NeighborList by_storage;
      by_storage.build(cells_shuffled, shuffled.x, shuffled.R, n_fluid, skin, ratio,
                       PointLayout{nullptr, n_fluid});
      std::size_t n_different = 0;
      for (std::size_t k = 0; k < n_fluid; ++k)
        n_different += (by_storage.upper(k) - by_storage.begin(k)) !=
                       (list_shuffled.upper(k) - list_shuffled.begin(k));
      EXPECT_GT(n_different, n_fluid / 2);
    }
}
