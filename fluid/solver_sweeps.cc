// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file solver_sweeps.cc
 * @brief The particle-interaction sweeps of sph::Solver: renormalized
 * gradients, and the delta-SPH (eqs. (12)-(14)) and Riemann-SPH
 * (eqs. (31)-(34)) right-hand sides with their energy rates (eqs. (18)-(29),
 * (39)-(40)) and the panel loads (eq. (44)). The gradients: every particle
 * gathers its own sums. The interactions: each fluid pair is evaluated once,
 * by its lower index, whose block keeps the other side's terms in a buffer
 * of its own; every particle then sums its terms and the buffers that reach
 * it in block order. No atomics, and the same sums for any number of threads.
 */
#include "fluid/block_passes.h"
#include "fluid/errors.h"
#include "fluid/kernel_wendland_c2.h"
#include "fluid/pair_physics.h"
#include "fluid/riemann_solver.h"
#include "fluid/solver.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <functional>
#include <utility>

namespace fsi::sph
{
  namespace
  {
    /** @p n rounded up to whole vectors of the pair loops (8 doubles: one
     * AVX-512 vector). The pair loops run over whole vectors, the last one
     * filled up with particle i itself: a self pair adds exact zeros
     * (x_ii = 0 gives grad W = 0), and no scalar remainder runs. */
    constexpr std::ptrdiff_t
    whole_vectors(const std::ptrdiff_t n)
    {
      constexpr std::ptrdiff_t lanes = 8;
      return (n + lanes - 1) / lanes * lanes;
    }


    /** The neighbour indices jb[0, n) as 64-bit integers in @p buffer, filled
     * up to whole_vectors(n) with @p self; returns that count. Over the
     * lists' 32-bit indices GCC 12 vectorizes the pair loops 16 pairs at a
     * time (two vectors per double, more spills, a longer scalar remainder),
     * over 64-bit ones 8 at a time. */
    std::ptrdiff_t
    widen(const ParticleIndex *jb, const std::ptrdiff_t n, const std::size_t self,
          std::vector<std::size_t> &buffer)
    {
      const std::ptrdiff_t padded = whole_vectors(n);
      if (buffer.size() < static_cast<std::size_t>(padded))
        buffer.resize(padded);
      std::copy(jb, jb + n, buffer.begin());
      std::fill(buffer.begin() + n, buffer.begin() + padded, self);
      return padded;
    }
  } // namespace



  template <bool gradients, bool density_gradient, bool uniform>
  void
  Solver::neighbor_sweep()
  {
    // The exact neighbours of the stage: the Verlet candidates within R_ij
    // (fluid) and the ghosts within R_ij found in the ghost cells. With
    // gradients, the pairs are summed into the renormalized gradients in a
    // second, vectorized pass over the list just made. Several ranks: the
    // halo particles get their fluid neighbours too, for the held blocks'
    // pairs, but no ghosts and no gradients (those come from their owners,
    // M2).
    const std::size_t n_all = all_x.size();
    if constexpr (gradients)
      {
        if constexpr (density_gradient)
          grad_rho.resize(n_all);
        else
          {
            grad_p.resize(n_all);
            grad_v.resize(n_all);
          }
      }
    const auto gradient = [this](const std::size_t i, const ParticleIndex *const list,
                                 const std::size_t n_list) {
      if constexpr (gradients)
        renormalized_gradient<density_gradient, uniform>(i, list, n_list);
      else
        {
          (void)i;
          (void)list;
          (void)n_list;
        }
    };
    search.build_lists<uniform>(stage_points(), ghost, geometry, prm.open_wall_ends(), gradient);
    if constexpr (gradients)
      {
        if (distribution.is_active())
          distribution.receive_halo_gradients<density_gradient>(gradient_fields(),
                                                                state.particles.n_owned(),
                                                                times.halo_messages);
        ghost_gradients<density_gradient>();
      }
  }



  template <bool density_gradient, bool uniform>
  void
  Solver::renormalized_gradient(const std::size_t i, const ParticleIndex *const list,
                                const std::size_t n_list)
  {
    // A = sum_j grad_i W_ij (x_j - x_i)^T omega_j and the gradient sums of
    // the density or of pressure and velocity.
    thread_local std::vector<std::size_t> wide; // see widen()
    const Vec2                           *X = all_x.data(), *V = all_v.data();
    const Real *RR = all_R.data(), *RHO = all_rho.data(), *P = all_p.data(), *W = all_omega.data();
    const Vec2  xi = X[i], vi = V[i];
    const Real  Ri = RR[i], inv_Ri = all_inv_R[i], rhoi = RHO[i], p_i = P[i];
    Real        axx = 0., axy = 0., ayx = 0., ayy = 0.;
    Real        s0x = 0., s0y = 0., s1x = 0., s1y = 0., s2x = 0., s2y = 0.;
    const std::ptrdiff_t     nl = widen(list, static_cast<std::ptrdiff_t>(n_list), i, wide);
    const std::size_t *const jl = wide.data();
#pragma omp simd reduction(+ : axx, axy, ayx, ayy, s0x, s0y, s1x, s1y, s2x, s2y)
    for (std::ptrdiff_t k = 0; k < nl; ++k)
      {
        const std::size_t j = jl[k];
        // Component by component: `xi - X[j]` (a Vec2 copy of X[j]) kept
        // GCC 12 from vectorizing this loop.
        const Vec2 xij{xi.x - X[j].x, xi.y - X[j].y};
        Real       inv_Rij = inv_Ri; // 1/R_ij
        if constexpr (!uniform)
          {
            const Real Rj = RR[j];
            inv_Rij       = (Rj == Ri) ? inv_Ri : 2. / (Ri + Rj);
          }
        const Vec2 G =
          (WendlandC2Kernel::gradient_factor_from_distance(std::sqrt(norm_square(xij)), inv_Rij) *
           W[j]) *
          xij;
        axx -= G.x * xij.x;
        axy -= G.x * xij.y;
        ayx -= G.y * xij.x;
        ayy -= G.y * xij.y;
        if constexpr (density_gradient)
          {
            const Real d = RHO[j] - rhoi;
            s0x += d * G.x;
            s0y += d * G.y;
          }
        else
          {
            const Real dp = P[j] - p_i, du = V[j].x - vi.x, dv = V[j].y - vi.y;
            s0x += dp * G.x;
            s0y += dp * G.y;
            s1x += du * G.x;
            s1y += du * G.y;
            s2x += dv * G.x;
            s2y += dv * G.y;
          }
      }
    // Renormalization (gradient exact for linear fields). Near a free
    // surface A degenerates; there the uncorrected sum is used.
    const Mat2 A   = {axx, axy, ayx, ayy};
    const Real det = determinant(A);
    Mat2       L   = Mat2::identity();
    if (det > 0.1)
      L = {A.yy / det, -A.xy / det, -A.yx / det, A.xx / det};
    if constexpr (density_gradient)
      grad_rho[i] = L * Vec2(s0x, s0y);
    else
      {
        grad_p[i]     = L * Vec2(s0x, s0y);
        const Vec2 gx = L * Vec2(s1x, s1y), gy = L * Vec2(s2x, s2y);
        grad_v[i] = {gx.x, gx.y, gy.x, gy.y};
      }
  }



  template <bool density_gradient>
  void
  Solver::ghost_gradients()
  {
    // The mirrored gradient, with the hydrostatic part of eq. (16) continued
    // instead of mirrored: grad phi_G = M grad phi_i + (I - M) grad phi_hyd.
    const std::size_t n  = n_fluid; // ghosts follow the fluid points
    const std::size_t ng = all_x.size() - n;
#pragma omp parallel for schedule(static)
    for (std::size_t g = 0; g < ng; ++g)
      {
        const ParticleIndex i = ghost.mother[g];
        if (i == Distribution::foreign_mother) // another rank's: its owner sends it below
          continue;
        const Mat2 &M     = ghost.mirror[g];
        const Mat2  IM    = {1. - M.xx, -M.xy, -M.yx, 1. - M.yy};
        const Vec2  hyd_p = all_rho[i] * prm.gravity; // grad P of hydrostatics
        if constexpr (density_gradient)
          {
            const Real c    = eos.sound_speed(all_rho[i]);
            grad_rho[n + g] = M * grad_rho[i] + IM * (hyd_p / (c * c));
          }
        else
          {
            grad_p[n + g] = M * grad_p[i] + IM * hyd_p;
            grad_v[n + g] = M * grad_v[i] * transpose(M);
          }
      }
    if (distribution.is_active())
      distribution.exchange_ghost_gradients<density_gradient>(gradient_fields(), n,
                                                              times.halo_messages);
  }



  template void
  Solver::neighbor_sweep<true, true, false>();
  template void
  Solver::neighbor_sweep<true, false, false>();
  template void
  Solver::neighbor_sweep<false, false, false>();
  template void
  Solver::neighbor_sweep<true, true, true>();
  template void
  Solver::neighbor_sweep<true, false, true>();
  template void
  Solver::neighbor_sweep<false, false, true>();



  void
  Solver::set_mirror_layout()
  {
    // The held blocks: one rank, every block of storage indices; several,
    // the blocks of gids of the owned and halo particles, members merged in
    // gid order (both parts are).
    const std::size_t                 n          = state.particles.n_owned();
    const std::size_t                 nf         = n_fluid;
    const std::size_t                 B          = particle_block_size;
    const bool                        several    = distribution.is_active();
    const std::vector<std::uint32_t> &point_gid  = distribution.point_gids();
    const NeighborList               &candidates = search.candidates();
    held_members.resize(nf);
    held_begin.clear();
    for (std::size_t k = 0; k < nf; ++k)
      held_members[k] = static_cast<ParticleIndex>(k);
    if (several)
      {
        std::vector<ParticleIndex> local = held_members;
        std::merge(local.begin(), local.begin() + n, local.begin() + n, local.end(),
                   held_members.begin(), [&](const ParticleIndex a, const ParticleIndex b) {
                     return point_gid[a] < point_gid[b];
                   });
      }
    for (std::size_t k = 0, last = std::size_t(-1); k < nf; ++k)
      {
        const std::size_t c = several ? point_gid[held_members[k]] / B : k / B;
        if (c != last)
          held_begin.push_back(k);
        last = c;
      }
    held_begin.push_back(nf);
    const std::size_t n_held = held_begin.size() - 1;

    // Per held block, the owned particles its share of the sweep can reach
    // while the candidates hold: its owned members and their owned
    // candidates j > i (one rank: [b B, one past the largest), as before).
    mirror_lo.resize(n_held);
    mirror_end.resize(n_held);
#pragma omp parallel for schedule(static)
    for (std::size_t h = 0; h < n_held; ++h)
      {
        std::size_t lo = n, hi = 0;
        for (std::size_t k = held_begin[h]; k < held_begin[h + 1]; ++k)
          {
            const ParticleIndex i = held_members[k];
            if (i < n)
              {
                lo = std::min<std::size_t>(lo, i);
                hi = std::max<std::size_t>(hi, i + 1);
              }
            for (const ParticleIndex *j = candidates.upper(i); j != candidates.split(i); ++j)
              if (*j < n)
                {
                  lo = std::min<std::size_t>(lo, *j);
                  hi = std::max<std::size_t>(hi, *j + 1);
                }
          }
        mirror_lo[h]  = hi > 0 ? lo : 0;
        mirror_end[h] = hi;
      }
    mirror_offset.assign(n_held + 1, 0);
    for (std::size_t h = 0; h < n_held; ++h)
      mirror_offset[h + 1] = mirror_offset[h] + (mirror_end[h] - mirror_lo[h]);
    mirror_sums.resize(mirror_offset[n_held]);
    set_sum_blocks();
  }



  void
  Solver::set_sum_blocks()
  {
    // Per block of owned particles, the held blocks that reach it, ascending.
    const std::size_t n        = state.particles.n_owned();
    const std::size_t B        = particle_block_size;
    const std::size_t n_held   = held_begin.size() - 1;
    const std::size_t n_blocks = (n + B - 1) / B;
    sum_begin.assign(n_blocks + 1, 0);
    for (std::size_t h = 0; h < n_held; ++h)
      if (mirror_end[h] > mirror_lo[h])
        for (std::size_t b = mirror_lo[h] / B; b <= (mirror_end[h] - 1) / B; ++b)
          ++sum_begin[b + 1];
    for (std::size_t b = 0; b < n_blocks; ++b)
      sum_begin[b + 1] += sum_begin[b];
    sum_blocks.resize(sum_begin[n_blocks]);
    std::vector<std::size_t> fill(sum_begin.begin(), sum_begin.end() - 1);
    for (std::size_t h = 0; h < n_held; ++h)
      if (mirror_end[h] > mirror_lo[h])
        for (std::size_t b = mirror_lo[h] / B; b <= (mirror_end[h] - 1) / B; ++b)
          sum_blocks[fill[b]++] = static_cast<std::uint32_t>(h);
  }



  PairFields
  Solver::pair_fields() const
  {
    return {all_x.data(),   all_v.data(),     grad_rho.data(),    grad_p.data(),
            grad_v.data(),  all_p.data(),     all_rho.data(),     all_omega.data(),
            all_R.data(),   all_inv_R.data(), prm.speed_of_sound, prm.reference_density,
            prm.delta_delta};
  }



  template <class Pair>
  void
  Solver::interaction_sweep(const Pair &pair, const bool first_stage,
                            const std::function<void()> *team_task)
  {
    const std::size_t n        = state.particles.n_owned();
    const std::size_t np       = state.panels.n_panels();
    const std::size_t n_blocks = (n + particle_block_size - 1) / particle_block_size;
    const std::size_t n_held   = held_begin.size() - 1;
    accel.resize(n);
    drho.resize(n);
    own_sums.resize(n);
    thread_sums.resize(static_cast<std::size_t>(omp_get_max_threads()));
    for (StageSums &t : thread_sums)
      t.clear(np);

    // Symmetric sweep: each fluid pair is evaluated once, by the lower index
    // i (its half list [upper(i), split(i))); the terms of j go into the
    // buffer of i's block, which covers the owned particles
    // [mirror_lo[h], mirror_end[h]) (the layout is set with the candidates,
    // update_candidates()). A particle's sum is then its own terms plus the
    // buffers of the blocks that reach it, in block order: the same for any
    // number of threads, and of ranks (a halo member of a block evaluates
    // its pairs with the owned particles again, for their sums).
    const auto pass_pairs = [&](const std::size_t h) { pair_pass(pair, h); };
    const auto pass_sums  = [&](const std::size_t b) { sum_pass(b, first_stage); };
    times.alongside +=
      run_block_passes(n_held, pass_pairs, n_blocks, pass_sums, team_task, pair_shares, sum_shares);
    reduce_stage_sums(first_stage);
  }



  template <class Pair>
  void
  Solver::pair_pass(const Pair &pair, const std::size_t h)
  {
    const std::size_t n       = state.particles.n_owned();
    const Real        alpha   = prm.alpha_delta;
    const Real        alpha_w = prm.wall_alpha < 0. ? prm.alpha_delta : prm.wall_alpha;
    StageSums        &mine    = thread_sums[static_cast<std::size_t>(omp_get_thread_num())];
    const std::size_t base    = mirror_lo[h];
    PairSums *const   buffer  = mirror_sums.data() + mirror_offset[h];
    std::fill(buffer, buffer + (mirror_end[h] - base), PairSums());
    for (std::size_t k = held_begin[h]; k < held_begin[h + 1]; ++k)
      {
        const std::size_t i = held_members[k];
        // Loaded once here: read inside the pair loop they were gathered at
        // every vector of pairs.
        const ParticleI part_i = pair.particle_i(i);
        PairSums        sums   = fluid_pairs(pair, part_i, i, base, buffer, alpha);
        if (i >= n) // a halo member: its own sums are its owner's
          continue;
        const Real boundary_power = ghost_pairs(pair, part_i, i, mine, alpha_w, sums);
        own_sums[i]               = sums;
        rates_acc[i].body_fluid +=
          stage_weight * (part_i.omega * boundary_power); // eq. (29) / (40)
      }
  }



  template <class Pair>
  Solver::PairSums
  Solver::fluid_pairs(const Pair &pair_ref, const ParticleI &part_i, const std::size_t i,
                      const std::size_t base, PairSums *const buffer, const Real alpha) const
  {
    thread_local std::vector<std::size_t> wide; // see widen()
    thread_local std::vector<Real>        j_fx, j_fy, j_drho, j_dissipation;
    // By value: the vectorized loop keeps the functor's pointers in registers.
    const Pair pair = pair_ref;
    // sum_j [...] grad_i W_ij omega_j  (= rho_i dv/dt - rho_i g)
    Real fx = 0., fy = 0., drho_i = 0., dissipation = 0.;

    // Fluid neighbours j > i, both sides of each pair.
    const ParticleIndex     *jb = search.neighbors().upper(i), *js = search.neighbors().split(i);
    const std::ptrdiff_t     nu = js - jb;
    const std::ptrdiff_t     nf = widen(jb, nu, i, wide);
    const std::size_t *const jw = wide.data();
    if (j_fx.size() < static_cast<std::size_t>(nf))
      {
        j_fx.resize(nf);
        j_fy.resize(nf);
        j_drho.resize(nf);
        j_dissipation.resize(nf);
      }
    Real *const to_fx = j_fx.data(), *const to_fy = j_fy.data(), *const to_drho = j_drho.data(),
                *const to_dissipation = j_dissipation.data();
#pragma omp simd reduction(+ : fx, fy, drho_i, dissipation)
    for (std::ptrdiff_t k = 0; k < nf; ++k)
      {
        const std::size_t j  = jw[k];
        const PairTerms   t  = pair(part_i, j, alpha, std::true_type());
        const Real        fw = t.force_factor * t.omega;
        fx += fw * t.G.x;
        fy += fw * t.G.y;
        drho_i += t.drho;
        dissipation += t.dissipation;
        // j's force: force_factor omega_i grad_j W_ji, grad_j W_ji = -G.
        const Real fwj    = t.force_factor * part_i.omega;
        to_fx[k]          = fwj * (-t.G.x);
        to_fy[k]          = fwj * (-t.G.y);
        to_drho[k]        = t.drho_j;
        to_dissipation[k] = t.dissipation_j;
      }
    const auto push = [&](const std::ptrdiff_t k) {
      PairSums &a = buffer[jb[k] - base];
      a.fx += to_fx[k];
      a.fy += to_fy[k];
      a.drho += to_drho[k];
      a.dissipation += to_dissipation[k];
    };
    const std::size_t n_own = state.particles.n_owned();
    if (n_fluid == n_own) // one rank, or no halo
      for (std::ptrdiff_t k = 0; k < nu; ++k)
        push(k);
    else
      for (std::ptrdiff_t k = 0; k < nu; ++k)
        if (jb[k] < n_own) // a halo particle's terms are its owner's
          push(k);
    return {fx, fy, drho_i, dissipation};
  }



  template <class Pair>
  Real
  Solver::ghost_pairs(const Pair &pair, const ParticleI &part_i, const std::size_t i,
                      StageSums &panel_sums, const Real alpha_w, PairSums &sums) const
  {
    // Ghost neighbours: also the boundary power, eq. (29) / (40), and the
    // force of the fluid on the panel, eq. (44). The force and power on a
    // panel are summed over a run of ghosts of that panel, then added to the
    // exact sums: the same numbers for any split of the particles.
    const std::size_t n              = n_fluid; // ghosts follow the fluid points
    Real              boundary_power = 0.;      // dE_body/fluid/dt / omega_i
    int               run_panel      = -1;
    Vec2              run_force;
    Real              run_power = 0.;
    const auto        flush     = [&]() {
      if (run_panel < 0)
        return;
      const auto k = static_cast<std::size_t>(run_panel);
      panel_sums.force_x[k].add(run_force.x);
      panel_sums.force_y[k].add(run_force.y);
      panel_sums.power[k].add(run_power);
      run_panel = -1;
      run_force = Vec2();
      run_power = 0.;
    };
    const bool pair_planes = prm.pair_plane_ghosts();
    for (const ParticleIndex *jp = search.neighbors().split(i); jp != search.neighbors().end(i);
         ++jp)
      {
        const ParticleIndex j  = *jp;
        const std::size_t   gi = j - n;
        const int           pa = ghost.panel_a[gi], pb = ghost.panel_b[gi];
        if (pair_planes && pb < 0)
          if (const std::int32_t own = pair_panel(i, pa);
              own >= 0 && (own != pa || !(geometry[pa].va == geometry[pa].vb)))
            {
              boundary_power += plane_ghost_pair(pair, part_i, j, own, alpha_w, panel_sums, sums);
              continue;
            }
        if (pair_planes && pb >= 0 && PanelBoundary::is_point_image(geometry, pa, pb))
          {
            // A point image through a joint: the wall velocity of its pair
            // the mean of the two panels' mean velocities (not the joint's),
            // as the half and half load does work at.
            boundary_power += plane_ghost_pair(pair, part_i, j, pb, alpha_w, panel_sums, sums);
            continue;
          }
        const PairTerms t  = pair(part_i, j, alpha_w, std::false_type());
        const Real      wj = t.omega;
        sums.fx += t.force_factor * wj * t.G.x;
        sums.fy += t.force_factor * wj * t.G.y;
        sums.drho += t.drho;
        sums.dissipation += t.dissipation;
        const Vec2 vj         = all_v[j];
        const Real pj         = all_p[j];
        const Real pair_power = (-(part_i.p * dot(vj, t.G) + pj * dot(part_i.v, t.G)) +
                                 0.5 * t.visc * dot(vj + part_i.v, t.G)) *
                                wj;
        boundary_power += pair_power;
        const Vec2 f_on_body = (-t.force_factor * part_i.omega * wj) * t.G;
        if (pb < 0)
          {
            if (pa != run_panel)
              {
                flush();
                run_panel = pa;
              }
            run_force += f_on_body;
            run_power += part_i.omega * pair_power;
            continue;
          }
        if (PanelBoundary::is_point_image(geometry, pa, pb))
          {
            // Point image through the joint the two panels share: half of
            // the force and of the power on each.
            const Vec2 half_f = 0.5 * f_on_body;
            const Real half_p = 0.5 * part_i.omega * pair_power;
            panel_sums.force_x[pa].add(half_f.x);
            panel_sums.force_y[pa].add(half_f.y);
            panel_sums.force_x[pb].add(half_f.x);
            panel_sums.force_y[pb].add(half_f.y);
            panel_sums.power[pa].add(half_p);
            panel_sums.power[pb].add(half_p);
            continue;
          }
        // Corner ghost: the force split along the two normals, the power
        // along the wall parts of v_G (doc/theory/sph.md, "Panel loads").
        const Vec2 na = geometry[pa].normal, nb = geometry[pb].normal;
        const Real det = cross(na, nb);
        const Real ca  = cross(f_on_body, nb) / det;
        const Real cb  = cross(na, f_on_body) / det;
        const Vec2 fa = ca * na, fb = cb * nb;
        panel_sums.force_x[pa].add(fa.x);
        panel_sums.force_y[pa].add(fa.y);
        panel_sums.force_x[pb].add(fb.x);
        panel_sums.force_y[pb].add(fb.y);
        const Real common = (-part_i.p + 0.5 * t.visc) * wj * part_i.omega;
        const Real powa   = common * dot(ghost.wall_a[gi], t.G);
        const Real powb   = common * dot(ghost.wall_b[gi], t.G);
        const Real rest   = part_i.omega * pair_power - powa - powb;
        panel_sums.power[pa].add(powa + 0.5 * rest);
        panel_sums.power[pb].add(powb + 0.5 * rest);
      }
    flush();
    return boundary_power;
  }



  std::int32_t
  Solver::pair_panel(const std::size_t i, const std::int32_t b) const
  {
    constexpr Real     cos_45 = 0.70710678118654752;
    const Vec2         nb     = geometry[b].normal;
    std::int32_t       found  = -1;
    const std::int32_t own[2] = {own_panel_a[i], own_panel_b[i]};
    for (const std::int32_t a : own)
      {
        if (a == b)
          return b;
        if (a >= 0 && found < 0 && dot(geometry[a].normal, nb) > cos_45)
          found = a;
      }
    return found;
  }



  Solver::PlaneGhost
  Solver::plane_ghost(const ParticleI &part_i, const ParticleIndex j, const std::int32_t a,
                      const Vec2 &V) const
  {
    // The ghost j of mother k across panel b, seen by i whose own panel is
    // a, mirrored instead across the plane through the mid point of the two
    // projections, normal to the mean of the two normals, with the wall
    // velocity V. Everything is derived from the ghost's own data (the
    // mother may be another rank's): x_k, v_k and the gradients by undoing
    // b's reflection. A point image through the joint of b and a, or a
    // ghost across a = b, keeps its place and takes V only.
    const std::size_t    gi = j - n_fluid;
    const PanelGeometry &ga = geometry[a], &gb = geometry[ghost.panel_a[gi]];
    const Vec2           xG = all_x[j], vG = all_v[j];
    const Real           rhoG  = all_rho[j];
    const bool           point = ghost.panel_b[gi] >= 0;
    PlaneGhost           g{xG, vG, Vec2(), Vec2(), Mat2(), all_p[j], rhoG};
    // The ghost's mirror, as build_ghosts() made it (GhostSet::mirror is
    // not sent with another rank's ghosts).
    const Mat2 Mb = point ? Mat2{-1., 0., 0., -1.} : reflection(gb.normal);
    Mat2       T  = {1., 0., 0., 1.}; // the ghost's data to the plane's
    if (point)
      g.v = vG - ghost.wall_a[gi] + 2. * V;
    else if (&ga == &gb)
      g.v = vG - ghost.wall_a[gi] + 2. * dot(V, gb.normal) * gb.normal;
    else
      {
        const Real dG = dot(xG - gb.a, gb.normal); // <= 0
        const Vec2 xk = xG - 2. * dG * gb.normal;
        const Vec2 pk = xG - dG * gb.normal;
        const Vec2 pi = part_i.x - dot(part_i.x - ga.a, ga.normal) * ga.normal;
        const Vec2 c  = 0.5 * (pi + pk);
        Vec2       np = ga.normal + gb.normal;
        np            = (1. / norm(np)) * np;
        const Mat2 Mp = reflection(np);
        T             = Mp * Mb;
        g.x           = xk - 2. * dot(xk - c, np) * np;
        g.v           = Mp * (Mb * (vG - ghost.wall_a[gi])) + 2. * dot(V, np) * np;
        g.p           = all_p[j] + rhoG * dot(prm.gravity, g.x - xG);
        g.rho         = eos.density(g.p);
      }
    // grad phi = T grad phi_G + (I - T) grad phi_hyd (the identity for
    // T = I: the ghost's own gradients).
    const Mat2 IT    = {1. - T.xx, -T.xy, -T.yx, 1. - T.yy};
    const Vec2 hyd_p = rhoG * prm.gravity; // grad P of hydrostatics
    if (grad_rho.size() > j)
      {
        const Real cs = eos.sound_speed(rhoG);
        g.grad_rho =
          (&ga == &gb || point) ? grad_rho[j] : T * grad_rho[j] + IT * (hyd_p / (cs * cs));
      }
    if (grad_p.size() > j && grad_v.size() > j)
      {
        g.grad_p = (&ga == &gb || point) ? grad_p[j] : T * grad_p[j] + IT * hyd_p;
        g.grad_v = (&ga == &gb || point) ? grad_v[j] : T * grad_v[j] * transpose(T);
      }
    return g;
  }



  template <class Pair>
  Real
  Solver::plane_ghost_pair(const Pair &pair, const ParticleI &part_i, const ParticleIndex j,
                           const std::int32_t a, const Real alpha_w, StageSums &panel_sums,
                           PairSums &sums) const
  {
    // `Ghost mirror = pair plane` (doc/theory/sph.md section 4, "Pair
    // planes"): the pair across the plane it shares with its mirror pair
    // (k, the ghost of i), with the mean of the two panels' mean velocities,
    // so that the two are mirror images.
    const std::int32_t   b  = ghost.panel_a[j - n_fluid];
    const PanelGeometry &ga = geometry[a], &gb = geometry[b];
    const Vec2           Va = 0.5 * (ga.va + ga.vb), Vb = 0.5 * (gb.va + gb.vb);
    const Vec2           V = 0.5 * (Va + Vb);
    PlaneGhost           g = plane_ghost(part_i, j, a, V);
    // The pair through the scheme's own functor, reading the one ghost.
    const Real omega_g = all_omega[j], R_g = all_R[j], inv_R_g = all_inv_R[j];
    Pair       local   = pair;
    local.f.x          = &g.x;
    local.f.v          = &g.v;
    local.f.p          = &g.p;
    local.f.rho        = &g.rho;
    local.f.omega      = &omega_g;
    local.f.R          = &R_g;
    local.f.inv_R      = &inv_R_g;
    local.f.grad_rho   = &g.grad_rho;
    local.f.grad_p     = &g.grad_p;
    local.f.grad_v     = &g.grad_v;
    const PairTerms t  = local(part_i, 0, alpha_w, std::false_type());
    const Real      wj = t.omega;
    sums.fx += t.force_factor * wj * t.G.x;
    sums.fy += t.force_factor * wj * t.G.y;
    sums.drho += t.drho;
    sums.dissipation += t.dissipation;
    const Real pair_power = (-(part_i.p * dot(g.v, t.G) + g.p * dot(part_i.v, t.G)) +
                             0.5 * t.visc * dot(g.v + part_i.v, t.G)) *
                            wj;
    const Vec2 f_on_body = (-t.force_factor * part_i.omega * wj) * t.G;
    const Real power     = part_i.omega * pair_power;
    if (a == b)
      {
        panel_sums.force_x[b].add(f_on_body.x);
        panel_sums.force_y[b].add(f_on_body.y);
        panel_sums.power[b].add(power);
        return pair_power;
      }
    // Half of the load on each panel. With its mirror pair, the power is
    // -f . V exactly; each panel's share is then -(f/2) . (its mean
    // velocity), and what a pair has beyond that, half on each.
    const Vec2 half_f = 0.5 * f_on_body;
    const Real rest   = 0.5 * (power + dot(f_on_body, V));
    panel_sums.force_x[a].add(half_f.x);
    panel_sums.force_y[a].add(half_f.y);
    panel_sums.force_x[b].add(half_f.x);
    panel_sums.force_y[b].add(half_f.y);
    panel_sums.power[a].add(rest - dot(half_f, Va));
    panel_sums.power[b].add(rest - dot(half_f, Vb));
    return pair_power;
  }



  void
  Solver::sum_pass(const std::size_t b, const bool first_stage)
  {
    // Each particle's sums (its own terms, then the buffers of the blocks
    // that reach it, in block order), its derivatives and energy rates.
    const std::size_t n     = state.particles.n_owned();
    const Vec2        g     = prm.gravity;
    StageSums        &mine  = thread_sums[static_cast<std::size_t>(omp_get_thread_num())];
    const std::size_t base  = b * particle_block_size;
    const std::size_t i_end = std::min(n, base + particle_block_size);
    for (std::size_t i = base; i < i_end; ++i)
      {
        PairSums s = own_sums[i];
        for (std::size_t q = sum_begin[b]; q < sum_begin[b + 1]; ++q)
          if (const std::size_t h = sum_blocks[q]; mirror_lo[h] <= i && i < mirror_end[h])
            {
              const PairSums &a = mirror_sums[mirror_offset[h] + (i - mirror_lo[h])];
              s.fx += a.fx;
              s.fy += a.fy;
              s.drho += a.drho;
              s.dissipation += a.dissipation;
            }
        const Real wi = all_omega[i], rhoi = all_rho[i];
        const Vec2 vi  = all_v[i];
        const Real mi  = state.particles.mass[i];
        const Vec2 ai  = Vec2(s.fx, s.fy) / rhoi + g; // eq. (13) / (33)
        accel[i]       = ai;
        drho[i]        = s.drho;
        EnergyRates &r = rates_acc[i];
        const Real   w = stage_weight;
        r.potential += w * (-mi * dot(vi, g));                 // eq. (18)
        r.kinetic += w * (mi * dot(vi, ai));                   // eq. (21)
        r.compressible += w * (wi * all_p[i] / rhoi * s.drho); // eq. (26)
        r.viscous += w * (wi * s.dissipation);                 // eq. (27) / (39)
        if (first_stage)
          {
            const Vec2 f = (wi * rhoi) * (ai - g);
            mine.boundary_x.add(f.x);
            mine.boundary_y.add(f.y);
          }
      }
  }



  void
  Solver::reduce_stage_sums(const bool first_stage)
  {
    // Exact: the same sums for any number of threads.
    const std::size_t np = state.panels.n_panels();
    stage_sums.clear(np);
    for (const StageSums &t : thread_sums)
      stage_sums.merge(t);
    stage_sums.reduce(*comm);
    stage_force.resize(np);
    stage_power.resize(np);
    for (std::size_t k = 0; k < np; ++k)
      {
        stage_force[k] = stage_sums.force(k);
        stage_power[k] = stage_sums.power[k].value();
      }
    if (first_stage)
      state.boundary_force = stage_sums.boundary();
  }



  void
  Solver::interactions(const bool first_stage, const std::function<void()> *team_task)
  {
    // One instantiation of the sweep per scheme, reconstruction, limiter and
    // radii (equal radii: R_ij = R_i without a division).
    const PairFields f       = pair_fields();
    const bool       uniform = (radius_min == radius_max);
    const auto run     = [&](const auto &pair) { interaction_sweep(pair, first_stage, team_task); };
    const auto riemann = [&](auto muscl, auto limiter, auto equal_radii) {
      run(
        RiemannPair<decltype(muscl)::value, decltype(limiter)::value, decltype(equal_radii)::value>(
          f));
    };
    using minmod   = std::integral_constant<Limiter, Limiter::minmod>;
    using van_leer = std::integral_constant<Limiter, Limiter::van_leer>;
    using yes      = std::true_type;
    using no       = std::false_type;
    if (scheme == Scheme::delta_sph)
      uniform ? run(DeltaSphPair<true>{f}) : run(DeltaSphPair<false>{f});
    else if (reconstruction != Reconstruction::muscl)
      uniform ? riemann(no(), minmod(), yes()) : riemann(no(), minmod(), no());
    else if (limiter == Limiter::minmod)
      uniform ? riemann(yes(), minmod(), yes()) : riemann(yes(), minmod(), no());
    else
      uniform ? riemann(yes(), van_leer(), yes()) : riemann(yes(), van_leer(), no());
  }
} // namespace fsi::sph
