// SPDX-License-Identifier: LGPL-2.1-or-later
// Solver::checkpoint() / restore_checkpoint(): a solver restored into a fresh
// one takes the same steps, bit for bit; a record that does not fit is
// refused; a non-finite particle stops the step.
#include "cases.h"
#include "fluid/errors.h"
#include "fluid/solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace fsi::sph;

namespace
{
  /** Steps @p s @p n times with its stable step. */
  void
  take_steps(Solver &s, const int n)
  {
    for (int k = 0; k < n; ++k)
      s.step(s.stable_time_step());
  }

  /** Zones make the Verlet candidates' skins per particle (the graded path). */
  Parameters
  graded_dam_break()
  {
    Parameters p       = test::dam_break("Riemann", 0.146, 20);
    p.resolution_zones = {{{{0., 0.}, {0.3, 0.15}}, p.particle_spacing / 2.}};
    return p;
  }
} // namespace

TEST(Checkpoint, RestoredSolverTakesTheSameStepsBitForBit)
{
  for (const Parameters &p : {test::dam_break("delta-SPH"), graded_dam_break()})
    {
      Solver a(p);
      a.initialize();
      take_steps(a, 7); // the Verlet candidates of a build a few steps back
      const Solver::Record record = a.checkpoint();

      Solver b(p);
      b.initialize();
      b.restore_checkpoint(record);
      EXPECT_EQ(a.time(), b.time());
      take_steps(a, 15); // crosses a reorder (interval 10) and list rebuilds
      take_steps(b, 15);
      const Diagnostics da = a.diagnostics(), db = b.diagnostics();
      EXPECT_EQ(da.E_K, db.E_K);
      EXPECT_EQ(da.E_V, db.E_V);
      EXPECT_EQ(da.E_body_fluid, db.E_body_fluid);
      EXPECT_EQ(da.closure, db.closure);
      EXPECT_EQ(da.n_pair_interactions, db.n_pair_interactions);
      EXPECT_EQ(a.particles().position, b.particles().position);
      EXPECT_EQ(a.particles().id, b.particles().id);
      EXPECT_GT(da.v_max, 0.05); // it moved
    }
}

TEST(Checkpoint, RecordOfAnotherCaseIsRefused)
{
  Solver a(test::dam_break("Riemann"));
  a.initialize();
  Solver::Record record = a.checkpoint();

  Solver other(test::dam_break("Riemann", 0.146, 12)); // other particles
  other.initialize();
  EXPECT_THROW(other.restore_checkpoint(record), RuntimeError);

  record.erase("ledger");
  Solver same(test::dam_break("Riemann"));
  same.initialize();
  try
    {
      same.restore_checkpoint(record);
      FAIL() << "a record without its ledger was accepted";
    }
  catch (const RuntimeError &e)
    {
      EXPECT_NE(std::string(e.what()).find("'ledger'"), std::string::npos) << e.what();
    }
}

TEST(Checkpoint, NonFiniteParticleStopsTheStep)
{
  Solver s(test::dam_break("Riemann"));
  s.initialize();
  take_steps(s, 2);
  Solver::State state            = s.save_state();
  state.particles.velocity[17].y = std::numeric_limits<Real>::quiet_NaN();
  const std::uint32_t id         = state.particles.id[17];
  s.restore_state(state);
  try
    {
      s.step(s.stable_time_step());
      FAIL() << "a NaN velocity went through a step";
    }
  catch (const RuntimeError &e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("non-finite"), std::string::npos) << what;
      EXPECT_NE(what.find("particle "), std::string::npos) << what;
      (void)id; // the NaN spreads to neighbours: the first one found by index is named
    }
}
