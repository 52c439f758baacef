// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file pair_physics.h
 * @brief The terms of one particle pair (i, j) of the SPH right-hand side,
 *        one functor per scheme: DeltaSphPair (eqs. 11-14) and
 *        RiemannPair<muscl, limiter> (eqs. 30-39). The symmetric sweep
 *        (solver_sweeps.cc) is the same for both.
 */
#ifndef FSI_FLUID_PAIR_PHYSICS_H
#define FSI_FLUID_PAIR_PHYSICS_H

#include "fluid/kernel_wendland_c2.h"
#include "fluid/riemann_solver.h"
#include "fluid/types.h"

#include <cmath>
#include <cstddef>

namespace fsi::sph
{
  /** The terms of one pair (i, j) of the right-hand side. */
  struct PairTerms
  {
    Vec2 G;             ///< grad_i W_ij
    Real force_factor;  ///< -(P_i + P_j) + Pi_ij, eqs. (13), (33), (38)
    Real omega;         ///< omega_j (read once for the pair)
    Real visc;          ///< Pi_ij (14) or Pi'_ij (36)
    Real drho;          ///< contribution to drho_i/dt, eqs. (12), (34)
    Real dissipation;   ///< contribution to dE_V/dt / omega_i, eqs. (25)+(27), (39)
    Real drho_j;        ///< the same pair seen from j: contribution to drho_j/dt
    Real dissipation_j; ///< and to dE_V/dt / omega_j
  };

  /** Everything a pair needs of particle i (loaded once per particle). */
  struct ParticleI
  {
    Vec2 x, v;
    Real R, inv_R, rho, p, omega;
    Vec2 grad;   ///< grad rho_i (delta-SPH) or grad P_i (MUSCL)
    Mat2 grad_v; ///< grad v_i (MUSCL)
  };

  /** The stage arrays a pair reads of particle j (fluid particles, then
   * ghosts), and the constants of the scheme. Held by value in the pair
   * functors: the vectorized pair loops then keep the pointers in
   * registers (through a reference they gathered them at every vector of
   * pairs). */
  struct PairFields
  {
    const Vec2 *x, *v, *grad_rho, *grad_p;
    const Mat2 *grad_v;
    const Real *p, *rho, *omega, *R, *inv_R;
    Real        c0;    ///< speed of sound C_0 [m/s]
    Real        rho0;  ///< reference density [kg/m^3]
    Real        delta; ///< delta of delta-SPH, eq. (12)
  };

  /** The geometric part of a pair, common to both schemes. */
  template <bool uniform>
  struct PairGeometry
  {
    Vec2 xij;     ///< x_i - x_j
    Real r2, r;   ///< |x_ij|^2, |x_ij|
    Real inv_Rij; ///< 1/R_ij with R_ij = (R_i + R_j)/2
    Vec2 G;       ///< grad_i W_ij

    PairGeometry(const ParticleI &part_i, const PairFields &f, const std::size_t j)
      : xij(part_i.x - f.x[j])
      , r2(norm_square(xij))
      , r(std::sqrt(r2))
      , inv_Rij(part_i.inv_R)
    {
      // Symmetric in i and j; without a division when all radii are equal.
      if constexpr (!uniform)
        {
          const Real Rj = f.R[j];
          inv_Rij       = (Rj == part_i.R) ? part_i.inv_R : 2. / (part_i.R + Rj);
        }
      G = WendlandC2Kernel::gradient_factor_from_distance(r, inv_Rij) * xij;
    }
  };

  /**
   * delta-SPH (Antuono et al.): artificial viscosity Pi_ij (eq. 14) and the
   * density diffusion psi_ij with the renormalized density gradients
   * (eq. 12). Branch-free (selects only), so that the fluid pair loop
   * vectorizes.
   */
  template <bool uniform>
  struct DeltaSphPair
  {
    PairFields f;

    /** What the pairs of particle @p i read of it. */
    ParticleI
    particle_i(const std::size_t i) const
    {
      return {f.x[i], f.v[i],     f.R[i],        f.inv_R[i], f.rho[i],
              f.p[i], f.omega[i], f.grad_rho[i], Mat2()};
    }

    /** The terms of pair (i, j) with viscosity coefficient @p alpha; with
     * @p mirror (std::true_type) also j's terms, computed as j's own
     * evaluation of the pair would compute them. */
    template <class Mirror>
    PairTerms
    operator()(const ParticleI &part_i, const std::size_t j, const Real alpha, Mirror) const
    {
      constexpr bool              with_mirror = Mirror::value;
      const PairGeometry<uniform> g(part_i, f, j);
      PairTerms                   t;
      // By component: GCC 12 does not vectorize the remainder of the pair
      // loop over a struct copy (doc/theory/sph.md, "Bits and lanes").
      t.G.x         = g.G.x;
      t.G.y         = g.G.y;
      const Vec2 vj = f.v[j];
      const Real pj = f.p[j], wj = f.omega[j];
      t.omega        = wj;
      const Real dvG = dot(vj - part_i.v, t.G);
      // eq. (14), with x_ji = x_j - x_i in psi (Antuono et al.: diffusion
      // from high to low density).
      const Real h       = 0.5 / g.inv_Rij;
      const Real eta     = 1. / (g.r2 + 0.01 * h * h);
      t.visc             = alpha * h * f.c0 * f.rho0 * dot(g.xij, part_i.v - vj) * eta;
      const Real bracket = (f.rho[j] - part_i.rho) + 0.5 * dot(part_i.grad + f.grad_rho[j], g.xij);
      const Real psiG    = -2. * f.delta * h * f.c0 * bracket * eta * dot(g.xij, t.G);
      t.force_factor     = -(part_i.p + pj) + t.visc;
      t.drho             = (-part_i.rho * dvG + psiG) * wj; // eq. (12)
      t.dissipation =
        (-(part_i.p / part_i.rho) * psiG + 0.5 * t.visc * dvG) * wj; // eqs. (25), (27)
      if constexpr (with_mirror)
        {
          // From j: visc and dvG are the same, psiG changes sign.
          const Real rhoj = f.rho[j];
          t.drho_j        = (-rhoj * dvG + (-psiG)) * part_i.omega;
          t.dissipation_j = (-(pj / rhoj) * (-psiG) + 0.5 * t.visc * dvG) * part_i.omega;
        }
      return t;
    }
  };

  /**
   * Riemann-SPH (Vila; Oger et al.): the linearized Riemann problem along
   * e = (x_j - x_i)/r with the acoustic impedance rho_0 C_0
   * (doc/theory/sph.md eq. R1), optionally with MUSCL reconstruction and the
   * limiter @p lim; fluxes eqs. (33)-(35), dissipation eq. (39).
   * Branch-free, so that the fluid pair loop vectorizes.
   */
  template <bool muscl, Limiter lim, bool uniform>
  struct RiemannPair
  {
    PairFields f;
    Real       Z;          ///< rho_0 C_0
    Real       half_inv_Z; ///< 1 / (2 Z)

    explicit RiemannPair(const PairFields &fields)
      : f(fields)
      , Z(fields.rho0 * fields.c0)
      , half_inv_Z(0.5 / Z)
    {
    }

    /** What the pairs of particle @p i read of it. */
    ParticleI
    particle_i(const std::size_t i) const
    {
      ParticleI part_i{f.x[i], f.v[i],     f.R[i], f.inv_R[i], f.rho[i],
                       f.p[i], f.omega[i], Vec2(), Mat2()};
      if constexpr (muscl)
        {
          part_i.grad   = f.grad_p[i];
          part_i.grad_v = f.grad_v[i];
        }
      return part_i;
    }

    /** The terms of pair (i, j) (@p alpha is not used: the dissipation is
     * the Riemann solver's); with @p mirror also j's terms, computed from
     * i's evaluation with e, x_ij, G, u_i, u_j and u_e negated (the Riemann
     * solver and the limiters are odd, bit for bit: riemann_solver.h). */
    template <class Mirror>
    PairTerms
    operator()(const ParticleI &part_i, const std::size_t j, const Real /*alpha*/, Mirror) const
    {
      constexpr bool              with_mirror = Mirror::value;
      const PairGeometry<uniform> g(part_i, f, j);
      PairTerms                   t;
      t.G.x         = g.G.x;
      t.G.y         = g.G.y;
      const Vec2 vj = f.v[j];
      const Real pj = f.p[j], wj = f.omega[j];
      t.omega        = wj;
      const Real dvG = dot(vj - part_i.v, t.G);
      // r = 0 gives G = 0 and e = 0, hence no contribution.
      const Real inv_r = (g.r2 > 0.) ? 1. / g.r : 0.;
      const Vec2 e     = (-inv_r) * g.xij;
      const Real ui = dot(part_i.v, e), uj = dot(vj, e);
      Real       pl = part_i.p, pr = pj, ul = ui, ur = uj;
      if constexpr (muscl)
        {
          // MUSCL: limited linear extrapolation to the mid point.
          const Vec2 xji = -g.xij;
          const Real dp = pj - part_i.p, du = uj - ui;
          pl = part_i.p + 0.5 * limit_slope(dot(part_i.grad, xji), dp, lim);
          pr = pj - 0.5 * limit_slope(dot(f.grad_p[j], xji), dp, lim);
          ul = ui + 0.5 * limit_slope(dot(e, part_i.grad_v * xji), du, lim);
          ur = uj - 0.5 * limit_slope(dot(e, f.grad_v[j] * xji), du, lim);
        }
      const RiemannState star = solve_linearized_riemann(pl, ul, pr, ur, Z, half_inv_Z);
      const Real         eG   = dot(e, t.G);
      t.force_factor          = -2. * star.pressure;                               // eq. (33)
      t.visc                  = part_i.p + pj - 2. * star.pressure;                // eq. (36)
      t.drho                  = -2. * part_i.rho * (star.velocity - ui) * eG * wj; // eq. (34)
      const Real psiG         = -part_i.rho * (2. * star.velocity - ui - uj) * eG; // eq. (35)
      t.dissipation = (-(part_i.p / part_i.rho) * psiG + 0.5 * t.visc * dvG) * wj; // eq. (39)
      if constexpr (with_mirror)
        {
          // From j: u_i -> -u_j, u_j -> -u_i, u_e -> -u_e; P_e, eG, visc
          // and dvG are the same.
          const Real rhoj  = f.rho[j];
          const Real psiGj = -rhoj * (2. * (-star.velocity) - (-uj) - (-ui)) * eG;
          t.drho_j         = -2. * rhoj * ((-star.velocity) - (-uj)) * eG * part_i.omega;
          t.dissipation_j  = (-(pj / rhoj) * psiGj + 0.5 * t.visc * dvG) * part_i.omega;
        }
      return t;
    }
  };
} // namespace fsi::sph

#endif
