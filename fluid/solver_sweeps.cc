// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file solver_sweeps.cc
 * @brief The particle-interaction sweeps of sph::Solver: renormalized
 * gradients, and the delta-SPH (eqs. 12-14) and Riemann-SPH (eqs. 31-34)
 * right-hand sides with their energy rates (eqs. 18-29, 39-40) and the panel
 * loads (eq. 44). The gradients: every particle gathers its own sums. The
 * interactions: each fluid pair is evaluated once, by its lower index, whose
 * block keeps the other side's terms in a buffer of its own; every particle
 * then sums its terms and the buffers that reach it in block order. No
 * atomics, and the same sums for any number of threads.
 */
#include "fluid/block_passes.h"
#include "fluid/errors.h"
#include "fluid/kernel_wendland_c2.h"
#include "fluid/riemann_solver.h"
#include "fluid/solver.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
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
    // second, vectorized pass over the list just made.
    const std::size_t n        = state.particles.n_owned();
    const std::size_t n_all    = all_x.size();
    const std::size_t ng       = n_all - n;
    const std::size_t n_blocks = (n + particle_block_size - 1) / particle_block_size;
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
    neighbors.prepare(n);
    const Vec2 *X = all_x.data(), *V = all_v.data();
    const Real *RR = all_R.data(), *IR = all_inv_R.data(), *RHO = all_rho.data(),
               *P = all_p.data(), *W = all_omega.data();
    // A particle up to half its kernel radius beyond a wall's line still
    // sees that wall's ghosts (they push it back: a particle a sliver beyond
    // is put back at the end of the step, one deeper has crossed the wall);
    // one farther beyond is on the other side of a body.
    const Real behind    = 0.5;
    const bool open_ends = prm.open_wall_ends();

#pragma omp parallel for schedule(dynamic, 1)
    for (std::size_t b = 0; b < n_blocks; ++b)
      {
        // The list is filled in a thread-local vector and copied into the
        // block once: push_back on neighbors.block(b) itself writes its
        // vector header, which shares a cache line with the headers of the
        // blocks the other threads fill (this false sharing made the sweep
        // slower on two threads than on one).
        thread_local std::vector<ParticleIndex> list;
        list.clear();
        thread_local std::vector<std::size_t> wide; // see widen()
        const std::size_t i_end = std::min(n, (b + 1) * particle_block_size);
        for (std::size_t i = b * particle_block_size; i < i_end; ++i)
          {
            const Vec2          xi = X[i];
            const Real          Ri = RR[i];
            const std::size_t   first = list.size();
            const ParticleIndex *cb   = candidates.begin(i);
            const std::size_t   nc    = candidates.end(i) - cb;
            const std::size_t   nc_lower = candidates.upper(i) - cb;

            // Fluid: compact the candidates within R_ij (branch-free), those
            // j < i, then those j > i (the candidates' order).
            list.resize(first + nc);
            ParticleIndex *out = list.data() + first;
            std::size_t    m   = 0;
            std::size_t    m_lower = 0;
            for (std::size_t k = 0; k < nc; ++k)
              {
                if (k == nc_lower)
                  m_lower = m;
                const ParticleIndex j   = cb[k];
                const Real          Rij = uniform ? Ri : 0.5 * (Ri + RR[j]);
                out[m]                  = j;
                m += (norm_square(xi - X[j]) < Rij * Rij) ? 1 : 0;
              }
            if (nc_lower == nc)
              m_lower = m;
            list.resize(first + m);
            const std::size_t middle = list.size();

            // Ghosts, in cell order: those of sorted[k0, k1) within R_ij. A
            // single mirror ghost only for a particle on its panel's side
            // (and over its chain with open ends; corner ghosts: as they are).
            const auto take_ghosts = [&](const std::uint32_t k0, const std::uint32_t k1) {
              for (std::uint32_t k = k0; k < k1; ++k)
                {
                  const std::uint32_t g   = ghost_cells.sorted[k];
                  const auto          j   = static_cast<ParticleIndex>(n + g);
                  const Real          Rij = 0.5 * (Ri + RR[j]);
                  if (norm_square(xi - X[j]) < Rij * Rij &&
                      (ghost.panel_b[g] >= 0 ||
                       PanelBoundary::sees_ghost(geometry, ghost.panel_a[g], xi, behind * Ri,
                                                 open_ends)))
                    list.push_back(j);
                }
            };
            if (ng > 0 && ghost_cells.graded())
              ghost_cells.for_each_cell_near(xi, Ri, 1., take_ghosts);
            else if (ng > 0)
              {
                int cx, cy;
                ghost_cells.cell_coordinates(xi, cx, cy);
                const int rg = ghost_cells.range;
                for (int jy = std::max(cy - rg, 0); jy <= std::min(cy + rg, ghost_cells.n_y - 1);
                     ++jy)
                  {
                    const std::size_t row = static_cast<std::size_t>(jy) * ghost_cells.n_x;
                    take_ghosts(ghost_cells.cell_start[row + std::max(cx - rg, 0)],
                                ghost_cells.cell_start[row + std::min(cx + rg, ghost_cells.n_x - 1) + 1]);
                  }
              }
            neighbors.set_range(i, static_cast<std::uint32_t>(first),
                                static_cast<std::uint32_t>(first + m_lower),
                                static_cast<std::uint32_t>(middle),
                                static_cast<std::uint32_t>(list.size()));
            if constexpr (!gradients)
              continue;

            // A = sum_j grad_i W_ij (x_j - x_i)^T omega_j and the gradient
            // sums of the density or of pressure and velocity.
            const Vec2 vi = V[i];
            const Real inv_Ri = IR[i], rhoi = RHO[i], pi = P[i];
            Real       axx = 0., axy = 0., ayx = 0., ayy = 0.;
            Real       s0x = 0., s0y = 0., s1x = 0., s1y = 0., s2x = 0., s2y = 0.;
            const std::ptrdiff_t nl =
              widen(list.data() + first, static_cast<std::ptrdiff_t>(list.size() - first), i,
                    wide);
            const std::size_t *const jl = wide.data();
#pragma omp simd reduction(+ : axx, axy, ayx, ayy, s0x, s0y, s1x, s1y, s2x, s2y)
            for (std::ptrdiff_t k = 0; k < nl; ++k)
              {
                const std::size_t j = jl[k];
                // Component by component: `xi - X[j]` (a Vec2 copy of X[j])
                // kept GCC 12 from vectorizing this loop.
                const Vec2 xij{xi.x - X[j].x, xi.y - X[j].y};
                Real       inv_Rij = inv_Ri; // 1/R_ij
                if constexpr (!uniform)
                  {
                    const Real Rj = RR[j];
                    inv_Rij       = (Rj == Ri) ? inv_Ri : 2. / (Ri + Rj);
                  }
                const Vec2 G = (WendlandC2Kernel::gradient_factor_from_distance(
                                  std::sqrt(norm_square(xij)), inv_Rij)
                                * W[j]) * xij;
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
                    const Real dp = P[j] - pi, du = V[j].x - vi.x, dv = V[j].y - vi.y;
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
                grad_v[i]     = {gx.x, gx.y, gy.x, gy.y};
              }
          }
        neighbors.block(b).assign(list.begin(), list.end());
      }

    if constexpr (!gradients)
      return;
    // Ghosts: the mirrored gradient, with the hydrostatic part of eq. (16)
    // continued instead of mirrored: grad phi_G = M grad phi_i + (I - M) grad phi_hyd.
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t g = 0; g < ng; ++g)
      {
        const ParticleIndex i  = ghost.mother[g];
        const Mat2         &M  = ghost.mirror[g];
        const Mat2          IM = {1. - M.xx, -M.xy, -M.yx, 1. - M.yy};
        const Vec2 hyd_p = all_rho[i] * prm.gravity; // grad P of hydrostatics
        if constexpr (density_gradient)
          {
            const Real c = eos.sound_speed(all_rho[i]);
            grad_rho[n + g] = M * grad_rho[i] + IM * (hyd_p / (c * c));
          }
        else
          {
            grad_p[n + g] = M * grad_p[i] + IM * hyd_p;
            grad_v[n + g] = M * grad_v[i] * transpose(M);
          }
      }
  }

  template void Solver::neighbor_sweep<true, true, false>();
  template void Solver::neighbor_sweep<true, false, false>();
  template void Solver::neighbor_sweep<false, false, false>();
  template void Solver::neighbor_sweep<true, true, true>();
  template void Solver::neighbor_sweep<true, false, true>();
  template void Solver::neighbor_sweep<false, false, true>();



  namespace
  {
    /** The terms of one pair (i, j) of the right-hand side. */
    struct PairTerms
    {
      Vec2 G;     ///< grad_i W_ij
      Real fterm; ///< -(P_i + P_j) + Pi_ij, eqs. (13), (33), (38)
      Real omega; ///< omega_j (read once for the pair)
      Real visc;  ///< Pi_ij (14) or Pi'_ij (36)
      Real drho;  ///< contribution to drho_i/dt, eqs. (12), (34)
      Real ev;    ///< contribution to dE_V/dt / omega_i, eqs. (25)+(27), (39)
      Real drho_j; ///< the same pair seen from j: contribution to drho_j/dt
      Real ev_j;   ///< and to dE_V/dt / omega_j
    };

    /** Everything a pair needs of particle i. */
    struct Side
    {
      Vec2 x, v;
      Real R, inv_R, rho, p, omega;
      Vec2 grad;   ///< grad rho_i (delta-SPH) or grad P_i (MUSCL)
      Mat2 grad_v; ///< grad v_i (MUSCL)
    };
  } // namespace



  template <Scheme scheme, bool muscl, bool uniform, Limiter lim>
  void
  Solver::interaction_sweep(const bool first_stage, const std::function<void()> *team_task)
  {
    const std::size_t n        = state.particles.n_owned();
    const std::size_t np       = state.panels.n_panels();
    const std::size_t n_blocks = (n + particle_block_size - 1) / particle_block_size;
    const Vec2        g        = prm.gravity;
    const Real        c0       = prm.speed_of_sound;
    const Real        rho0     = prm.reference_density;
    const Real        alpha    = prm.alpha_delta;
    const Real        alpha_w  = prm.wall_alpha < 0. ? prm.alpha_delta : prm.wall_alpha;
    const Real        delta    = prm.delta_delta;
    // Acoustic impedance of the linearized Riemann solver: the reference
    // state rho_0 C_0 (doc/theory/sph.md eq. R1).
    const Real        Z          = rho0 * c0;
    const Real        half_inv_Z = 0.5 / Z;

    const Vec2 *X = all_x.data(), *V = all_v.data(), *GP = grad_p.data(), *GR = grad_rho.data();
    const Mat2 *GV = grad_v.data();
    const Real *P = all_p.data(), *RHO = all_rho.data(), *W = all_omega.data(), *RR = all_R.data();

    // The pair terms, written once for the fluid and the ghost loops.
    // Branch-free (selects only), so that the fluid loop vectorizes. The
    // captures are by value: by reference, the vectorized loop gathered the
    // array pointers themselves from the closure at every vector of pairs.
    // With `mirror`, also the terms of the pair seen from j (drho_j, ev_j;
    // the force on j is -fterm omega_i G): each is computed as j's own
    // evaluation of the pair would compute it, from i's evaluation with e,
    // x_ij, G, u_i, u_j and u_e negated (the Riemann solver and the limiters
    // are odd, bit for bit: riemann_solver.h).
    const auto pair = [=](const Side &si, const std::size_t j, const Real alpha_pair,
                          auto mirror) -> PairTerms {
      constexpr bool with_mirror = decltype(mirror)::value;
      PairTerms  t;
      const Vec2 xij = si.x - X[j];
      const Real r2  = norm_square(xij);
      const Real r   = std::sqrt(r2);
      const Real Rj  = RR[j];
      // 1/R_ij with R_ij = (R_i + R_j)/2, symmetric in i and j (without a
      // division when all particles have the same radius).
      Real inv_Rij = si.inv_R;
      if constexpr (!uniform)
        inv_Rij = (Rj == si.R) ? si.inv_R : 2. / (si.R + Rj);
      t.G = WendlandC2Kernel::gradient_factor_from_distance(r, inv_Rij) * xij;
      const Vec2 vj      = V[j];
      const Real pj = P[j], wj = W[j];
      t.omega       = wj;
      const Real dvG = dot(vj - si.v, t.G);
      if constexpr (scheme == Scheme::delta_sph)
        {
          // eq. (14), with x_ji = x_j - x_i in psi (Antuono et al.:
          // diffusion from high to low density).
          const Real h   = 0.5 / inv_Rij;
          const Real eta = 1. / (r2 + 0.01 * h * h);
          t.visc = alpha_pair * h * c0 * rho0 * dot(xij, si.v - vj) * eta;
          const Real bracket = (RHO[j] - si.rho) + 0.5 * dot(si.grad + GR[j], xij);
          const Real psiG    = -2. * delta * h * c0 * bracket * eta * dot(xij, t.G);
          t.fterm = -(si.p + pj) + t.visc;
          t.drho  = (-si.rho * dvG + psiG) * wj;                         // eq. (12)
          t.ev    = (-(si.p / si.rho) * psiG + 0.5 * t.visc * dvG) * wj; // eqs. (25), (27)
          if constexpr (with_mirror)
            {
              // From j: visc and dvG are the same, psiG changes sign.
              const Real rhoj = RHO[j];
              t.drho_j = (-rhoj * dvG + (-psiG)) * si.omega;
              t.ev_j   = (-(pj / rhoj) * (-psiG) + 0.5 * t.visc * dvG) * si.omega;
            }
        }
      else
        {
          // Linearized Riemann problem along e = (x_j - x_i)/r; r = 0 gives
          // G = 0 and e = 0, hence no contribution.
          const Real inv_r = (r2 > 0.) ? 1. / r : 0.;
          const Vec2 e     = (-inv_r) * xij;
          const Real ui = dot(si.v, e), uj = dot(vj, e);
          Real       pl = si.p, pr = pj, ul = ui, ur = uj;
          if constexpr (muscl)
            {
              // MUSCL: limited linear extrapolation to the mid point.
              const Vec2 xji = -xij;
              const Real dp  = pj - si.p, du = uj - ui;
              pl = si.p + 0.5 * limit_slope(dot(si.grad, xji), dp, lim);
              pr = pj - 0.5 * limit_slope(dot(GP[j], xji), dp, lim);
              ul = ui + 0.5 * limit_slope(dot(e, si.grad_v * xji), du, lim);
              ur = uj - 0.5 * limit_slope(dot(e, GV[j] * xji), du, lim);
            }
          const RiemannState star = solve_linearized_riemann(pl, ul, pr, ur, Z, half_inv_Z);
          const Real         eG   = dot(e, t.G);
          t.fterm = -2. * star.pressure;                                  // eq. (33)
          t.visc  = si.p + pj - 2. * star.pressure;                       // eq. (36)
          t.drho  = -2. * si.rho * (star.velocity - ui) * eG * wj;        // eq. (34)
          const Real psiG = -si.rho * (2. * star.velocity - ui - uj) * eG; // eq. (35)
          t.ev = (-(si.p / si.rho) * psiG + 0.5 * t.visc * dvG) * wj;     // eq. (39)
          if constexpr (with_mirror)
            {
              // From j: u_i -> -u_j, u_j -> -u_i, u_e -> -u_e; P_e, eG, visc
              // and dvG are the same.
              const Real rhoj  = RHO[j];
              const Real psiGj = -rhoj * (2. * (-star.velocity) - (-uj) - (-ui)) * eG;
              t.drho_j = -2. * rhoj * ((-star.velocity) - (-uj)) * eG * si.omega;
              t.ev_j   = (-(pj / rhoj) * psiGj + 0.5 * t.visc * dvG) * si.omega;
            }
        }
      return t;
    };

    accel.resize(n);
    drho.resize(n);
    own_sums.resize(n);
    block_rates.assign(n_blocks, EnergyRates());
    block_force.assign(n_blocks * np, Vec2());
    block_power.assign(n_blocks * np, 0.);
    block_boundary.assign(n_blocks, Vec2());

    // Symmetric sweep: each fluid pair is evaluated once, by the lower index
    // i (its half list [upper(i), split(i))); the terms of j go into the
    // buffer of i's block, which covers the particles [b B, mirror_end[b])
    // (the layout is set with the candidates, update_candidates()). A
    // particle's sum is then its own terms plus the buffers of the blocks
    // that reach it, in block order: the same for any number of threads.
    PairSums *const own = own_sums.data();

    // Pass 1: the pairs.
    const auto pass_pairs = [&](const std::size_t b) {
          thread_local std::vector<std::size_t> wide; // see widen()
          thread_local std::vector<Real>        jfx, jfy, jdrho, jev;
          EnergyRates       rates;
          Vec2             *bforce = block_force.data() + b * np;
          Real             *bpower = block_power.data() + b * np;
          const std::size_t base   = b * particle_block_size;
          const std::size_t i_end  = std::min(n, base + particle_block_size);
          PairSums *const   buffer = mirror_sums.data() + mirror_offset[b];
          std::fill(buffer, buffer + (mirror_end[b] - base), PairSums());
          for (std::size_t i = base; i < i_end; ++i)
            {
              // Loaded once here: read inside the pair loop they were gathered
              // at every vector of pairs.
              const Real wi = W[i];
              Side si{X[i], V[i], RR[i], all_inv_R[i], RHO[i], P[i], wi, Vec2(), Mat2()};
              if constexpr (scheme == Scheme::delta_sph)
                si.grad = GR[i];
              else if constexpr (muscl)
                {
                  si.grad   = GP[i];
                  si.grad_v = GV[i];
                }
              // sum_j [...] grad_i W_ij omega_j  (= rho_i dv/dt - rho_i g)
              Real fx = 0., fy = 0., drho_i = 0., ev = 0.; // ev: dE_V/dt / omega_i
              Real ebf = 0.; // dE_body/fluid/dt / omega_i

              // Fluid neighbours j > i, both sides of each pair.
              const ParticleIndex *jb = neighbors.upper(i), *js = neighbors.split(i);
              const std::ptrdiff_t     nu = js - jb;
              const std::ptrdiff_t     nf = widen(jb, nu, i, wide);
              const std::size_t *const jw = wide.data();
              if (jfx.size() < static_cast<std::size_t>(nf))
                {
                  jfx.resize(nf);
                  jfy.resize(nf);
                  jdrho.resize(nf);
                  jev.resize(nf);
                }
              Real *const tfx = jfx.data(), *const tfy = jfy.data(),
                          *const tdrho = jdrho.data(), *const tev = jev.data();
#pragma omp simd reduction(+ : fx, fy, drho_i, ev)
              for (std::ptrdiff_t k = 0; k < nf; ++k)
                {
                  const std::size_t j  = jw[k];
                  const PairTerms   t  = pair(si, j, alpha, std::true_type());
                  const Real        fw = t.fterm * t.omega;
                  fx += fw * t.G.x;
                  fy += fw * t.G.y;
                  drho_i += t.drho;
                  ev += t.ev;
                  // j's force: fterm omega_i grad_j W_ji, grad_j W_ji = -G.
                  const Real fwj = t.fterm * wi;
                  tfx[k]         = fwj * (-t.G.x);
                  tfy[k]         = fwj * (-t.G.y);
                  tdrho[k]       = t.drho_j;
                  tev[k]         = t.ev_j;
                }
              for (std::ptrdiff_t k = 0; k < nu; ++k)
                {
                  PairSums &a = buffer[jb[k] - base];
                  a.fx += tfx[k];
                  a.fy += tfy[k];
                  a.drho += tdrho[k];
                  a.ev += tev[k];
                }

              // Ghost neighbours: also the boundary power, eq. (29) / (40), and
              // the force of the fluid on the panel, eq. (44).
              for (const ParticleIndex *jp = js; jp != neighbors.end(i); ++jp)
                {
                  const ParticleIndex j  = *jp;
                  const PairTerms     t  = pair(si, j, alpha_w, std::false_type());
                  const Real          wj = t.omega;
                  fx += t.fterm * wj * t.G.x;
                  fy += t.fterm * wj * t.G.y;
                  drho_i += t.drho;
                  ev += t.ev;
                  const Vec2        vj = V[j];
                  const Real        pj = P[j];
                  const std::size_t gi = j - n;
                  const Real        pair_power =
                    (-(si.p * dot(vj, t.G) + pj * dot(si.v, t.G))
                     + 0.5 * t.visc * dot(vj + si.v, t.G)) * wj;
                  ebf += pair_power;
                  const Vec2 f_on_body = (-t.fterm * wi * wj) * t.G;
                  const int  pa = ghost.panel_a[gi], pb = ghost.panel_b[gi];
                  if (pb < 0)
                    {
                      bforce[pa] += f_on_body;
                      bpower[pa] += wi * pair_power;
                    }
                  else
                    {
                      // Corner ghost: the force split along the two normals, the
                      // power along the wall parts of v_G (doc/theory/sph.md,
                      // "Panel loads").
                      const Vec2 na = geometry[pa].normal, nb = geometry[pb].normal;
                      const Real det = cross(na, nb);
                      const Real ca  = cross(f_on_body, nb) / det;
                      const Real cb  = cross(na, f_on_body) / det;
                      bforce[pa] += ca * na;
                      bforce[pb] += cb * nb;
                      const Real common = (-si.p + 0.5 * t.visc) * wj * wi;
                      const Real powa   = common * dot(ghost.wall_a[gi], t.G);
                      const Real powb   = common * dot(ghost.wall_b[gi], t.G);
                      const Real rest   = wi * pair_power - powa - powb;
                      bpower[pa] += powa + 0.5 * rest;
                      bpower[pb] += powb + 0.5 * rest;
                    }
                }
              own[i] = {fx, fy, drho_i, ev};
              rates.body_fluid += wi * ebf; // eq. (29) / (40)
            }
          block_rates[b] = rates;
    };

    // Pass 2: each particle's sums, its derivatives and energy rates.
    const auto pass_sums = [&](const std::size_t b) {
          EnergyRates      &rates = block_rates[b];
          Vec2              boundary;
          const std::size_t base  = b * particle_block_size;
          const std::size_t i_end = std::min(n, base + particle_block_size);
          for (std::size_t i = base; i < i_end; ++i)
            {
              PairSums s = own[i];
              for (std::size_t c = mirror_first_block[b]; c <= b; ++c)
                if (i < mirror_end[c])
                  {
                    const PairSums &a =
                      mirror_sums[mirror_offset[c] + (i - c * particle_block_size)];
                    s.fx += a.fx;
                    s.fy += a.fy;
                    s.drho += a.drho;
                    s.ev += a.ev;
                  }
              const Real wi = W[i], rhoi = RHO[i];
              const Vec2 vi = V[i];
              const Real mi = state.particles.mass[i];
              const Vec2 ai = Vec2(s.fx, s.fy) / rhoi + g; // eq. (13) / (33)
              accel[i]      = ai;
              drho[i]       = s.drho;
              rates.potential += -mi * dot(vi, g);            // eq. (18)
              rates.kinetic += mi * dot(vi, ai);              // eq. (21)
              rates.compressible += wi * P[i] / rhoi * s.drho; // eq. (26)
              rates.viscous += wi * s.ev;                     // eq. (27) / (39)
              if (first_stage)
                boundary += (wi * rhoi) * (ai - g);
            }
          block_boundary[b] = boundary;
    };

    times.alongside += run_block_passes(n_blocks, pass_pairs, pass_sums, team_task);

    // Ordered reductions.
    stage_rates = EnergyRates();
    stage_force.assign(np, Vec2());
    stage_power.assign(np, 0.);
    Vec2 boundary;
    for (std::size_t b = 0; b < n_blocks; ++b)
      {
        stage_rates += block_rates[b];
        boundary += block_boundary[b];
        for (std::size_t k = 0; k < np; ++k)
          {
            stage_force[k] += block_force[b * np + k];
            stage_power[k] += block_power[b * np + k];
          }
      }
    if (first_stage)
      state.boundary_force = boundary;
  }

  template void Solver::interaction_sweep<Scheme::delta_sph, false, false>(bool, const std::function<void()> *);
  template void Solver::interaction_sweep<Scheme::riemann, true, false, Limiter::minmod>(bool, const std::function<void()> *);
  template void Solver::interaction_sweep<Scheme::riemann, true, false, Limiter::van_leer>(bool, const std::function<void()> *);
  template void Solver::interaction_sweep<Scheme::riemann, false, false>(bool, const std::function<void()> *);
  template void Solver::interaction_sweep<Scheme::delta_sph, false, true>(bool, const std::function<void()> *);
  template void Solver::interaction_sweep<Scheme::riemann, true, true, Limiter::minmod>(bool, const std::function<void()> *);
  template void Solver::interaction_sweep<Scheme::riemann, true, true, Limiter::van_leer>(bool, const std::function<void()> *);
  template void Solver::interaction_sweep<Scheme::riemann, false, true>(bool, const std::function<void()> *);
} // namespace fsi::sph
