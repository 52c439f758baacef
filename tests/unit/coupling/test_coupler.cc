// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file test_coupler.cc
 * @brief The Coupler's load methods on a small coupled case: what the solid
 *        receives is the fluid's first-stage load by the chosen method
 *        (eq. 1, eq. 44, eqs. 45-49 with the clamp of eq. 49).
 */
#include "common/solid_fixtures.h"
#include "coupling/coupler.h"
#include "fluid/solver.h"
#include "structure/parameters.h"
#include "structure/solid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace fsi;

namespace
{
  /** Water at rest against the left face (x = 0.1) of the coarse gate of
   * the fixtures (x in [0.1, 0.105], y in [0.121, 0.2]) and above it, in a
   * tank 0.3 m wide. */
  sph::Parameters
  water_against_gate()
  {
    sph::Parameters p;
    p.scheme              = "Riemann";
    p.reference_density   = 1000.;
    p.speed_of_sound      = 20.;
    p.gravity             = sph::Vec2(0., -9.81);
    p.particle_spacing    = 0.005;
    p.kernel_radius_ratio = 3.;
    sph::WallPolyline w;
    w.points = {sph::Vec2(0., 0.3), sph::Vec2(0., 0.), sph::Vec2(0.3, 0.), sph::Vec2(0.3, 0.3)};
    p.walls  = {w};
    sph::FluidBlock b;
    b.region       = {sph::Vec2(0., 0.), sph::Vec2(0.1, 0.25)};
    p.fluid_blocks = {b};
    return p;
  }

  /** One coupled case with load method @p method; takes @p steps CPS-like
   * steps and, in the last, returns after the loads are sent. */
  struct CoupledCase
  {
    std::ostringstream                 log;
    structure::Solid                   solid;
    sph::Solver                        fluid;
    std::unique_ptr<coupling::Coupler> coupler_ptr;
    coupling::Coupler                 &coupler;

    CoupledCase(const coupling::LoadMethod method, const double epsilon_limit = 0.15)
      : CoupledCase(make_parameters(method, epsilon_limit))
    {
    }
    explicit CoupledCase(const coupling::Parameters &prm)
      : solid(structure::Parameters::from_string(structure::testing::gate_with_linear_velocity),
              log)
      , fluid(water_against_gate())
      , coupler_ptr(make_coupler(solid, fluid, prm))
      , coupler(*coupler_ptr)
    {
      fluid.initialize();
      coupler.initialize();
    }
    /** The coupler (after the solid's setup, which it needs). */
    static std::unique_ptr<coupling::Coupler>
    make_coupler(structure::Solid &solid, sph::Solver &fluid, const coupling::Parameters &prm)
    {
      solid.setup();
      return std::make_unique<coupling::Coupler>(prm, solid, fluid);
    }
    static coupling::Parameters
    make_parameters(const coupling::LoadMethod method, const double epsilon_limit)
    {
      coupling::Parameters c;
      c.wet_boundaries = {"bottom", "top", "left", "right"};
      c.load_method    = method;
      c.epsilon_limit  = epsilon_limit;
      return c;
    }

    /** The time step of the last step of run(). */
    double last_dt = 0.;
    /** Steps of the CPS order (solid after the fluid); the last stops after
     * send_loads(). */
    void
    run(const unsigned int steps)
    {
      for (unsigned int k = 0; k < steps; ++k)
        {
          const double dt = fluid.stable_time_step();
          last_dt         = dt;
          coupler.send_panels();
          fluid.begin_step(dt);
          coupler.send_loads(dt);
          if (k + 1 == steps)
            return;
          fluid.finish_step();
          solid.advance(dt);
          coupler.book_step(dt);
        }
    }

    /** The fluid's panel group of wet part @p p (walls come first). */
    unsigned int
    group(const unsigned int p) const
    {
      return static_cast<unsigned int>(fluid.parameters().walls.size()) + p;
    }
  };
} // namespace



// Force-conservative loads (eq. 44): the solid receives the fluid's
// first-stage ghost force on each panel, unchanged; epsilon is 0.
TEST(Coupler, ForceConservativeLoadsAreTheFluidsFirstStageForces)
{
  CoupledCase c(coupling::LoadMethod::force_conservative);
  c.run(20);
  double total = 0.;
  for (unsigned int p = 0; p < c.coupler.n_parts(); ++p)
    {
      const auto &loads = c.fluid.panel_loads(c.group(p));
      const auto &F     = c.coupler.loads(p);
      ASSERT_EQ(F.size(), loads.size());
      for (std::size_t j = 0; j < F.size(); ++j)
        {
          EXPECT_EQ(F[j].x, loads[j].force.x);
          EXPECT_EQ(F[j].y, loads[j].force.y);
          total += std::abs(F[j].x) + std::abs(F[j].y);
        }
    }
  EXPECT_GT(total, 1.); // the water does push on the gate [N/m]
  EXPECT_EQ(c.coupler.energies(c.fluid.diagnostics()).epsilon, 0.);
}

// Averaged-pressure loads (eq. 1): -P_k S_k n_k, the panel vector turned to
// the body's side, with P_k the fluid's averaged pressure of the panel.
TEST(Coupler, AveragedPressureLoadsArePressureTimesTheTurnedPanel)
{
  CoupledCase c(coupling::LoadMethod::averaged_pressure);
  c.run(20);
  double total = 0.;
  for (unsigned int p = 0; p < c.coupler.n_parts(); ++p)
    {
      const auto &loads  = c.fluid.panel_loads(c.group(p));
      const auto &panels = c.coupler.panels(p);
      const auto &F      = c.coupler.loads(p);
      for (std::size_t j = 0; j < F.size(); ++j)
        {
          const sph::Vec2 t = panels[j].x_end - panels[j].x_begin;
          EXPECT_EQ(F[j].x, loads[j].averaged_pressure * t.y);
          EXPECT_EQ(F[j].y, loads[j].averaged_pressure * -t.x);
          total += std::abs(F[j].x) + std::abs(F[j].y);
        }
    }
  EXPECT_GT(total, 1.);
}

// Energy-conservative loads (eqs. 45-49): the force-conservative forces
// scaled by 1 + epsilon, with |epsilon| held at the limit of eq. (49) when
// the correction would exceed it, and the total load the sum of the panels'.
TEST(Coupler, EnergyConservativeLoadsScaleTheForcesByOnePlusAClampedEpsilon)
{
  for (const double limit : {0.15, 1e-9})
    {
      CoupledCase c(coupling::LoadMethod::energy_conservative, limit);
      c.run(20);
      const auto   e       = c.coupler.energies(c.fluid.diagnostics());
      const double epsilon = e.epsilon;
      EXPECT_LE(std::abs(epsilon), limit) << "limit " << limit;
      sph::Vec2 sum;
      for (unsigned int p = 0; p < c.coupler.n_parts(); ++p)
        {
          const auto &loads = c.fluid.panel_loads(c.group(p));
          const auto &F     = c.coupler.loads(p);
          for (std::size_t j = 0; j < F.size(); ++j)
            {
              EXPECT_EQ(F[j].x, (1. + epsilon) * loads[j].force.x);
              EXPECT_EQ(F[j].y, (1. + epsilon) * loads[j].force.y);
              sum += F[j];
            }
        }
      EXPECT_EQ(sum.x, e.force.x);
      EXPECT_EQ(sum.y, e.force.y);
      if (limit < 1e-6)
        {
          EXPECT_EQ(std::abs(epsilon), limit) << "the tiny limit clamps";
        }
    }
}

TEST(Coupler, EnergyConservativeEpsilonIsEq48WithTheChosenBalanceAndWindow)
{
  // Unclamped (limit 1e9): epsilon = [(E_bf - E_fb) / N + (P_bf - P_fb) dt]
  // / (P_fb dt), eq. (48) with the gap divided by `Energy correction steps`
  // N, E_bf and P_bf over all the fluid's boundaries or (`Energy balance =
  // wet panels`) over the wet panels only. After 3 steps of water against
  // the gate, computed here from the ledger's parts at the 4th (unclamped, the loads
  // soon drive the gate wild).
  for (const auto &[N, wet] : {std::pair{1u, false}, std::pair{7u, true}, std::pair{3u, false}})
    {
      auto prm = CoupledCase::make_parameters(coupling::LoadMethod::energy_conservative, 1e9);
      prm.correction_steps   = N;
      prm.balance_wet_panels = wet;
      CoupledCase c(prm);
      c.run(4);
      const auto  &coupler = c.coupler;
      const double dt      = c.last_dt;
      double       P_fb = 0., E_bf = 0., P_bf = 0., P_walls = 0.;
      for (unsigned int p = 0; p < coupler.n_parts(); ++p)
        {
          std::vector<sph::Vec2> F;
          for (const auto &l : c.fluid.panel_loads(coupler.part_group(p)))
            F.push_back(l.force);
          P_fb -= coupling::PanelMap::power(coupler.panels(p), F);
        }
      for (unsigned int g = 0; g < c.fluid.n_panel_groups(); ++g)
        {
          bool is_wet = false;
          for (unsigned int p = 0; p < coupler.n_parts(); ++p)
            is_wet = is_wet || coupler.part_group(p) == g;
          for (const auto &l : c.fluid.panel_loads(g))
            {
              P_walls += is_wet ? 0. : std::abs(l.power_first_stage);
              if (wet && !is_wet)
                continue;
              E_bf += l.work;
              P_bf += l.power_first_stage;
            }
        }
      const double E_fb     = -c.solid.interface_work();
      const double expected = ((E_bf - E_fb) / N + (P_bf - P_fb) * dt) / (P_fb * dt);
      const double epsilon  = coupler.energies(c.fluid.diagnostics()).epsilon;
      SCOPED_TRACE("N = " + std::to_string(N) + (wet ? ", wet panels" : ", all boundaries"));
      EXPECT_NE(epsilon, 0.);
      EXPECT_GT(P_walls, 1e-6 * std::abs(P_bf)); // the tank's walls count in one balance only
      EXPECT_NEAR(epsilon, expected, 1e-9 * std::abs(expected));
    }
}

// The instability monitor (Coupling/Instability ...): an exponential growth
// of E_interface is reported once, a slow one and one below the floor never;
// the threshold on |E_interface / E_TOT| alone too.
TEST(InstabilityMonitor, ReportsFastGrowthOnceAndNotSlowGrowth)
{
  const coupling::InstabilityCriteria criteria; // 0.1, x2 in 2 ms above 1e-3
  const double                        E_TOT = 10., dt = 1e-4;
  coupling::InstabilityMonitor        fast(criteria), slow(criteria), early(criteria);
  int                                 reports  = 0;
  double                              t_report = -1.;
  for (int k = 1; k <= 400; ++k)
    {
      const double t = k * dt;
      // Doubling every 1 ms from 1e-3 E_TOT at 10 ms.
      const std::string m = fast.update(t, 1e-2 * std::exp2((t - 0.01) / 1e-3), E_TOT);
      if (!m.empty())
        {
          ++reports;
          if (t_report < 0.)
            t_report = t;
        }
      // 1.3 times in 2 ms (the force-conservative gate's largest).
      EXPECT_EQ(slow.update(t, 1e-2 * std::pow(1.3, (t - 0.01) / 2e-3), E_TOT), "") << t;
      // Fast, but only below the floor.
      if (t < 0.01)
        {
          EXPECT_EQ(early.update(t, 1e-6 * std::exp2(t / 1e-3), E_TOT), "") << t;
        }
    }
  EXPECT_EQ(reports, 1);
  EXPECT_TRUE(fast.crossed());
  // From t = 10 ms on, a window after it has doubled twice.
  EXPECT_GE(t_report, 0.01);
  EXPECT_LE(t_report, 0.0121);

  coupling::InstabilityCriteria ratio_only;
  ratio_only.growth = 0.;
  coupling::InstabilityMonitor m(ratio_only);
  EXPECT_EQ(m.update(0.1, 0.99, E_TOT), "");
  const std::string line = m.update(0.2, -1.01, E_TOT);
  EXPECT_NE(line.find("exceeds Coupling/Instability threshold"), std::string::npos) << line;
  EXPECT_NE(line.find("t = 0.2 s"), std::string::npos) << line;
}
