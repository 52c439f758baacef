// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file parameters.h
 * @brief sph::Parameters: the plain input aggregate of the SPH solver, with
 * in-class defaults and validate(). Only app/ binds it to a parameter file
 * (section `Fluid`); the entry names below are relative to that section.
 */
#ifndef FSI_FLUID_PARAMETERS_H
#define FSI_FLUID_PARAMETERS_H

#include "fluid/riemann_solver.h"
#include "fluid/types.h"

#include <string>
#include <vector>

namespace fsi::sph
{
  /** An axis-aligned rectangle [lower.x, upper.x] x [lower.y, upper.y] [m]. */
  struct Rectangle
  {
    Vec2 lower;
    Vec2 upper;
  };

  /** A rigid wall: a polyline of at least two points [m]. The fluid is on the
   * left of the direction from points[k] to points[k+1] (list a tank's
   * walls counter-clockwise around the water). */
  struct WallPolyline
  {
    std::vector<Vec2> points;
    /** Its velocity: the whole polyline translates rigidly [m/s]. */
    Vec2 velocity = Vec2();
  };

  /** A rectangle of fluid filled with particles at rest and in hydrostatic
   * equilibrium below its highest edge (the free surface). */
  struct FluidBlock
  {
    Rectangle region;
    Vec2      velocity; ///< initial velocity of all its particles [m/s]
  };

  /** A rectangle with its own particle spacing [m]. Zones may be nested
   * (the innermost zone wins) but must not overlap partially; a nested zone
   * is finer than its parent by at most a factor 2, so that the spacing
   * changes gradually. */
  struct ResolutionZone
  {
    Rectangle region;
    Real      spacing = 0.;
  };

  /** A named pressure probe (history column NAME_p), at rest or moving with
   * a constant velocity (e.g. with a moving wall). */
  struct Probe
  {
    std::string name;
    Vec2        position;          ///< at t = 0 [m]
    Vec2        velocity = Vec2(); ///< [m/s]
  };

  /** The SPH scheme. */
  enum class Scheme
  {
    riemann,
    delta_sph
  };

  /** State reconstruction of the Riemann-SPH scheme. */
  enum class Reconstruction
  {
    first_order,
    muscl
  };

  /**
   * All inputs of the SPH fluid solver. Units are SI. The comment of each
   * field names its entry relative to the `Fluid` section.
   */
  struct Parameters
  {
    /** `Scheme`: "Riemann" (eqs. 30-34) or "delta-SPH" (eqs. 11-14). */
    std::string scheme = "Riemann";
    /** `Reconstruction`: "first order" or "MUSCL" (Riemann only). */
    std::string reconstruction = "MUSCL";
    /** `Limiter`: "minmod" or "van Leer" (MUSCL only). */
    std::string limiter = "minmod";

    /** `Reference density`: rho_0 of eq. (8) [kg/m^3]. */
    Real reference_density = 1000.;
    /** `Speed of sound`: C_0 of eq. (8) [m/s]. */
    Real speed_of_sound = 30.;
    /** `Gravity`: the body force per unit mass g [m/s^2]. */
    Vec2 gravity{0., -9.81};
    /** `Potential energy datum`: the point where E_P = -sum m g . (x - datum)
     * is zero [m]. Only the level of E_P (and E_TOT) depends on it. */
    Vec2 potential_datum{0., 0.};

    /** `Particle spacing`: the reference Delta x of the case, used outside
     * every resolution zone [m]. */
    Real particle_spacing = 0.0025;
    /** `Kernel radius ratio`: R / Delta x, at least 2 (3 in Table 1, 4 in
     * Table 2 of the paper). */
    Real kernel_radius_ratio = 4.;

    /** `CFL number`: dt = CFL min_i R_i / C_0, eq. (9); in (0, 1]. */
    Real cfl = 0.375;
    /** `Body force CFL number`: dt <= C_f sqrt(min_i R_i / |g|); in (0, 1]. */
    Real body_force_cfl = 0.25;
    /** `Fixed time step`: if > 0, stable_time_step() returns it [s]. */
    Real fixed_time_step = 0.;

    /** `Artificial viscosity alpha`: alpha_delta of eq. (14), >= 0. */
    Real alpha_delta = 0.01;
    /** `Density diffusion delta`: delta_delta of eq. (14), >= 0. */
    Real delta_delta = 0.1;
    /** `Wall viscosity alpha`: alpha of the Pi_ij term of eq. (14) for the
     * pairs of a fluid particle and a ghost (delta-SPH only), >= 0; a
     * negative value (the default) means the same as `Artificial viscosity
     * alpha`, as in the paper. */
    Real wall_alpha = -1.;
    /** `Wall bounce tolerance`: a particle that ends a step less than this
     * fraction of its spacing beyond a wall it crossed is mirrored back and
     * its normal velocity reflected (booked as boundary work); 0 = none,
     * any crossing stops the run. */
    Real wall_bounce_tolerance = 0.05;
    /** `Wall approach factor`: with a bounce tolerance, dt <= this *
     * (d_i + tolerance Delta x_i) / v_n,i over the particles within R_i of a
     * panel that approach it at v_n,i (d_i their distance), so that a
     * particle ends a step at most a sliver beyond the wall, where the
     * bounce puts it back (doc/theory/sph.md, "Wall slivers"); in [0, 1],
     * 0 = no such bound. */
    Real wall_approach_factor = 0.5;

    /** `Free wall ends`: "closed" (a ghost is seen by every fluid particle
     * in range, also beyond the free end of its chain of panels, where it
     * acts as a kernel-wide wall around the end; those pairs have no mirror
     * pair and exchange with the fluid energy that no wall load carries) or
     * "open" (only by the particles whose projection falls on the chain,
     * and in the wedge outside a convex joint the point images through it:
     * every pair of a straight wall has its mirror pair, the fluid beyond a
     * free end feels nothing of the wall). doc/theory/sph.md section 4. */
    std::string free_wall_ends = "closed";

    /** `Ghost mirror`: "own panel" (each particle's ghost is its mirror
     * image across its own closest panel, eqs. (16)-(17): the paper's) or
     * "pair plane" (where a particle sees the ghost of a neighbour mirrored
     * across another panel of the same smooth chain, or across a panel
     * whose velocity varies along it, the pair is mirrored across a plane
     * and with a wall velocity that the mirror pair shares: through the mid
     * point of the two projections, normal to the mean of the two normals,
     * the mean of the two panels' mean velocities; its load goes half to
     * each panel). With it every such pair has its exact mirror pair and
     * their power on the fluid is the work of the panel loads: the joints
     * of a curved or bending wall exchange no energy that no load carries.
     * With it, point images through convex joints take that mean velocity
     * too, and a particle a sliver behind a wall's line has a ghost that its
     * neighbours see (GhostOptions::behind_ghosts).
     * doc/theory/sph.md section 4, "Pair planes". */
    std::string ghost_mirror = "own panel";

    /** `Reorder interval`: the particles are cell-sorted every this many
     * steps (>= 1). */
    unsigned int reorder_interval = 10;

    /** `Imbalance tolerance`: several MPI ranks: at a reorder, the ranks'
     * boxes are bisected again when the largest rank's weight exceeds the
     * mean by more than this (doc/theory/parallel.md section 3.3). */
    Real imbalance_tolerance = 0.05;

    /** `Walls`: rigid polylines; `Wall velocities`: their velocities. */
    std::vector<WallPolyline> walls;
    /** `Moving wall panel length`: the segments of a moving wall are split
     * into equal panels no longer than this (their loads and pressures are
     * reported per panel); 0: one panel per segment [m]. */
    Real moving_wall_panel_length = 0.;
    /** `Fluid blocks`: initial fluid, at least one. */
    std::vector<FluidBlock> fluid_blocks;
    /** `Resolution zones`: rectangles with their own spacing. */
    std::vector<ResolutionZone> resolution_zones;
    /** `Probes`: pressure probes, each inside the bounding box (at t = 0)
     * of at least one wall when there are walls. */
    std::vector<Probe> probes;

    /**
     * Check every entry and the combinations of entries. Throws InputError
     * naming the first offending entry, e.g. "Speed of sound".
     */
    void
    validate() const;

    /** The scheme as an enum (after validate()). */
    Scheme
    scheme_type() const;

    /** The reconstruction as an enum (after validate()). */
    Reconstruction
    reconstruction_type() const;

    /** `Free wall ends` = open (after validate()). */
    bool
    open_wall_ends() const
    {
      return free_wall_ends == "open";
    }

    /** `Ghost mirror` = pair plane (after validate()). */
    bool
    pair_plane_ghosts() const
    {
      return ghost_mirror == "pair plane";
    }

    /** The limiter as an enum (after validate()). */
    Limiter
    limiter_type() const;
  };
} // namespace fsi::sph

#endif
