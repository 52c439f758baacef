// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file solver.cc
 * @brief sph::Solver: set-up, RK4 step, diagnostics and probes. The
 * interaction sweeps are in solver_sweeps.cc.
 */
#include "fluid/solver.h"

#include "fluid/decomposition.h"
#include "fluid/errors.h"
#include "fluid/kernel_wendland_c2.h"
#include "fluid/particle_generator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include <omp.h>
#include <unistd.h>

namespace fsi::sph
{
  namespace
  {
    /** Memory a fluid particle takes, all arrays and lists together, with
     * a margin over the measured (doc/theory/sph.md section 8, "Memory per
     * particle"). */
    constexpr double bytes_per_particle = 1.5 * 1024.;

    /** Refuses a case whose particles would not fit in the machine's memory
     * (InputError on the particle spacing), before any is made. */
    void
    check_memory(const Parameters &p)
    {
      const double n      = ParticleGenerator(p).estimated_count();
      const double needed = n * bytes_per_particle;
      const long   pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
      if (pages <= 0 || page <= 0)
        return;
      const double machine = double(pages) * double(page);
      if (needed <= machine)
        return;
      std::ostringstream s;
      s.precision(3);
      s << "about " << n << " particles would need about " << needed / 1073741824.
        << " GiB, more than the " << machine / 1073741824. << " GiB of this machine";
      throw InputError(p.resolution_zones.empty() ? "Particle spacing" : "Resolution zones",
                       s.str());
    }

    const Parameters &
    validated(const Parameters &p)
    {
      p.validate();
      check_memory(p);
      return p;
    }

    /** The communicator of a solver that was given none (stateless). */
    SerialCommunicator one_rank;

  } // namespace



  template <class Check>
  void
  Solver::on_every_rank(Check &&check) const
  {
    if (comm->size() == 1)
      {
        check();
        return;
      }
    std::string what;
    try
      {
        check();
      }
    catch (const RuntimeError &e)
      {
        what = e.what();
      }
    // The lowest rank that failed (-infinity if none) ...
    const double none   = -std::numeric_limits<double>::infinity();
    const double lowest = comm->max(what.empty() ? none : -static_cast<double>(comm->rank()));
    if (lowest == none)
      return;
    // ... sends its message to every rank, and every rank throws it.
    const auto          root = static_cast<unsigned int>(-lowest);
    std::vector<double> text(what.begin(), what.end());
    comm->broadcast(text, root);
    std::string message;
    for (const double c : text)
      message.push_back(static_cast<char>(c));
    throw SharedRuntimeError(message);
  }



  Solver::Solver(const Parameters &parameters, Communicator *const communicator)
    : prm(validated(parameters))
    , eos(parameters.reference_density, parameters.speed_of_sound)
    , scheme(parameters.scheme_type())
    , reconstruction(parameters.reconstruction_type())
    , limiter(parameters.limiter_type())
    , distribution(communicator ? *communicator : one_rank)
    , comm(communicator ? communicator : &one_rank)
  {
    for (const auto &wall : prm.walls)
      {
        const bool                   moving = norm(wall.velocity) > 0.;
        std::vector<PanelKinematics> k;
        for (std::size_t i = 0; i + 1 < wall.points.size(); ++i)
          {
            const Vec2 a = wall.points[i], b = wall.points[i + 1];
            const Real h = prm.moving_wall_panel_length;
            const long n =
              (moving && h > 0.) ? std::max(1L, long(std::ceil(norm(b - a) / h - 1e-9))) : 1L;
            for (long j = 0; j < n; ++j)
              {
                // The last panel ends exactly on b (no gap at the joint).
                const Vec2 xa = j == 0 ? a : a + (Real(j) / Real(n)) * (b - a);
                const Vec2 xb = j + 1 == n ? b : a + (Real(j + 1) / Real(n)) * (b - a);
                k.push_back({xa, xb, wall.velocity, wall.velocity});
              }
          }
        add_panel_group(k);
      }
  }



  void
  Solver::initialize()
  {
    state.particles = ParticleGenerator(prm).generate();
    if (state.particles.n_owned() == 0)
      throw InputError("Fluid blocks", "the fluid blocks contain no particle.");
    radius_min =
      comm->min(*std::min_element(state.particles.radius.begin(), state.particles.radius.end()));
    radius_max =
      comm->max(*std::max_element(state.particles.radius.begin(), state.particles.radius.end()));
    search.set_radii(radius_min, radius_max);
    state.time    = 0.;
    state.n_steps = 0;
    state.n_pairs = 0;
    times         = PhaseTimes();
    reorder_particles();
    for (auto &group : state.loads)
      std::fill(group.begin(), group.end(), PanelLoad());
    const Diagnostics d = diagnostics();
    state.ledger.reset(d.E_P_state, d.E_K_state);
  }



  unsigned int
  Solver::add_panel_group(const std::vector<PanelKinematics> &k)
  {
    const unsigned int g = state.panels.add_group(k);
    state.loads.emplace_back(k.size());
    return g;
  }



  void
  Solver::set_panel_kinematics(const unsigned int group, const std::vector<PanelKinematics> &k)
  {
    if (!panels_set && prm.wall_bounce_tolerance > 0.)
      {
        state.panels.geometry_at(0., panels_set_from);
        panels_set = true;
      }
    state.panels.set_kinematics(group, k);
  }



  std::vector<PanelKinematics>
  Solver::panel_kinematics(const unsigned int group) const
  {
    return state.panels.group_kinematics(group);
  }



  unsigned int
  Solver::n_panel_groups() const
  {
    return state.panels.n_groups();
  }



  const std::vector<PanelLoad> &
  Solver::panel_loads(const unsigned int group) const
  {
    if (group >= state.loads.size())
      throw RuntimeError("panel_loads: there is no panel group " + std::to_string(group));
    return state.loads[group];
  }



  Real
  Solver::stable_time_step() const
  {
    if (prm.fixed_time_step > 0.)
      return prm.fixed_time_step;
    // eq. (9) with the smallest kernel radius, and a body-force bound.
    Real       dt = prm.cfl * radius_min / prm.speed_of_sound;
    const Real g  = norm(prm.gravity);
    if (g > 0.)
      dt = std::min(dt, prm.body_force_cfl * std::sqrt(radius_min / g));
    // No particle ends the step more than its bounce slack beyond a wall it
    // approaches (doc/theory/sph.md, "Wall slivers").
    if (prm.wall_bounce_tolerance > 0. && prm.wall_approach_factor > 0. &&
        state.panels.n_panels() > 0)
      {
        std::vector<PanelGeometry> now;
        state.panels.geometry_at(0., now);
        const auto        &p = state.particles;
        const ParticleView view{p.position.data(), p.velocity.data(), p.density.data(),
                                p.pressure.data(), nullptr,           p.radius.data(),
                                p.n_owned()};
        dt = std::min(dt, comm->min(PanelBoundary::approach_time_step(
                            now, view, prm.wall_bounce_tolerance / prm.kernel_radius_ratio,
                            prm.wall_approach_factor)));
      }
    return dt;
  }



  void
  Solver::reorder_particles()
  {
    // Stable counting sort by cell (cell size R_min, = R_max without
    // resolution zones): neighbours end up close in memory. Deterministic,
    // hence thread-count independent.
    // Several ranks: every rank gathers every particle in gid order, sorts
    // them as one rank does and keeps its box's (a replicated reorder, plan
    // step 5 of doc/theory/parallel.md: O(N) per rank at each reorder).
    std::vector<Real> weights;
    if (distribution.is_active())
      {
        state.particles =
          distribution.gathered(state.particles, search, nullptr, nullptr, &weights);
        distribution.reset(true);
      }
    CellList          sort_cells;
    const std::size_t n = state.particles.n_owned();
    naming_the_escapee(state.particles.id, state.particles.position, n, [&]() {
      sort_cells.build(state.particles.position, n, radius_min, 64 * n + 1000000);
    });
    state.particles.reorder(sort_cells.sorted);
    search.invalidate(); // indices changed
    if (comm->size() > 1)
      {
        std::vector<Real> sorted_weights(n, 1.);
        if (weights.size() == n)
          for (std::size_t k = 0; k < n; ++k)
            sorted_weights[k] = weights[sort_cells.sorted[k]];
        distribute(sorted_weights);
      }
  }



  void
  Solver::update_candidates()
  {
    // holds() is a collective: every rank calls it, and a rank whose list
    // is invalid (after a reorder or a restore) votes for the rebuild in
    // it, so that every rank rebuilds at the same stage.
    const std::size_t n = state.particles.n_owned();
    if (search.holds(*comm, all_x, n))
      {
        if (distribution.is_active())
          receive_halo();
        return;
      }
    if (distribution.is_active())
      {
        // The halo of this build (the cells of the candidate grid, of the
        // largest candidate reach of any pair), then its fields (M1); the
        // candidates over owned + halo.
        const Real reach = search.reach(*comm, stage_points(), step_dt, point_owners());
        distribution.build_halo(all_x, reach, 64 * n + 1000000);
        receive_halo();
      }
    search.build(stage_points(), step_dt, point_owners());
    set_mirror_layout();
    search.set_built_at(all_x, n);
    ++times.neighbor_list_builds;
  }



  StagePoints
  Solver::stage_points() const
  {
    return StagePoints{all_x, all_v, all_R, state.particles.n_owned(), n_fluid};
  }



  PointOwners
  Solver::point_owners() const
  {
    PointOwners o;
    o.ids = &state.particles.id;
    if (!distribution.is_active())
      return o;
    o.owned_gid = distribution.owned_gids().data();
    o.point_gid = distribution.point_gids().data();
    o.grid      = &distribution.halo().grid();
    o.box_lower = distribution.halo().box_lower();
    o.box_upper = distribution.halo().box_upper();
    return o;
  }



  void
  Solver::distribute(const std::vector<Real> &weights)
  {
    if (distribution.distribute(state.particles, weights, prm.imbalance_tolerance))
      ++times.rebalances;
    search.invalidate();
  }



  void
  Solver::receive_halo()
  {
    n_fluid = distribution.receive_halo({all_x, all_v, all_rho, all_p, all_omega, all_R},
                                        state.particles.n_owned(), times.halo_messages);
  }



  GradientFields
  Solver::gradient_fields()
  {
    return {grad_rho, grad_p, grad_v};
  }



  // Every particle loop runs with a static schedule: the same thread takes
  // the same contiguous particles (and blocks) in every pass of a stage, so
  // the fields and lists one pass writes are in that thread's cache when the
  // next reads them. With dynamic chunks (until 2026-12-18) a pass read half
  // its data from the other core's cache: peer bench, two threads, 9.4e7 ->
  // 1.25e8 pairs/s, also with a niced process on one core and with two runs
  // side by side (doc/theory/sph.md, "Static schedules"). Each iteration
  // writes only its own entries, so the schedule does not change any result.



  unsigned int
  Solver::n_threads() const
  {
    return static_cast<unsigned int>(omp_get_max_threads());
  }



  void
  Solver::step(const Real dt)
  {
    begin_step(dt);
    finish_step();
  }



  void
  Solver::begin_step(const Real dt)
  {
    if (!(dt > 0.) || !std::isfinite(dt))
      throw RuntimeError("step: the time step must be positive and finite");
    if (step_open)
      throw RuntimeError("begin_step: the step begun before was not finished");
    // Panels set since the last step (a coupled solid's positions at t^n,
    // not quite the fluid's extrapolation of them) can have passed over a
    // particle on the wall: put it back (doc/theory/sph.md, "Wall slivers").
    if (panels_set)
      {
        panels_set = false;
        bounce_from_set_panels();
      }
    step_dt             = dt;
    step_wall_start     = omp_get_wtime();
    step_phases_start   = phase_seconds();
    const std::size_t n = state.particles.n_owned();
    x0.assign(state.particles.position.begin(), state.particles.position.begin() + n);
    v0.assign(state.particles.velocity.begin(), state.particles.velocity.begin() + n);
    rho0.assign(state.particles.density.begin(), state.particles.density.begin() + n);
    xs   = x0;
    vs   = v0;
    rhos = rho0;
    dx_acc.assign(n, Vec2());
    dv_acc.assign(n, Vec2());
    drho_acc.assign(n, 0.);
    rates_acc.assign(n, EnergyRates());
    state.ledger.begin_step();
    step_sums.clear(state.panels.n_panels());
    run_stage(0, nullptr);
    store_first_stage_loads();
    step_open = true;
  }



  double
  Solver::phase_seconds() const
  {
    return times.stage_setup + times.ghosts + times.cells + times.gradients + times.interactions +
           times.alongside;
  }



  void
  Solver::run_stage(const int s, const std::function<void()> *team_task)
  {
    // Classical RK4 (section 3): stage times, weights, next stage offsets.
    const Real dt        = step_dt;
    const Real tau[4]    = {0., 0.5 * dt, 0.5 * dt, dt};
    const Real weight[4] = {1., 2., 2., 1.};
    const Real next[4]   = {0.5 * dt, 0.5 * dt, dt, 0.};
    stage_weight         = weight[s];
    evaluate_stage(tau[s], s == 0, team_task);
    // The step's sums of the weighted stage rates and loads, exact (eq. (P5)
    // of doc/theory/parallel.md): rounded once, at the end of the step.
    step_sums.merge(stage_sums, s == 1 || s == 2 ? 2 : 1);
    const Real        w = weight[s];
    const std::size_t n = state.particles.n_owned();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        dx_acc[i] += w * vs[i];
        dv_acc[i] += w * accel[i];
        drho_acc[i] += w * drho[i];
        if (s < 3)
          {
            // Next stage state y0 + c dt k_s, with k_s of this stage.
            xs[i]   = x0[i] + next[s] * vs[i];
            vs[i]   = v0[i] + next[s] * accel[i];
            rhos[i] = rho0[i] + next[s] * drho[i];
          }
      }
  }



  void
  Solver::finish_step(const std::function<void()> &team_task)
  {
    if (!step_open)
      throw RuntimeError("finish_step: no step was begun");
    step_open = false;
    std::exception_ptr          task_error;
    const std::function<void()> guarded = [&]() {
      try
        {
          team_task();
        }
      catch (...)
        {
          task_error = std::current_exception();
        }
    };
    for (int s = 1; s < 4; ++s)
      run_stage(s, (s == 1 && team_task) ? &guarded : nullptr);
    if (task_error)
      std::rethrow_exception(task_error);

    const Real dt = step_dt;
    complete_rk_step(dt);
    on_every_rank([this]() { check_finite(); });
    sum_step_rates();
    EnergyRates rates;
    rates.potential    = step_rates[0].value();
    rates.kinetic      = step_rates[1].value();
    rates.compressible = step_rates[2].value();
    rates.viscous      = step_rates[3].value();
    rates.body_fluid   = step_rates[4].value();
    state.ledger.add_stage(1., rates);
    state.ledger.end_step(dt);
    book_panel_loads(dt);
    move_panels(dt);
    if (state.n_steps % prm.reorder_interval == 0)
      reorder_particles();
    times.update += (omp_get_wtime() - step_wall_start) - (phase_seconds() - step_phases_start);
  }



  void
  Solver::complete_rk_step(const Real dt)
  {
    const std::size_t n = state.particles.n_owned();
    // Complete the step.
    const Real w6 = dt / 6.;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        state.particles.position[i] = x0[i] + w6 * dx_acc[i];
        state.particles.velocity[i] = v0[i] + w6 * dv_acc[i];
        state.particles.density[i]  = rho0[i] + w6 * drho_acc[i];
        state.particles.pressure[i] = eos.pressure(state.particles.density[i]);
        state.particles.volume[i]   = state.particles.mass[i] / state.particles.density[i];
      }
  }



  void
  Solver::sum_step_rates()
  {
    // Eq. (P5) of doc/theory/parallel.md: each particle's RK4-weighted rates
    // of the step, summed exactly (each thread's sums, then merged).
    const std::size_t                    n = state.particles.n_owned();
    std::vector<std::array<ExactSum, 5>> sums(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        auto              &t = sums[static_cast<std::size_t>(omp_get_thread_num())];
        const EnergyRates &r = rates_acc[i];
        t[0].add(r.potential);
        t[1].add(r.kinetic);
        t[2].add(r.compressible);
        t[3].add(r.viscous);
        t[4].add(r.body_fluid);
      }
    step_rates = merged(sums);
    comm->sum(step_rates.data(), step_rates.size());
  }



  void
  Solver::check_finite() const
  {
    const auto       &p   = state.particles;
    const std::size_t n   = p.n_owned();
    std::size_t       bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad)
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(p.position[i].x + p.position[i].y + p.velocity[i].x + p.velocity[i].y +
                         p.density[i]))
        bad = std::min(bad, i);
    if (bad == n)
      return;
    std::ostringstream s;
    s.precision(8);
    s << "particle " << p.id[bad] << " has a non-finite "
      << (std::isfinite(p.density[bad]) ? "position or velocity" : "density")
      << " at t = " << state.time + step_dt << " s (x = " << x0[bad].x << ", y = " << x0[bad].y
      << " at the start of the step); reduce the time step";
    throw RuntimeError(s.str());
  }



  void
  Solver::book_panel_loads(const Real dt)
  {
    // Panel loads of the step.
    for (unsigned int g = 0; g < state.panels.n_groups(); ++g)
      for (std::size_t k = 0; k < state.panels.n_panels(g); ++k)
        {
          const std::size_t gk = state.panels.first_panel(g) + k;
          PanelLoad        &l  = state.loads[g][k];
          l.force_rk_mean      = step_sums.force(gk) / 6.;
          l.power              = step_sums.power[gk].value() / 6.;
          l.work += dt * l.power;
        }
  }



  void
  Solver::move_panels(const Real dt)
  {
    const std::size_t n = state.particles.n_owned();
    // Move the panels with their velocity and check that nobody crossed.
    std::vector<PanelGeometry> before, after;
    state.panels.geometry_at(0., before);
    state.panels.advance(dt);
    state.panels.geometry_at(0., after);
    state.time += dt;
    ++state.n_steps;
    bool check = true;
    if (prm.wall_bounce_tolerance > 0.)
      {
        // Particles a sliver beyond a wall bounce back (doc/theory/sph.md,
        // "Wall slivers"); the energy this takes is boundary work.
        check = bounce_back(before, after, x0);
      }
    if (check)
      on_every_rank([&]() {
        state.panels.check_crossing(before, after, x0, state.particles.position, state.particles.id,
                                    n, state.time);
      });
  }



  bool
  Solver::bounce_back(const std::vector<PanelGeometry> &before,
                      const std::vector<PanelGeometry> &after, const std::vector<Vec2> &x_before)
  {
    const std::size_t n = state.particles.n_owned();
    bounce_slack.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      bounce_slack[i] = bounce_slack_of(i);
    auto b = state.panels.bounce_slivers(before, after, x_before, state.particles.position,
                                         state.particles.velocity, state.particles.mass,
                                         bounce_slack, prm.gravity, n);
    return book_bounces(b);
  }



  bool
  Solver::book_bounces(PanelBoundary::BounceResult &b)
  {
    // Over every rank's particles: a count, exact energies, a flag.
    comm->sum(&b.n_bounced, 1);
    if (b.n_bounced > 0)
      {
        comm->sum(&b.dE_K, 1);
        comm->sum(&b.dE_P, 1);
        comm->sum(b.panel_energy.data(), b.panel_energy.size());
        const Real dE_K = b.dE_K.value(), dE_P = b.dE_P.value();
        state.n_wall_bounces += b.n_bounced;
        state.ledger.E_K += dE_K;
        state.ledger.E_P += dE_P;
        state.ledger.E_bf += dE_K + dE_P;
        state.E_wall_bounces += dE_K + dE_P;
        for (unsigned int g = 0; g < state.panels.n_groups(); ++g)
          for (std::size_t k = 0; k < state.panels.n_panels(g); ++k)
            {
              const Real e = b.panel_energy[state.panels.first_panel(g) + k].value();
              state.loads[g][k].work += e;
              state.loads[g][k].bounce_work += e;
            }
      }
    return comm->max(b.deeper_crossing ? 1. : 0.) > 0.;
  }



  bool
  Solver::bounce_from_set_panels()
  {
    std::vector<PanelGeometry> now;
    state.panels.geometry_at(0., now);
    const std::vector<Vec2> x_now(state.particles.position.begin(),
                                  state.particles.position.begin() + state.particles.n_owned());
    return bounce_back(panels_set_from, now, x_now);
  }



  void
  Solver::store_first_stage_loads()
  {
    for (unsigned int g = 0; g < state.panels.n_groups(); ++g)
      for (std::size_t k = 0; k < state.panels.n_panels(g); ++k)
        {
          const std::size_t gk = state.panels.first_panel(g) + k;
          PanelLoad        &l  = state.loads[g][k];
          l.n_averaged         = static_cast<unsigned int>(pressure_count[gk]);
          l.averaged_pressure =
            pressure_count[gk] > 0 ? pressure_sum[gk].value() / Real(pressure_count[gk]) : 0.;
          l.force             = stage_force[gk];
          l.power_first_stage = stage_power[gk];
        }
  }



  void
  Solver::fill_fluid_stage_arrays()
  {
    const std::size_t n = state.particles.n_owned();
    // Fluid part of the stage arrays: EOS, eq. (8), omega = m / rho.
    n_fluid = n;
    all_x.resize(n);
    all_v.resize(n);
    all_rho.resize(n);
    all_p.resize(n);
    all_omega.resize(n);
    all_R.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        all_x[i]     = xs[i];
        all_v[i]     = vs[i];
        all_rho[i]   = rhos[i];
        all_p[i]     = eos.pressure(rhos[i]);
        all_omega[i] = state.particles.mass[i] / rhos[i];
        all_R[i]     = state.particles.radius[i];
      }
  }



  void
  Solver::add_ghosts(const bool first_stage)
  {
    const std::size_t n = state.particles.n_owned();
    // Ghost particles, rebuilt at every stage (eqs. (16)-(17)).
    PanelBoundary::GhostOptions opt;
    opt.gravity      = prm.gravity;
    opt.cutoff_extra = radius_max;
    if (radius_min != radius_max)
      opt.partner_radius = &search.partner_radii();
    opt.rho0                = prm.reference_density;
    opt.c0                  = prm.speed_of_sound;
    opt.point_images        = prm.open_wall_ends();
    opt.behind_ghosts       = prm.pair_plane_ghosts();
    opt.joined_corners_only = prm.pair_plane_ghosts();
    const ParticleView fluid{
      all_x.data(), all_v.data(), all_rho.data(), all_p.data(), all_omega.data(), all_R.data(), n};
    state.panels.build_ghosts(geometry, fluid, opt, ghost, first_stage ? &pressure_sum : nullptr,
                              first_stage ? &pressure_count : nullptr, &ghost_scratch);
    if (first_stage)
      {
        if (pressure_sum.size() != state.panels.n_panels())
          {
            pressure_sum.assign(state.panels.n_panels(), ExactSum());
            pressure_count.assign(state.panels.n_panels(), 0);
          }
        // Eq. (1) over every rank's particles (each particle counted by its
        // owner only).
        comm->sum(pressure_sum.data(), pressure_sum.size());
        comm->sum(pressure_count.data(), pressure_count.size());
      }
    if (prm.pair_plane_ghosts())
      {
        // Each owned particle's own single mirror panels (its ghosts, before
        // the other ranks' are appended), in ghost order.
        own_panel_a.assign(n, -1);
        own_panel_b.assign(n, -1);
        for (std::size_t g = 0; g < ghost.size(); ++g)
          if (ghost.panel_b[g] < 0)
            {
              const ParticleIndex m                                  = ghost.mother[g];
              (own_panel_a[m] < 0 ? own_panel_a[m] : own_panel_b[m]) = ghost.panel_a[g];
            }
      }
    if (distribution.is_active())
      distribution.exchange_ghosts(ghost, radius_min == radius_max ? radius_max : radius_min,
                                   times.halo_messages);
    all_x.insert(all_x.end(), ghost.position.begin(), ghost.position.end());
    all_v.insert(all_v.end(), ghost.velocity.begin(), ghost.velocity.end());
    all_rho.insert(all_rho.end(), ghost.density.begin(), ghost.density.end());
    all_p.insert(all_p.end(), ghost.pressure.begin(), ghost.pressure.end());
    all_omega.insert(all_omega.end(), ghost.volume.begin(), ghost.volume.end());
    all_R.insert(all_R.end(), ghost.radius.begin(), ghost.radius.end());
    all_inv_R.resize(all_R.size());
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < all_R.size(); ++k)
      all_inv_R[k] = 1. / all_R[k];
  }



  void
  Solver::evaluate_stage(const Real tau, const bool first_stage,
                         const std::function<void()> *team_task)
  {
    const std::size_t n   = state.particles.n_owned();
    double            t0  = omp_get_wtime();
    const auto        lap = [&t0](double &phase) {
      const double t1 = omp_get_wtime();
      phase += t1 - t0;
      t0 = t1;
    };
    state.panels.geometry_at(tau, geometry);

    fill_fluid_stage_arrays();
    lap(times.stage_setup);

    // Verlet candidates of the fluid (cells of size max R_i + skin).
    update_candidates();
    lap(times.cells);

    add_ghosts(first_stage);
    lap(times.ghosts);

    // The ghosts in cells of size max R_i (mixed radii: graded).
    const std::size_t ng = ghost.size();
    search.build_ghost_cells(ghost, ng,
                             distribution.is_active() ? &distribution.ghost_grid() : nullptr,
                             64 * (n + ng) + 1000000);
    lap(times.cells);
    // All radii equal (no resolution zones): R_ij = R_i without a division.
    const bool uniform = (radius_min == radius_max);
    if (scheme == Scheme::delta_sph)
      uniform ? neighbor_sweep<true, true, true>() : neighbor_sweep<true, true, false>();
    else if (reconstruction == Reconstruction::muscl)
      uniform ? neighbor_sweep<true, false, true>() : neighbor_sweep<true, false, false>();
    else
      uniform ? neighbor_sweep<false, false, true>() : neighbor_sweep<false, false, false>();
    const NeighborList &neighbors = search.neighbors();
    if (distribution.is_active())
      {
        // The owned particles' pairs (the halo's lists are this rank's
        // helpers), over the ranks.
        std::uint64_t pairs = 0;
        for (std::size_t i = 0; i < n; ++i)
          pairs += static_cast<std::uint64_t>(neighbors.end(i) - neighbors.begin(i));
        comm->sum(&pairs, 1);
        state.n_pairs += pairs;
      }
    else
      state.n_pairs += neighbors.n_pairs();
    lap(times.gradients);

    const double alongside_before = times.alongside;
    interactions(first_stage, team_task);
    // The alongside work run in the sweep is its own phase.
    t0 += times.alongside - alongside_before;
    lap(times.interactions);
  }



  Diagnostics
  Solver::diagnostics() const
  {
    Diagnostics d;
    d.time              = state.time;
    d.E_P               = state.ledger.E_P;
    d.E_K               = state.ledger.E_K;
    d.E_C               = state.ledger.E_C;
    d.E_V               = state.ledger.E_V;
    d.E_TOT             = state.ledger.total();
    d.E_M               = state.ledger.mechanical();
    d.E_body_fluid      = state.ledger.E_bf;
    d.closure           = state.ledger.closure();
    d.n_wall_bounces    = state.n_wall_bounces;
    d.E_wall_bounces    = state.E_wall_bounces;
    d.boundary_force    = state.boundary_force;
    std::uint64_t n_all = state.particles.n_owned();
    comm->sum(&n_all, 1);
    d.n_particles         = static_cast<decltype(d.n_particles)>(n_all);
    d.n_ghosts            = ghost.size();
    d.n_steps             = state.n_steps;
    d.n_pair_interactions = state.n_pairs;

    // Exact sums (each thread's, merged): the same for any thread count.
    const std::size_t n = state.particles.n_owned();
    // E_K_state, E_P_state, mass, momentum.
    std::vector<std::array<ExactSum, 5>> sums(static_cast<std::size_t>(omp_get_max_threads()));
    Real                                 vmax2 = 0., front = -std::numeric_limits<Real>::max();
#pragma omp parallel for schedule(static) reduction(max : vmax2, front)
    for (std::size_t i = 0; i < n; ++i)
      {
        auto      &t  = sums[static_cast<std::size_t>(omp_get_thread_num())];
        const Real mi = state.particles.mass[i];
        const Vec2 vi = state.particles.velocity[i];
        const Real v2 = norm_square(vi);
        t[0].add(0.5 * mi * v2);
        t[1].add(-mi * dot(prm.gravity, state.particles.position[i] - prm.potential_datum));
        t[2].add(mi);
        t[3].add(mi * vi.x);
        t[4].add(mi * vi.y);
        vmax2 = std::max(vmax2, v2);
        front = std::max(front, state.particles.position[i].x);
      }
    std::array<ExactSum, 5> all = merged(sums);
    comm->sum(all.data(), all.size());
    double extrema[2] = {vmax2, front};
    comm->max(extrema, 2);
    vmax2       = extrema[0];
    front       = extrema[1];
    d.E_K_state = all[0].value();
    d.E_P_state = all[1].value();
    d.mass      = all[2].value();
    d.momentum  = Vec2(all[3].value(), all[4].value());
    d.v_max     = std::sqrt(vmax2);
    d.front_x   = front;
    return d;
  }



  Solver::State
  Solver::save_state() const
  {
    return state;
  }



  void
  Solver::restore_state(const State &saved)
  {
    if (saved.loads.size() != state.loads.size() ||
        saved.panels.n_panels() != state.panels.n_panels())
      throw RuntimeError("restore_state: the state has other panel groups than the solver");
    state      = saved;
    panels_set = false;
    search.invalidate(); // the particle order may differ
  }



  Real
  Solver::probe_pressure(const Vec2 &point) const
  {
    // Shepard normalization over the fluid particles (exact sums).
    ExactSum  nd[2];
    ExactSum &num = nd[0], &den = nd[1];
    for (std::size_t j = 0; j < state.particles.n_owned(); ++j)
      {
        const Real R  = state.particles.radius[j];
        const Real r2 = norm_square(point - state.particles.position[j]);
        if (r2 >= R * R)
          continue;
        const Real w = WendlandC2Kernel::value(std::sqrt(r2), R) * state.particles.volume[j];
        num.add(w * state.particles.pressure[j]);
        den.add(w);
      }
    comm->sum(nd, 2);
    const Real d = den.value();
    return d > 0. ? num.value() / d : 0.;
  }



  std::uint64_t
  Solver::count_inside(const std::vector<std::array<Vec2, 2>> &outline) const
  {
    std::uint64_t inside = 0;
    if (!outline.empty())
      {
        Vec2 lo = outline[0][0], hi = outline[0][0];
        for (const auto &s : outline)
          for (const Vec2 &e : s)
            {
              lo = Vec2(std::min(lo.x, e.x), std::min(lo.y, e.y));
              hi = Vec2(std::max(hi.x, e.x), std::max(hi.y, e.y));
            }
        const std::size_t n = state.particles.n_owned();
#pragma omp parallel for schedule(static) reduction(+ : inside)
        for (std::size_t i = 0; i < n; ++i)
          {
            const Vec2 x = state.particles.position[i];
            if (x.x < lo.x || x.x > hi.x || x.y < lo.y || x.y > hi.y)
              continue;
            // Ray towards +x: count the segments it crosses (a segment's
            // lower end point included, its upper one excluded, so that a
            // vertex on the ray counts once).
            bool odd = false;
            for (const auto &s : outline)
              {
                const Vec2 &a = s[0], &b = s[1];
                if ((a.y > x.y) == (b.y > x.y))
                  continue;
                const Real xc = a.x + (x.y - a.y) * (b.x - a.x) / (b.y - a.y);
                if (xc > x.x)
                  odd = !odd;
              }
            if (!odd)
              continue;
            // Deeper than the slack of the wall bounce: a particle on a wet
            // face that a coupled solid's step left a sliver inside is put
            // back when the panels are set at the next step.
            const Real slack  = bounce_slack_of(i);
            Real       depth2 = std::numeric_limits<Real>::max();
            for (const auto &s : outline)
              {
                const Vec2 ab = s[1] - s[0];
                const Real t =
                  std::clamp(dot(x - s[0], ab) / std::max(norm_square(ab), Real(1e-300)), Real(0),
                             Real(1));
                depth2 = std::min(depth2, norm_square(x - (s[0] + t * ab)));
              }
            inside += depth2 > slack * slack ? 1 : 0;
          }
      }
    comm->sum(&inside, 1);
    return inside;
  }



  std::vector<std::pair<std::string, Real>>
  Solver::probe_values() const
  {
    std::vector<std::pair<std::string, Real>> out;
    for (const auto &p : prm.probes)
      out.emplace_back(p.name, probe_pressure(p.position + state.time * p.velocity));
    return out;
  }



  std::vector<HistoryColumn>
  Solver::history_columns(const Diagnostics &d, const bool wall_loads) const
  {
    // Energies per unit depth (masses in kg/m): J/m; counts: "1".
    std::vector<HistoryColumn> c = {{"E_P", "J/m", d.E_P},
                                    {"E_K", "J/m", d.E_K},
                                    {"E_C", "J/m", d.E_C},
                                    {"E_V", "J/m", d.E_V},
                                    {"E_TOT", "J/m", d.E_TOT},
                                    {"E_M", "J/m", d.E_M},
                                    {"E_body_fluid", "J/m", d.E_body_fluid},
                                    {"closure", "J/m", d.closure},
                                    {"v_max", "m/s", d.v_max},
                                    {"front_x", "m", d.front_x},
                                    {"n_particles", "1", Real(d.n_particles)},
                                    {"n_wall_bounces", "1", Real(d.n_wall_bounces)},
                                    {"E_wall_bounces", "J/m", d.E_wall_bounces}};
    for (const auto &[name, p] : probe_values())
      c.push_back({name + "_p", "Pa", p});
    if (!wall_loads)
      return c;
    // Walls are the panel groups 0, 1, ... in the order of `Walls`.
    Vec2 force;
    Real p_max = 0., p_max_x = 0.;
    for (unsigned int w = 0; w < prm.walls.size(); ++w)
      {
        if (!(norm(prm.walls[w].velocity) > 0.))
          continue;
        const auto &wall_loads_w = state.loads[w];
        const auto  panels_w     = panel_kinematics(w);
        for (std::size_t k = 0; k < wall_loads_w.size(); ++k)
          {
            force += wall_loads_w[k].force_rk_mean;
            if (wall_loads_w[k].n_averaged > 0 && wall_loads_w[k].averaged_pressure > p_max)
              {
                p_max   = wall_loads_w[k].averaged_pressure;
                p_max_x = 0.5 * (panels_w[k].x_begin.x + panels_w[k].x_end.x);
              }
          }
      }
    // Forces per unit depth: N/m.
    c.insert(c.end(), {{"Fx", "N/m", force.x},
                       {"Fy", "N/m", force.y},
                       {"wall_p_max", "Pa", p_max},
                       {"wall_p_max_x", "m", p_max_x}});
    return c;
  }
} // namespace fsi::sph
