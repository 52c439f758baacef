// SPDX-License-Identifier: LGPL-2.1-or-later
// The energy ledger of section 3: closure of eq. (28), E_body/fluid = 0 at
// fixed flat walls without gravity, and a moving piston driven through the
// panel interface (work and momentum of the eq. (44) forces).
#include "fluid/errors.h"
#include "fluid/solver.h"

#include "cases.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsi::sph;

namespace
{
  /** Runs the dam break to T = 2.5, checks eq. (28) and the energies, and
   * returns the final diagnostics. */
  Diagnostics
  check_dam_break_closure(const std::string &scheme, const std::string &reconstruction,
                          const int wet_bed_layers, const Real min_front_over_L,
                          const Real wall_alpha = -1., const std::string &limiter = "minmod")
  {
    Parameters p     = test::dam_break(scheme, 0.146, 15, wet_bed_layers);
    p.reconstruction = reconstruction;
    p.wall_alpha     = wall_alpha;
    p.limiter        = limiter;
    Solver s(p);
    s.initialize();
    const Real T_end       = 2.5; // T = t sqrt(2 g / L)
    const Real t_end       = T_end / std::sqrt(2. * 9.81 / 0.146);
    Real       max_closure = 0., max_em = std::abs(s.diagnostics().E_M);
    while (s.time() < t_end)
      {
        s.step(s.stable_time_step());
        const Diagnostics d = s.diagnostics();
        max_closure         = std::max(max_closure, std::abs(d.closure));
        max_em              = std::max(max_em, std::abs(d.E_M));
      }
    const Diagnostics d = s.diagnostics();
    std::printf("[ %s/%s ] steps %llu, max|closure| = %.3e J/m, max|E_M| = %.4f J/m, "
                "ratio %.2e; E_K = %.4f, E_C = %.3e, E_V = %.4f, E_bf = %.4f J/m, "
                "E_K(state) = %.4f; front_x/L = %.3f\n",
                scheme.c_str(), reconstruction.c_str(), d.n_steps, max_closure, max_em,
                max_closure / max_em, d.E_K, d.E_C, d.E_V, d.E_body_fluid, d.E_K_state,
                d.front_x / 0.146);
    // eq. (28) closes to round-off: the ledger integrates all terms with the
    // same RK4 weights; 1e-6 of max |E_M| is the requirement.
    EXPECT_LE(max_closure, 1e-6 * max_em);
    // Something happened: the column collapsed and dissipated energy.
    EXPECT_GT(d.E_K, 0.05 * max_em);
    EXPECT_GT(d.E_V, 0.);
    EXPECT_GT(d.front_x, min_front_over_L * 0.146);
    // The integrated E_K follows the particles' 1/2 m v^2 (time integration
    // error of RK4 only; 1 % is loose, a missing term would be O(1)).
    EXPECT_NEAR(d.E_K, d.E_K_state, 0.01 * d.E_K_state);
    return d;
  }
} // namespace

TEST(EnergyLedger, ClosesOnDamBreakRiemannMuscl)
{
  check_dam_break_closure("Riemann", "MUSCL", 0, 3.);
}

TEST(EnergyLedger, ClosesOnDamBreakRiemannMusclVanLeerAndTheLimiterReachesTheSweep)
{
  // The limiter is a template parameter of the interaction sweep, chosen
  // from the parameter: van Leer closes eq. (28) too, and its run is not the
  // minmod run (van Leer limits less, so it dissipates less).
  const Diagnostics v = check_dam_break_closure("Riemann", "MUSCL", 0, 3., -1., "van Leer");
  const Diagnostics m = check_dam_break_closure("Riemann", "MUSCL", 0, 3.);
  std::printf("E_V: van Leer %.6f, minmod %.6f J/m\n", v.E_V, m.E_V);
  EXPECT_GT(std::abs(v.E_V - m.E_V), 1e-3 * m.E_V);
  EXPECT_LT(v.E_V, m.E_V);
}

TEST(EnergyLedger, ClosesOnDamBreakRiemannFirstOrder)
{
  // First order is very diffusive at L/dx = 15 (E_V is a third of E_M):
  // the front only reaches about 1.9 L at T = 2.5.
  check_dam_break_closure("Riemann", "first order", 0, 1.5);
}

TEST(EnergyLedger, ClosesOnWetBedDamBreakDeltaSph)
{
  // On a dry bed the delta-SPH front particle, under tension, sinks through
  // the floor at this resolution (the ghost wall cannot hold a particle at
  // P <= 0; see doc/theory/sph.md, "Known limitations"), so delta-SPH is
  // checked on a wet bed of three particle rows.
  check_dam_break_closure("delta-SPH", "MUSCL", 3, 3.);
}

TEST(EnergyLedger, ClosesOnDryBedDamBreakDeltaSphWithWallViscosity)
{
  // With `Wall viscosity alpha` = 0.2 on fluid-ghost pairs (beyond the
  // paper) the dry-bed front stays above the floor; the extra dissipation
  // goes to E_V, and eq. (28) still closes.
  check_dam_break_closure("delta-SPH", "MUSCL", 0, 3., 0.2);
}

TEST(EnergyLedger, FixedFlatWallsWithoutGravityExchangeNoEnergy)
{
  // A block as high as a closed box, thrown at 0.5 m/s against its right
  // wall (floor, ceiling and corners are in contact), no gravity: ghosts
  // have the mother's pressure and the mirrored normal velocity, so every
  // ghost term of eq. (29)/(40) vanishes (paper, end of 3.1.4). (A splashing
  // impact is avoided: delta-SPH lets particles under tension cross walls,
  // see doc/theory/sph.md, "Known limitations".)
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    {
      Parameters p;
      p.scheme              = scheme;
      p.gravity             = {0., 0.};
      p.speed_of_sound      = 20.;
      p.particle_spacing    = 0.01;
      p.kernel_radius_ratio = 3.;
      p.walls               = {test::closed_box(0.4, 0.3)};
      p.fluid_blocks        = {{{{0., 0.}, {0.2, 0.3}}, {0.5, 0.}}};
      Solver s(p);
      s.initialize();
      const Real ek0     = s.diagnostics().E_K;
      Real       max_ebf = 0., max_closure = 0.;
      for (int k = 0; k < 300; ++k)
        {
          s.step(s.stable_time_step());
          max_ebf     = std::max(max_ebf, std::abs(s.diagnostics().E_body_fluid));
          max_closure = std::max(max_closure, std::abs(s.diagnostics().closure));
        }
      const Diagnostics d = s.diagnostics();
      std::printf("[ %s ] t = %.3f s, E_K0 = %.4e, E_K = %.4e, E_V = %.4e, E_C = %.4e, "
                  "max|E_bf| = %.3e, max|closure| = %.3e J/m\n",
                  scheme.c_str(), d.time, ek0, d.E_K, d.E_V, d.E_C, max_ebf, max_closure);
      // The block hit the walls (energy moved to E_C and E_V) ...
      EXPECT_LT(d.E_K, 0.9 * ek0);
      // ... but E_body/fluid stayed at round-off: 1e-12 of E_K(0) is ~1e4
      // ulps of the individual pair terms summed over the run.
      EXPECT_LE(max_ebf, 1e-12 * ek0);
      EXPECT_LE(max_closure, 1e-12 * ek0);
    }
}

TEST(EnergyLedger, PistonWorkEqualsBodyFluidEnergyAndForcesBalanceMomentum)
{
  // A vertical piston made of 4 panels, driven through the panel interface
  // with a prescribed velocity V(t) = V0 sin(pi t / T), pushes a block of
  // water along a channel (rigid floor and ceiling, corners at both ends of
  // the piston), no gravity. Then (doc/theory/sph.md):
  // - the power of the ghosts on the fluid is -F_k . V_k at every stage, with
  //   F_k the eq. (44) force of the fluid on panel k, so E_body/fluid =
  //   -sum over steps of dt sum_k force_rk_mean_k . V_k (computed here from
  //   the loads and the test's own V), to round-off;
  // - the eq. (44) forces on all panels are minus the boundary force on the
  //   fluid: stage 1 against sum m (a - g), and over the step against the
  //   change of the fluid momentum.
  for (const std::string scheme : {"Riemann", "delta-SPH"})
    {
      Parameters p;
      p.scheme              = scheme;
      p.gravity             = {0., 0.};
      p.speed_of_sound      = 20.;
      p.particle_spacing    = 0.01;
      p.kernel_radius_ratio = 3.;
      p.walls        = {{{{0., 0.}, {1., 0.}, {1., 0.15}, {0., 0.15}}}}; // floor, end, ceiling
      p.fluid_blocks = {{{{0.1, 0.}, {0.4, 0.15}}, {0., 0.}}};
      Solver s(p);
      s.initialize();
      const Real                   V0 = 0.5, T = 0.1, x_p = 0.1, top = 0.4;
      std::vector<PanelKinematics> piston;
      for (int k = 0; k < 4; ++k) // from the top down: fluid on the +x side
        piston.push_back({{x_p, top - 0.1 * k}, {x_p, top - 0.1 * (k + 1)}, {}, {}});
      const unsigned int g = s.add_panel_group(piston);
      ASSERT_EQ(g, 1u);

      Real work_independent = 0., max_ebf = 0., max_mom_err = 0., max_f1_err = 0., f_scale = 0.;
      Real pressure_avg_max = 0.;
      while (s.time() < T - 1e-12)
        {
          const Real V   = V0 * std::sin(M_PI * s.time() / T);
          auto       kin = s.panel_kinematics(g);
          for (auto &k : kin)
            k.v_begin = k.v_end = {V, 0.};
          s.set_panel_kinematics(g, kin);
          const Vec2 mom_before = s.diagnostics().momentum;
          const Real dt         = s.stable_time_step();
          s.step(dt);
          const Diagnostics d = s.diagnostics();
          Vec2              f_all_mean, f_all_first;
          for (unsigned int grp = 0; grp < s.n_panel_groups(); ++grp)
            for (const PanelLoad &l : s.panel_loads(grp))
              {
                f_all_mean += l.force_rk_mean;
                f_all_first += l.force;
                f_scale = std::max(f_scale, norm(l.force));
              }
          for (const PanelLoad &l : s.panel_loads(g))
            {
              work_independent -= dt * dot(l.force_rk_mean, Vec2(V, 0.));
              pressure_avg_max = std::max(pressure_avg_max, l.averaged_pressure);
            }
          // The fluid feels -F: d(momentum)/dt = -sum_k F_k (no gravity).
          const Vec2 dmom = d.momentum - mom_before;
          max_mom_err     = std::max(max_mom_err, norm(dmom + dt * f_all_mean) / dt);
          max_f1_err      = std::max(max_f1_err, norm(d.boundary_force + f_all_first));
          max_ebf         = std::max(max_ebf, std::abs(d.E_body_fluid));
        }
      const Diagnostics d           = s.diagnostics();
      Real              piston_work = 0.;
      for (const PanelLoad &l : s.panel_loads(g))
        piston_work += l.work;
      std::printf("[ %s ] E_bf = %.6e, sum dt F.V = %.6e, piston share = %.6e J/m, "
                  "closure = %.2e; momentum error %.2e N/m, stage-1 force error %.2e N/m "
                  "(forces up to %.2e N/m); max averaged pressure %.1f Pa\n",
                  scheme.c_str(), d.E_body_fluid, work_independent, piston_work, d.closure,
                  max_mom_err, max_f1_err, f_scale, pressure_avg_max);
      // The piston did work on the fluid.
      EXPECT_GT(d.E_body_fluid, 0.);
      // Round-off: the identity holds pair by pair in exact arithmetic;
      // 1e-9 relative is ~1e7 ulps and far below any modelling difference.
      EXPECT_NEAR(work_independent, d.E_body_fluid, 1e-9 * max_ebf);
      EXPECT_NEAR(piston_work, d.E_body_fluid, 1e-9 * max_ebf);
      EXPECT_LE(max_mom_err, 1e-9 * f_scale * 4.);
      EXPECT_LE(max_f1_err, 1e-9 * f_scale * 4.);
      EXPECT_LE(std::abs(d.closure), 1e-9 * max_ebf);
      // eq. (1): the piston sees a positive averaged pressure while pushing.
      EXPECT_GT(pressure_avg_max, 0.);
    }
}

TEST(EnergyLedger, ThePotentialEnergyDatumShiftsEPByMassTimesGDotDatumAndNothingElse)
{
  // E_P = -sum m g . (x - datum): moving the datum adds M g . datum to E_P and
  // E_TOT at every step; the motion, E_K and the closure are the same.
  Parameters a      = test::dam_break("Riemann");
  Parameters b      = a;
  b.potential_datum = {0.3, -1.0};
  Solver sa(a), sb(b);
  sa.initialize();
  sb.initialize();
  Real mass = 0.;
  for (std::size_t i = 0; i < sa.particles().n_owned(); ++i)
    mass += sa.particles().mass[i];
  const Real shift = mass * dot(a.gravity, b.potential_datum);
  EXPECT_GT(shift, 0.);
  for (int step = 0; step < 20; ++step)
    {
      const Real dt = sa.stable_time_step();
      sa.step(dt);
      sb.step(dt);
    }
  const Diagnostics da = sa.diagnostics(), db = sb.diagnostics();
  EXPECT_NEAR(db.E_P - da.E_P, shift, 1e-12 * std::abs(shift));
  EXPECT_NEAR(db.E_TOT - da.E_TOT, shift, 1e-12 * std::abs(shift));
  EXPECT_EQ(db.E_K, da.E_K);
  EXPECT_NEAR(db.closure, da.closure, 1e-12 * std::abs(db.E_TOT));
  for (std::size_t i = 0; i < sa.particles().n_owned(); ++i)
    ASSERT_EQ(sa.particles().position[i], sb.particles().position[i]);
}

TEST(EnergyLedger, APotentialEnergyDatumThatIsNotFiniteIsAnInputError)
{
  Parameters p      = test::dam_break("Riemann");
  p.potential_datum = {0., std::nan("")};
  EXPECT_THROW(Solver{p}, InputError);
}
