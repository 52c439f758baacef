// SPDX-License-Identifier: LGPL-2.1-or-later
// The SPH solver on K virtual ranks (doc/theory/parallel.md, plan steps 4-6:
// RCB boxes, halos, held blocks, reorders, checkpoints, resolution zones):
// every particle and every diagnostic bit for bit as on one rank.
#include "fluid/errors.h"
#include "fluid/solver.h"

#include "cases.h"
#include "thread_communicator.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

using namespace fsi::sph;
using fsi::sph::test::ThreadCommunicator;

namespace
{
  /** A particle's state, bit for bit. */
  struct Bits
  {
    Vec2 x, v;
    Real rho = 0.;

    bool
    operator==(const Bits &o) const
    {
      return x == o.x && v == o.v && rho == o.rho;
    }
  };

  /** What a run gives: the diagnostics after every step and every
   * particle's final state by id (gathered from the ranks). */
  struct RunResult
  {
    std::vector<Diagnostics>      history;
    std::map<std::uint32_t, Bits> particles;
  };

  /** A dam-break column collapsing in free space, 24 x 48 particles, no
   * reorder (plan step 5). */
  Parameters
  free_column(const std::string &scheme)
  {
    Parameters p       = test::dam_break(scheme, 0.146, 24);
    p.walls            = {};
    p.reorder_interval = 1000000;
    return p;
  }

  /** The dam break in its tank: the boxes' edges cross the floor, the left
   * wall and the corner, and the ghosts of one rank's particles are seen
   * by another's. */
  Parameters
  dam_break_in_tank(const std::string &scheme)
  {
    Parameters p       = test::dam_break(scheme, 0.146, 24);
    p.reorder_interval = 1000000;
    return p;
  }

  /** The Table-2 water column at rest in its tank (2.5 mm: 40 x 56). */
  Parameters
  hydrostatic_tank()
  {
    Parameters p       = test::hydrostatic_column("Riemann", 0.0025);
    p.reorder_interval = 1000000;
    return p;
  }

  void
  take_steps(Solver &s, const int n_steps, RunResult &run, std::mutex &m, const bool record)
  {
    s.initialize();
    for (int k = 0; k < n_steps; ++k)
      {
        s.step(s.stable_time_step());
        const Diagnostics d = s.diagnostics(); // a collective: on every rank
        if (record)
          run.history.push_back(d);
      }
    const ParticleSet          &p = s.particles();
    std::lock_guard<std::mutex> lock(m);
    for (std::size_t i = 0; i < p.n_owned(); ++i)
      {
        EXPECT_EQ(run.particles.count(p.id[i]), 0u) << "particle " << p.id[i] << " twice";
        run.particles[p.id[i]] = {p.position[i], p.velocity[i], p.density[i]};
      }
  }

  void
  expect_same_bits(const RunResult &one, const RunResult &many)
  {
    ASSERT_EQ(one.history.size(), many.history.size());
    for (std::size_t k = 0; k < one.history.size(); ++k)
      {
        const Diagnostics &a = one.history[k], &b = many.history[k];
        SCOPED_TRACE("step " + std::to_string(k + 1));
        EXPECT_EQ(a.E_P, b.E_P);
        EXPECT_EQ(a.E_K, b.E_K);
        EXPECT_EQ(a.E_C, b.E_C);
        EXPECT_EQ(a.E_V, b.E_V);
        EXPECT_EQ(a.E_TOT, b.E_TOT);
        EXPECT_EQ(a.closure, b.closure);
        EXPECT_EQ(a.E_K_state, b.E_K_state);
        EXPECT_EQ(a.E_P_state, b.E_P_state);
        EXPECT_EQ(a.momentum, b.momentum);
        EXPECT_EQ(a.v_max, b.v_max);
        EXPECT_EQ(a.front_x, b.front_x);
        EXPECT_EQ(a.n_particles, b.n_particles);
        EXPECT_EQ(a.n_pair_interactions, b.n_pair_interactions);
      }
    ASSERT_EQ(one.particles.size(), many.particles.size());
    std::size_t n_different = 0;
    for (const auto &[id, bits] : one.particles)
      n_different += !(many.particles.at(id) == bits);
    EXPECT_EQ(n_different, 0u) << "of " << one.particles.size() << " particles";
  }

  /** One rank, then K = 2, 3, 4 virtual ranks, compared. */
  void
  compare_ranks(const Parameters &p, const int n_steps, const Real v_min)
  {
    RunResult  one;
    std::mutex m;
    {
      Solver s(p);
      take_steps(s, n_steps, one, m, true);
    }
    EXPECT_GT(one.history.back().v_max, v_min); // the flow has moved
    for (unsigned int K = 2; K <= 4; ++K)
      {
        SCOPED_TRACE("K = " + std::to_string(K));
        RunResult many;
        ThreadCommunicator::run(K, [&](Communicator &comm) {
          Solver s(p, &comm);
          take_steps(s, n_steps, many, m, comm.rank() == 0);
        });
        expect_same_bits(one, many);
      }
  }
} // namespace

TEST(Distributed, TwoThreeAndFourRanksTakeTheStepsOfOneBitForBit)
{
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    {
      SCOPED_TRACE(scheme);
      compare_ranks(free_column(scheme), 120, 0.25); // the column spreads and falls
    }
}

TEST(Distributed, WallGhostsAcrossTheBoxesGiveTheStepsOfOneRank)
{
  // Ghost records (section 4.5): mirrored by the owner of the mother, sent
  // to the ranks near them, merged in mother-gid order, their gradients
  // from the mother's owner; the ghost grid over every rank's ghosts.
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    {
      SCOPED_TRACE(scheme);
      compare_ranks(dam_break_in_tank(scheme), 150, 0.3);
    }
  SCOPED_TRACE("hydrostatic tank");
  compare_ranks(hydrostatic_tank(), 150, 0.);
}

TEST(Distributed, ReordersAndNewBoxesEveryTenStepsKeepTheBitsOfOneRank)
{
  // Plan step 5, replicated: at every reorder each rank gathers every
  // particle, sorts them as one rank does (the new gids) and keeps the
  // particles of new RCB boxes of the current positions (they migrate).
  Parameters p       = test::dam_break("Riemann", 0.146, 24);
  p.reorder_interval = 10;
  compare_ranks(p, 150, 0.3);
}

namespace
{
  /** @p n_steps steps from the state of @p from (initialize() if null),
   * the diagnostics after each; every particle's final state by id. */
  void
  steps_from(Solver &s, const Solver::Record *from, const int n_steps, RunResult &run,
             std::mutex &m, const bool record)
  {
    s.initialize();
    if (from)
      s.restore_checkpoint(*from);
    for (int k = 0; k < n_steps; ++k)
      {
        s.step(s.stable_time_step());
        const Diagnostics d = s.diagnostics();
        if (record)
          run.history.push_back(d);
      }
    const ParticleSet          &p = s.particles();
    std::lock_guard<std::mutex> lock(m);
    for (std::size_t i = 0; i < p.n_owned(); ++i)
      run.particles[p.id[i]] = {p.position[i], p.velocity[i], p.density[i]};
  }
} // namespace

namespace
{
  void
  checkpoint_on_three_restore_on_k(const Parameters &p)
  {
    const int  before = 65, after = 60;
    std::mutex m;

    RunResult      one;
    Solver::Record one_record;
    {
      Solver s(p);
      s.initialize();
      for (int k = 0; k < before; ++k)
        s.step(s.stable_time_step());
      one_record = s.checkpoint();
      for (int k = 0; k < after; ++k)
        {
          s.step(s.stable_time_step());
          one.history.push_back(s.diagnostics());
        }
      for (std::size_t i = 0; i < s.particles().n_owned(); ++i)
        one.particles[s.particles().id[i]] = {s.particles().position[i], s.particles().velocity[i],
                                              s.particles().density[i]};
    }
    EXPECT_GT(one.history.back().v_max, 0.3);

    // Written on three ranks: every rank's record is one rank's.
    std::vector<Solver::Record> records(3);
    ThreadCommunicator::run(3, [&](Communicator &comm) {
      Solver    s(p, &comm);
      RunResult ignored;
      steps_from(s, nullptr, before, ignored, m, false);
      Solver::Record              r = s.checkpoint();
      std::lock_guard<std::mutex> lock(m);
      records[comm.rank()] = std::move(r);
    });
    for (unsigned int r = 0; r < 3; ++r)
      {
        SCOPED_TRACE("rank " + std::to_string(r));
        ASSERT_EQ(records[r].size(), one_record.size());
        for (const auto &[name, values] : one_record)
          EXPECT_TRUE(records[r].at(name) == values) << "array " << name;
      }
    EXPECT_EQ(one_record.at("verlet/valid")[0], 1.); // the lists travel in it

    // Restored on 1, 2, 3 and 4 ranks.
    for (unsigned int K = 1; K <= 4; ++K)
      {
        SCOPED_TRACE("restored on K = " + std::to_string(K));
        RunResult many;
        ThreadCommunicator::run(K, [&](Communicator &comm) {
          Solver s(p, &comm);
          steps_from(s, &records[0], after, many, m, comm.rank() == 0);
        });
        expect_same_bits(one, many);
      }
  }
} // namespace

TEST(Distributed, CheckpointsOfThreeRanksRestoreOnAnyNumberOfRanksBitForBit)
{
  // Section 6.3: a checkpoint holds every particle in gid order (one
  // rank's), so it does not depend on the number of ranks that wrote it,
  // and a run restored from it on K ranks takes one rank's steps. 65 steps
  // (reorders every 10 steps: the lists of step 65 were built between two
  // reorders), then 60 more.
  Parameters uniform       = test::dam_break("Riemann", 0.146, 24);
  uniform.reorder_interval = 10;
  // And with a zone of half the spacing (the skins of the build travel in
  // the checkpoint and serve its rebuild on K ranks).
  Parameters zones       = test::dam_break("Riemann", 0.146, 20);
  zones.resolution_zones = {{{{0., 0.}, {0.3, 0.15}}, zones.particle_spacing / 2.}};
  zones.reorder_interval = 10;
  for (const Parameters &p : {uniform, zones})
    {
      SCOPED_TRACE(p.resolution_zones.empty() ? "one resolution" : "a resolution zone");
      checkpoint_on_three_restore_on_k(p);
    }
}

TEST(Distributed, ResolutionZonesOnTwoThreeAndFourRanksGiveTheStepsOfOneRank)
{
  // Section 4.2 in its simplest form: the halo's cells hold the largest
  // candidate reach of any particle (R_i + 2 s_i, a max reduction), the
  // halo's skins come from their fields, and the graded cells of R_min lie
  // on the grid of one rank. A zone of half the spacing at the foot of the
  // column, where the boxes' edges cross it; reorders every 10 steps.
  Parameters p       = test::dam_break("Riemann", 0.146, 20);
  p.resolution_zones = {{{{0., 0.}, {0.3, 0.15}}, p.particle_spacing / 2.}};
  p.reorder_interval = 10;
  compare_ranks(p, 100, 0.25); // the column has begun to fall (0.29 m/s)
}



namespace
{
  /** Each rank's pairs r_ij < R_ij over its owned particles, by brute force
   * over every particle (@p owner: each particle's rank), max over mean. */
  Real
  pair_imbalance(const std::vector<Vec2> &x, const std::vector<Real> &R,
                 const std::vector<unsigned int> &owner, const unsigned int n_ranks)
  {
    std::vector<Real> pairs(n_ranks, 0.);
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t j = 0; j < x.size(); ++j)
        if (j != i && norm(x[i] - x[j]) < 0.5 * (R[i] + R[j]))
          pairs[owner[i]] += 1.;
    Real sum = 0., most = 0.;
    for (const Real w : pairs)
      {
        sum += w;
        most = std::max(most, w);
      }
    return most / (sum / n_ranks);
  }
} // namespace



TEST(Distributed, BoxesWeightedByPairsBalanceAFilmAndAreKeptWhileBalanced)
{
  // Section 3.3: at a reorder the boxes are bisected again, weighted by each
  // particle's candidate pairs, only when the imbalance (P4) exceeds
  // `Imbalance tolerance`. A column (20 x 40 particles) and, beside it, a
  // film two particles thick (400 x 2) falling freely: a film particle has
  // about half the neighbours of one in the column, so boxes of equal
  // particle counts (the column, the film) do not split the pairs. Reorders
  // at steps 10, 20, 30, 40.
  Parameters p = test::dam_break("Riemann", 0.146, 20);
  const Real L = 0.146, dx = p.particle_spacing;
  p.walls                    = {};
  p.fluid_blocks             = {{{{0., 0.}, {L, 2. * L}}, {0., 0.}},
                                {{{1.5 * L, 0.}, {1.5 * L + 400. * dx, 2. * dx}}, {0., 0.}}};
  p.reorder_interval         = 10;
  const int          n_steps = 41;
  const unsigned int K       = 2;
  for (const Real tolerance : {0., 0.05, 1e9})
    {
      SCOPED_TRACE("tolerance " + std::to_string(tolerance));
      p.imbalance_tolerance = tolerance;
      std::vector<Vec2>         x;
      std::vector<Real>         R;
      std::vector<unsigned int> owner;
      unsigned long long        rebalances = 0;
      std::mutex                m;
      ThreadCommunicator::run(K, [&](Communicator &comm) {
        Solver s(p, &comm);
        s.initialize();
        for (int k = 0; k < n_steps; ++k)
          s.step(s.stable_time_step());
        const ParticleSet          &ps = s.particles();
        std::lock_guard<std::mutex> lock(m);
        for (std::size_t i = 0; i < ps.n_owned(); ++i)
          {
            x.push_back(ps.position[i]);
            R.push_back(ps.radius[i]);
            owner.push_back(comm.rank());
          }
        if (comm.rank() == 0)
          rebalances = s.phase_times().rebalances;
      });
      if (tolerance == 0.)
        EXPECT_EQ(rebalances, 4u); // every reorder: an imbalance is never exactly 1
      else if (tolerance > 1.)
        EXPECT_EQ(rebalances, 0u); // the first boxes (unit weights) kept
      else
        {
          // The last boxes, of pairs, split the pairs within a few percent
          // (the particles moved for one step since); boxes of unit
          // weights of the same particles do not.
          const Real weighted = pair_imbalance(x, R, owner, K);
          const auto unit     = Decomposition::bisect(x, std::vector<Real>(x.size(), 1.), K);
          const Real by_count = pair_imbalance(x, R, unit.owners(x), K);
          std::printf("pairs max/mean: boxes of pairs %.4f, of particles %.4f; %llu rebalances\n",
                      weighted, by_count, rebalances);
          EXPECT_LT(weighted, 1.05) << "unit weights: " << by_count;
          EXPECT_GT(by_count, 1.2) << "weighted: " << weighted;
          EXPECT_GT(rebalances, 0u); // the unit weights of the start did not hold
        }
    }
}
