// SPDX-License-Identifier: LGPL-2.1-or-later
// BlockShares: each thread's contiguous share of the blocks, cut by the
// blocks' measured times (fluid/block_passes.h).
#include "fluid/block_passes.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cstddef>
#include <vector>

using fsi::sph::BlockShares;

namespace
{
  /** The shares of @p s for @p n_threads as their first blocks, and the end. */
  std::vector<std::size_t>
  cuts(const BlockShares &s, const int n_threads)
  {
    std::vector<std::size_t> c;
    for (int t = 0; t < n_threads; ++t)
      c.push_back(s.begin(t));
    c.push_back(s.end(n_threads - 1));
    return c;
  }

  /** Shares for two threads after one run of the loop with block b taking
   * @p times[b] (the first run's times replace the equal weights). */
  BlockShares
  planned_after(const std::vector<double> &times)
  {
    BlockShares s;
    s.plan(times.size(), 2);
    for (std::size_t b = 0; b < times.size(); ++b)
      s.record(b, times[b]);
    s.plan(times.size(), 2);
    return s;
  }
} // namespace

TEST(BlockShares, UnmeasuredBlocksAreSharedEqually)
{
  BlockShares s;
  s.plan(8, 2);
  EXPECT_EQ(cuts(s, 2), (std::vector<std::size_t>{0, 4, 8}));
  s.plan(9, 3); // a new count of blocks: equal again
  EXPECT_EQ(cuts(s, 3), (std::vector<std::size_t>{0, 3, 6, 9}));
}

TEST(BlockShares, CutsAtEqualMeasuredTime)
{
  // Blocks 0-3 cost three times blocks 4-11: 20 time units, half is 10.
  // The boundary before block 3 has 9 units before it, the one after 12:
  // the nearer is 3.
  BlockShares s = planned_after({3., 3., 3., 3., 1., 1., 1., 1., 1., 1., 1., 1.});
  EXPECT_EQ(cuts(s, 2), (std::vector<std::size_t>{0, 3, 12}));
  // The first run's times replaced the equal weights; later ones are
  // followed downwards at once and upwards by 5 % a run at most: blocks 0-3
  // measured at 1 count 1, block 11 measured at 21 (a thread held up)
  // counts 1.05. The cut is then where equal times put it, 6; taken at face
  // value, the 21 would have moved it to 11.
  for (std::size_t b = 0; b < 12; ++b)
    s.record(b, b == 11 ? 21. : 1.);
  s.plan(12, 2);
  EXPECT_EQ(cuts(s, 2), (std::vector<std::size_t>{0, 6, 12}));
  // A block whose cost stays high is followed: after 80 runs at 21 (1.05^80
  // > 21), block 11 counts 21 and the cut is at 11 (11 units before it).
  for (int run = 0; run < 80; ++run)
    {
      for (std::size_t b = 0; b < 12; ++b)
        s.record(b, b == 11 ? 21. : 1.);
      s.plan(12, 2);
    }
  EXPECT_EQ(cuts(s, 2), (std::vector<std::size_t>{0, 11, 12}));
}

TEST(BlockShares, CutsAtTheNearerBoundary)
{
  // Times 2, 2, 2, 1, 1: half the total is 4, reached exactly after block
  // 1; the cut after it (4 before, 4 after) rather than before it (2, 6).
  EXPECT_EQ(cuts(planned_after({2., 2., 2., 1., 1.}), 2), (std::vector<std::size_t>{0, 2, 5}));
  // Times 1, 1, 5, 1: half is 4; the boundary before block 2 has 2 before
  // it, the one after 7: the nearer is 2.
  EXPECT_EQ(cuts(planned_after({1., 1., 5., 1.}), 2), (std::vector<std::size_t>{0, 2, 4}));
}

TEST(BlockShares, MoreThreadsThanBlocksLeavesSomeEmpty)
{
  BlockShares s;
  s.plan(2, 4);
  const std::vector<std::size_t> c = cuts(s, 4);
  EXPECT_EQ(c.front(), 0u);
  EXPECT_EQ(c.back(), 2u);
  for (std::size_t t = 0; t + 1 < c.size(); ++t)
    EXPECT_LE(c[t], c[t + 1]);
  s.plan(0, 2);
  EXPECT_EQ(cuts(s, 2), (std::vector<std::size_t>{0, 0, 0}));
}

TEST(BlockShares, TheTeamRunsEveryBlockOnce)
{
  // run_share on the team: every block once, whatever the shares.
  BlockShares      s;
  std::vector<int> runs(37, 0);
  for (int pass = 0; pass < 3; ++pass)
    {
#pragma omp parallel
      fsi::sph::run_share(runs.size(), s, [&](const std::size_t b) {
        // Uneven work, so that the shares move between passes.
        volatile double x = 0.;
        for (std::size_t k = 0; k < 2000 * (b % 5 + 1); ++k)
          x = x + 1.;
        ++runs[b];
      });
    }
  for (const int r : runs)
    EXPECT_EQ(r, 3);
}
