// SPDX-License-Identifier: LGPL-2.1-or-later
// Diagnostics and particle data are bit-identical for 1, 2 and 3 threads.
#include "fluid/errors.h"
#include "fluid/solver.h"

#include "cases.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <functional>
#include <stdexcept>
#include <vector>

using namespace fsi::sph;

namespace
{
  struct RunRecord
  {
    std::vector<Diagnostics> history;
    std::vector<Vec2>        x;
    std::vector<Real>        p;
    std::vector<PanelLoad>   loads;
  };

  RunRecord
  run(const std::string &scheme, const int threads)
  {
    omp_set_num_threads(threads);
    Parameters p       = test::dam_break(scheme);
    p.reorder_interval = 7;
    Solver s(p);
    s.initialize();
    RunRecord r;
    for (int k = 0; k < 60; ++k)
      {
        s.step(s.stable_time_step());
        r.history.push_back(s.diagnostics());
      }
    r.x.assign(s.particles().position.begin(), s.particles().position.end());
    r.p.assign(s.particles().pressure.begin(), s.particles().pressure.end());
    r.loads = s.panel_loads(0);
    return r;
  }
} // namespace

TEST(Determinism, OneTwoAndThreeThreadsGiveBitIdenticalResults)
{
  const int saved = omp_get_max_threads();
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    for (const int threads : {2, 3})
      {
        const RunRecord a = run(scheme, 1);
        const RunRecord b = run(scheme, threads);
        ASSERT_EQ(a.history.size(), b.history.size());
        for (std::size_t k = 0; k < a.history.size(); ++k)
          {
            const Diagnostics &da = a.history[k], &db = b.history[k];
            EXPECT_EQ(da.E_P, db.E_P) << scheme << " step " << k;
            EXPECT_EQ(da.E_K, db.E_K) << scheme << " step " << k;
            EXPECT_EQ(da.E_C, db.E_C) << scheme << " step " << k;
            EXPECT_EQ(da.E_V, db.E_V) << scheme << " step " << k;
            EXPECT_EQ(da.E_body_fluid, db.E_body_fluid) << scheme << " step " << k;
            EXPECT_EQ(da.closure, db.closure) << scheme << " step " << k;
            EXPECT_EQ(da.E_K_state, db.E_K_state) << scheme << " step " << k;
            EXPECT_EQ(da.momentum, db.momentum) << scheme << " step " << k;
            EXPECT_EQ(da.v_max, db.v_max) << scheme << " step " << k;
            EXPECT_EQ(da.front_x, db.front_x) << scheme << " step " << k;
            EXPECT_EQ(da.n_ghosts, db.n_ghosts) << scheme << " step " << k;
            EXPECT_EQ(da.n_pair_interactions, db.n_pair_interactions);
          }
        EXPECT_EQ(a.x, b.x) << scheme;
        EXPECT_EQ(a.p, b.p) << scheme;
        ASSERT_EQ(a.loads.size(), b.loads.size());
        for (std::size_t k = 0; k < a.loads.size(); ++k)
          {
            EXPECT_EQ(a.loads[k].force, b.loads[k].force);
            EXPECT_EQ(a.loads[k].power, b.loads[k].power);
            EXPECT_EQ(a.loads[k].averaged_pressure, b.loads[k].averaged_pressure);
          }
        // The run moved: the comparison is not between two states at rest.
        EXPECT_GT(a.history.back().v_max, 0.1);
      }
  omp_set_num_threads(saved);
}

TEST(Determinism, RestoredStateRepeatsTheStepsBitForBit)
{
  // save_state()/restore_state() for implicit coupling: steps taken again
  // from a restored state give the same particles and energies.
  Parameters p = test::dam_break("Riemann");
  Solver     s(p);
  s.initialize();
  for (int k = 0; k < 5; ++k)
    s.step(s.stable_time_step());
  const Solver::State saved = s.save_state();
  const Real          dt    = s.stable_time_step();
  for (int k = 0; k < 12; ++k) // crosses a reorder (interval 10)
    s.step(dt);
  const Diagnostics       a  = s.diagnostics();
  const std::vector<Vec2> xa = s.particles().position;
  s.restore_state(saved);
  EXPECT_EQ(s.time(), saved.time);
  for (int k = 0; k < 12; ++k)
    s.step(dt);
  const Diagnostics b = s.diagnostics();
  EXPECT_EQ(a.E_K, b.E_K);
  EXPECT_EQ(a.E_V, b.E_V);
  EXPECT_EQ(a.closure, b.closure);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(xa, s.particles().position);
  EXPECT_GT(a.v_max, 0.05);
}

// finish_step()'s team task (a coupled solid's step, in the CPS scheme) runs
// once per step as a task of the fluid's team, inside its parallel region,
// after begin_step(), and leaves the fluid's results bit-identical; its
// exception reaches the caller.
TEST(Determinism, TeamTaskRunsOncePerStepInTheTeamAndChangesNothing)
{
  const int saved = omp_get_max_threads();
  for (const int threads : {1, 2})
    {
      omp_set_num_threads(threads);
      Parameters p = test::dam_break("Riemann");
      Solver     plain(p), with(p);
      plain.initialize();
      with.initialize();
      int                         calls = 0, calls_in_team = 0;
      bool                        after_first_stage_first = true;
      bool                        first_stage_done        = false;
      double                      busy                    = 0.;
      const std::function<void()> side                    = [&]() {
        ++calls;
        if (omp_in_parallel() && omp_get_num_threads() == threads)
          ++calls_in_team;
        after_first_stage_first = after_first_stage_first && first_stage_done;
        for (int k = 1; k < 200000; ++k) // some work, so that the team overlaps it
          busy += 1. / k;
      };
      for (int k = 0; k < 20; ++k)
        {
          first_stage_done = false;
          plain.step(plain.stable_time_step());
          with.begin_step(with.stable_time_step());
          first_stage_done = true;
          with.finish_step(side);
          const Diagnostics a = plain.diagnostics(), b = with.diagnostics();
          EXPECT_EQ(a.E_K, b.E_K) << threads << " thread(s), step " << k;
          EXPECT_EQ(a.E_V, b.E_V) << threads << " thread(s), step " << k;
          EXPECT_EQ(a.closure, b.closure) << threads << " thread(s), step " << k;
        }
      EXPECT_EQ(calls, 20) << threads << " thread(s)";
      EXPECT_EQ(calls_in_team, threads > 1 ? 20 : 0) << threads << " thread(s)";
      EXPECT_TRUE(after_first_stage_first);
      EXPECT_GT(busy, 1.);
      EXPECT_EQ(plain.particles().position, with.particles().position);
      EXPECT_EQ(plain.particles().density, with.particles().density);
      EXPECT_GT(with.phase_times().alongside, 0.);
    }
  omp_set_num_threads(saved);
}

TEST(Determinism, AnExceptionOfTheTeamTaskIsRethrownAndTheStepNotTaken)
{
  const int saved = omp_get_max_threads();
  for (const int threads : {1, 2})
    {
      omp_set_num_threads(threads);
      Solver s(test::dam_break("Riemann"));
      s.initialize();
      s.step(s.stable_time_step());
      const Real                  t0   = s.time();
      const std::vector<Vec2>     x0   = s.particles().position;
      const std::function<void()> fail = []() { throw std::runtime_error("solid failed"); };
      try
        {
          s.begin_step(s.stable_time_step());
          s.finish_step(fail);
          ADD_FAILURE() << "no exception, " << threads << " thread(s)";
        }
      catch (const std::runtime_error &e)
        {
          EXPECT_STREQ(e.what(), "solid failed");
        }
      EXPECT_EQ(s.time(), t0) << threads << " thread(s)";
      EXPECT_EQ(s.particles().position, x0) << threads << " thread(s)";
      // The next step runs normally.
      s.step(s.stable_time_step());
      EXPECT_GT(s.time(), t0);
    }
  omp_set_num_threads(saved);
}

// begin_step() and finish_step() come in pairs; step() is the two of them.
TEST(Determinism, StageVerbsComeInPairsAndMakeTheSameStepAsStep)
{
  Parameters p = test::dam_break("Riemann");
  Solver     a(p), b(p);
  a.initialize();
  b.initialize();
  EXPECT_THROW(b.finish_step(), RuntimeError);
  for (int k = 0; k < 5; ++k)
    {
      a.step(a.stable_time_step());
      b.begin_step(b.stable_time_step());
      EXPECT_THROW(b.begin_step(b.stable_time_step()), RuntimeError);
      b.finish_step();
    }
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.particles().position, b.particles().position);
  EXPECT_EQ(a.diagnostics().E_V, b.diagnostics().E_V);
}



TEST(Determinism, SumsOverParticlesDoNotDependOnTheirOrder)
{
  // The same particles stored in reverse order: the sums over particles of
  // the diagnostics are exact sums, the same bits (a sum formed per block of
  // 256 in storage order would in general change in the last bits).
  Solver s(test::dam_break("Riemann"));
  s.initialize();
  for (int k = 0; k < 20; ++k)
    s.step(s.stable_time_step());
  const Diagnostics          a     = s.diagnostics();
  const Real                 probe = s.probe_pressure({0.05, 0.05});
  const Vec2                 first = s.particles().position[0];
  Solver::State              state = s.save_state();
  const std::size_t          n     = state.particles.n_owned();
  std::vector<ParticleIndex> reversed(n);
  for (std::size_t i = 0; i < n; ++i)
    reversed[i] = static_cast<ParticleIndex>(n - 1 - i);
  state.particles.reorder(reversed);
  s.restore_state(state);
  const Diagnostics b = s.diagnostics();
  EXPECT_FALSE(s.particles().position[0] == first); // reordered
  EXPECT_EQ(a.E_K_state, b.E_K_state);
  EXPECT_EQ(a.E_P_state, b.E_P_state);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.momentum, b.momentum);
  EXPECT_EQ(probe, s.probe_pressure({0.05, 0.05}));
  EXPECT_GT(a.E_K_state, 0.);
}
