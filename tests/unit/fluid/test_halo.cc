// SPDX-License-Identifier: LGPL-2.1-or-later
// Halos on K virtual ranks (fluid/halo.h; doc/theory/parallel.md, section
// 4.2 and plan step 4): a rank that holds its box's particles and its halo
// finds for each of its particles the Verlet candidates one rank holding
// every particle finds, in the same order, and the exchanged fields are the
// owners' bits.
#include "fluid/cell_list.h"
#include "fluid/decomposition.h"
#include "fluid/halo.h"

#include "thread_communicator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <mutex>
#include <random>

using namespace fsi::sph;
using fsi::sph::test::ThreadCommunicator;

namespace
{
  /** A dam-break column on a jittered lattice, a sheet of spray and a few
   * far drops, stored in the order of the solver's cell sort (the gid order
   * of one rank). */
  std::vector<Vec2>
  particles_in_gid_order(const Real dx)
  {
    std::mt19937                         gen(11);
    std::uniform_real_distribution<Real> jitter(-0.2 * dx, 0.2 * dx);
    std::vector<Vec2>                    x;
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 60; ++i)
        x.emplace_back((i + 0.5) * dx + jitter(gen), (j + 0.5) * dx + jitter(gen));
    for (int i = 0; i < 80; ++i) // a thin sheet along the floor
      x.emplace_back(0.6 + (i + 0.5) * 0.9 * dx, 0.5 * dx + jitter(gen));
    for (int i = 0; i < 5; ++i) // isolated drops
      x.emplace_back(1.1 + 0.05 * i, 0.2 + 0.03 * i);
    CellList sort;
    sort.build(x, x.size(), 2.83 * dx);
    std::vector<Vec2> ordered;
    for (const ParticleIndex k : sort.sorted)
      ordered.push_back(x[k]);
    return ordered;
  }

  /** The fields of particle g as the test's "owner" has them. */
  void
  fields_of(const std::uint32_t g, const Vec2 &x, double *out)
  {
    out[0] = x.x;
    out[1] = x.y;
    out[2] = 1000. + 1e-3 * g + 1. / 3.; // a density with full mantissa bits
    out[3] = -std::sqrt(2. + g);         // a pressure
  }
} // namespace

TEST(Halo, EveryRankFindsTheCandidatesOfOneRankInTheSameOrder)
{
  const Real              dx   = 0.01;
  const Real              R    = 2.83 * dx;
  const Real              skin = 0.15 * R;
  const std::vector<Vec2> x    = particles_in_gid_order(dx);
  const std::size_t       n    = x.size();
  const std::vector<Real> radius(n, R);

  // One rank: the solver's candidate build.
  CellList one_cells;
  one_cells.build(x, n, R + skin, 0, 1);
  NeighborList one;
  one.build(one_cells, x, radius, n, skin);

  for (unsigned int K = 1; K <= 4; ++K)
    {
      SCOPED_TRACE("K = " + std::to_string(K));
      const Decomposition      d = Decomposition::bisect(x, std::vector<Real>(n, 1.), K);
      std::mutex               m;
      std::vector<std::size_t> halo_sizes(K), pairs(K);
      ThreadCommunicator::run(K, [&](Communicator &comm) {
        const unsigned int         r = comm.rank();
        std::vector<Vec2>          mine;
        std::vector<std::uint32_t> gid;
        for (std::uint32_t g = 0; g < n; ++g)
          if (d.owner(x[g]) == r)
            {
              mine.push_back(x[g]);
              gid.push_back(g);
            }
        const std::size_t n_owned = mine.size();
        Halo              halo;
        halo.build(comm, mine, gid, R + skin);

        // M1: the halo's fields from their owners, bit for bit.
        constexpr std::size_t f = 4;
        std::vector<double>   owned(n_owned * f), received;
        for (std::size_t k = 0; k < n_owned; ++k)
          fields_of(gid[k], mine[k], owned.data() + k * f);
        halo.exchange(comm, owned.data(), f, received);
        ASSERT_EQ(received.size(), halo.size() * f);
        std::vector<Vec2>          points  = mine;
        std::vector<std::uint32_t> all_gid = gid;
        for (std::size_t h = 0; h < halo.size(); ++h)
          {
            const std::uint32_t g = halo.gids()[h];
            ASSERT_NE(d.owner(x[g]), r) << "gid " << g;
            double expected[f];
            fields_of(g, x[g], expected);
            ASSERT_EQ(std::memcmp(expected, received.data() + h * f, sizeof expected), 0)
              << "gid " << g;
            points.emplace_back(received[h * f], received[h * f + 1]);
            all_gid.push_back(g);
          }

        // The candidates over owned + halo, on the global grid, by gid.
        CellList cells;
        cells.build_on(halo.grid(), points, points.size(), 1, all_gid.data());
        EXPECT_EQ(cells.origin.x, one_cells.origin.x);
        EXPECT_EQ(cells.n_x, one_cells.n_x);
        EXPECT_EQ(cells.n_y, one_cells.n_y);
        NeighborList list;
        list.build(cells, points, std::vector<Real>(points.size(), R), n_owned, skin, 0.,
                   PointLayout{all_gid.data(), points.size()});
        std::size_t n_pairs = 0;
        for (std::size_t k = 0; k < n_owned; ++k)
          {
            const std::uint32_t        g = gid[k];
            std::vector<std::uint32_t> mapped;
            for (const ParticleIndex *j = list.begin(k); j != list.end(k); ++j)
              mapped.push_back(all_gid[*j]);
            ASSERT_EQ(mapped, std::vector<std::uint32_t>(one.begin(g), one.end(g))) << "gid " << g;
            ASSERT_EQ(list.upper(k) - list.begin(k), one.upper(g) - one.begin(g)) << "gid " << g;
            n_pairs += mapped.size();
          }
        std::lock_guard<std::mutex> lock(m);
        halo_sizes[r] = halo.size();
        pairs[r]      = n_pairs;
      });
      std::size_t total = 0;
      for (unsigned int r = 0; r < K; ++r)
        total += pairs[r];
      EXPECT_EQ(total, one.n_pairs()); // every particle's list on its owner
      for (unsigned int r = 0; r < K; ++r)
        if (K == 1)
          EXPECT_EQ(halo_sizes[r], 0u);
        else // a halo, not a copy of everything
          {
            EXPECT_GT(halo_sizes[r], 0u);
            EXPECT_LT(halo_sizes[r], n / 2);
          }
    }
}

TEST(Halo, RanksWithoutParticlesTakePartAndReceiveNothing)
{
  const std::vector<Vec2> x = {{0., 0.}, {0.01, 0.}, {0.02, 0.}};
  ThreadCommunicator::run(3, [&](Communicator &comm) {
    std::vector<Vec2>          mine;
    std::vector<std::uint32_t> gid;
    if (comm.rank() == 1) // all particles on rank 1, none on 0 and 2
      {
        mine = x;
        gid  = {0, 1, 2};
      }
    Halo halo;
    halo.build(comm, mine, gid, 0.03);
    EXPECT_EQ(halo.size(), 0u);
    EXPECT_EQ(halo.n_sent(), 0u);
    std::vector<double> owned(mine.size(), 1.), received;
    halo.exchange(comm, owned.data(), 1, received);
    EXPECT_TRUE(received.empty());
    EXPECT_EQ(halo.grid().n_x, 3); // over rank 1's particles: (0.02 + 0.015) / 0.03 + 2
  });
}
