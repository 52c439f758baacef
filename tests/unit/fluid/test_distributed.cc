// SPDX-License-Identifier: LGPL-2.1-or-later
// The SPH solver on K virtual ranks (doc/theory/parallel.md, plan step 4:
// fixed RCB boxes, halos, held blocks): every particle and every diagnostic
// bit for bit as on one rank.
#include "fluid/errors.h"
#include "fluid/solver.h"

#include "cases.h"
#include "thread_communicator.h"

#include <gtest/gtest.h>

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

  /** A dam-break column collapsing in free space (no walls yet: the ghost
   * records of plan step 4 are not built), 24 x 48 particles, no reorder. */
  Parameters
  free_column(const std::string &scheme)
  {
    Parameters p       = test::dam_break(scheme, 0.146, 24);
    p.walls            = {};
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
} // namespace

TEST(Distributed, TwoThreeAndFourRanksTakeTheStepsOfOneBitForBit)
{
  constexpr int n_steps = 120;
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    {
      SCOPED_TRACE(scheme);
      RunResult  one;
      std::mutex m;
      {
        Solver s(free_column(scheme));
        take_steps(s, n_steps, one, m, true);
      }
      // The flow has moved: the column spreads and falls.
      EXPECT_GT(one.history.back().v_max, 0.25);
      for (unsigned int K = 2; K <= 4; ++K)
        {
          SCOPED_TRACE("K = " + std::to_string(K));
          RunResult many;
          ThreadCommunicator::run(K, [&](Communicator &comm) {
            Solver s(free_column(scheme), &comm);
            take_steps(s, n_steps, many, m, comm.rank() == 0);
          });
          expect_same_bits(one, many);
        }
    }
}

TEST(Distributed, WhatIsNotBuiltYetStopsWithAMessage)
{
  ThreadCommunicator::run(2, [&](Communicator &comm) {
    Solver walls(test::dam_break("Riemann"), &comm); // walls: ghost records to come
    EXPECT_THROW(walls.initialize(), RuntimeError);
  });
}
