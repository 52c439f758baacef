// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file panel_boundary.h
 * @brief Wall panels (rigid polylines and moving panel groups) and the
 * free-slip ghost particles mirrored across them, paper eqs. (16)-(17).
 */
#ifndef FSI_FLUID_PANEL_BOUNDARY_H
#define FSI_FLUID_PANEL_BOUNDARY_H

#include "fluid/exact_sum.h"
#include "fluid/types.h"

#include <cstdint>
#include <vector>

namespace fsi::sph
{
  /** One straight boundary segment. The fluid is on the left of the
   * direction from x_begin to x_end. Lengths in m, velocities in m/s. */
  struct PanelKinematics
  {
    Vec2 x_begin; ///< first end point [m]
    Vec2 x_end;   ///< second end point [m]
    Vec2 v_begin; ///< velocity of the first end point [m/s]
    Vec2 v_end;   ///< velocity of the second end point [m/s]
  };

  /** A panel at one instant, with derived geometry. */
  struct PanelGeometry
  {
    Vec2          a, b;    ///< end points [m]
    Vec2          va, vb;  ///< end-point velocities [m/s]
    Vec2          tangent; ///< unit vector from a to b
    Vec2          normal;  ///< unit normal into the fluid (left of tangent)
    Real          length;  ///< |b - a| [m]
    std::uint32_t group;   ///< panel group
    /** The panel whose b is this panel's a (of any group), or -1: a free
     * end, where no panel continues the wall. */
    std::int32_t prev = -1;
    /** The panel whose a is this panel's b, or -1 (a free end). */
    std::int32_t next = -1;
  };

  /**
   * Ghost particles of one Runge-Kutta stage, structure of arrays. Ghost g
   * is the mirror image of fluid particle mother[g] across panel panel_a[g]
   * or, at a corner, across panel_a[g] and then panel_b[g].
   */
  struct GhostSet
  {
    std::vector<Vec2>          position; ///< x_G [m]
    std::vector<Vec2>          velocity; ///< v_G, eq. (17) [m/s]
    std::vector<Real>          pressure; ///< P_G, eq. (16) [Pa]
    std::vector<Real>          density;  ///< EOS inverse of P_G [kg/m^3]
    std::vector<Real>          volume;   ///< omega of the mother [m^2]
    std::vector<Real>          radius;   ///< R of the mother [m]
    std::vector<ParticleIndex> mother;   ///< the mirrored fluid particle
    std::vector<std::int32_t>  panel_a;  ///< first mirror panel
    /** Second mirror panel or -1. At a convex joint (panel_a's next,
     * turning away from the fluid: is_point_image()), the ghost is the
     * point image of its mother through the joint instead. */
    std::vector<std::int32_t> panel_b;
    std::vector<Mat2>         mirror; ///< M with x_G - c = M (x_i - c)
    std::vector<Vec2>         wall_a; ///< wall part of v_G due to panel a
    std::vector<Vec2>         wall_b; ///< wall part of v_G due to panel b

    /** Number of ghosts. */
    std::size_t
    size() const
    {
      return position.size();
    }

    /** Remove all ghosts. */
    void
    clear();

    /** Set the number of ghosts (new entries value-initialized). */
    void
    resize(std::size_t n);
  };

  /**
   * All wall panels: panel groups whose end points move with the velocity
   * given at the start of a step (the rigid walls of the parameter file are
   * groups with zero velocity). Builds the ghost particles of free-slip
   * walls and checks that no particle crosses a wall.
   */
  class PanelBoundary
  {
  public:
    /** Add a group of panels; returns its id (0, 1, ...). Throws InputError
     * (entry "Panel group") for a panel of zero length. */
    unsigned int
    add_group(const std::vector<PanelKinematics> &panels);

    /** Replace positions and velocities of a group's panels (same count). */
    void
    set_kinematics(unsigned int group, const std::vector<PanelKinematics> &panels);

    /** Move every panel with its velocity over @p dt. */
    void
    advance(Real dt);

    /** Number of groups. */
    unsigned int
    n_groups() const
    {
      return static_cast<unsigned int>(group_begin.size());
    }

    /** Number of panels of all groups. */
    std::size_t
    n_panels() const
    {
      return kinematics.size();
    }

    /** Global index of the first panel of a group. */
    std::size_t
    first_panel(unsigned int group) const
    {
      return group_begin[group];
    }

    /** Number of panels of a group. */
    std::size_t
    n_panels(unsigned int group) const
    {
      return group_end[group] - group_begin[group];
    }

    /** The current kinematics of a group. */
    std::vector<PanelKinematics>
    group_kinematics(unsigned int group) const;

    /** Geometry of every panel at time offset @p tau after the current
     * positions (x + tau v), with the joints of the chains (prev, next: one
     * panel's b within 1e-6 of the shorter length from another's a). */
    void
    geometry_at(Real tau, std::vector<PanelGeometry> &out) const;

    /** Parameters of the ghost construction. */
    struct GhostOptions
    {
      Vec2 gravity;           ///< g [m/s^2], for the hydrostatic term of eq. (16)
      Real cutoff_extra = 0.; ///< ghosts for 0 <= d < (R_i + cutoff_extra)/2
      /** If set, per particle instead of cutoff_extra: the largest radius of
       * a particle that can be within reach of particle i (mixed radii). */
      const std::vector<Real> *partner_radius = nullptr;
      Real                     rho0           = 1000.; ///< rho_0 [kg/m^3] of eq. (8)
      Real                     c0             = 30.;   ///< C_0 [m/s] of eq. (8)
      /** Point images at convex joints (`Free wall ends = open`): a particle
       * in the wedge outside a convex joint c (beyond the end of one panel,
       * before the start of the next) within the cutoff of c gets the ghost
       * x_G = 2 c - x_i, v_G = 2 V_c - v_i, seen only by particles in the
       * same wedge (doc/theory/sph.md section 4, "Convex joints"). */
      bool point_images = false;
      /** A particle a sliver behind a panel's line (up to behind_ghost_depth
       * R_i, as far as it still sees the panel's ghosts) gets its mirror
       * ghost too, which its neighbours see and it does not
       * (`Ghost mirror = pair plane`): the ghost pairs of a particle that
       * spends an RK stage behind the wall then have their mirror pairs. */
      bool behind_ghosts = false;
      /** Double mirror images only at a corner of a chain (two panels that
       * meet, prev / next), not between two walls that do not (the floor
       * and the lip of a gate above it): their pairs have no mirror pairs. */
      bool joined_corners_only = false;
    };

    /** How far behind a wall's line (in R_i) a particle still sees its
     * ghosts, and with GhostOptions::behind_ghosts has one. */
    static constexpr Real behind_ghost_depth = 0.5;

    /**
     * Mirror the fluid particles [0, particles.n) across the panels
     * @p geometry.
     * A particle gets a ghost across every panel whose wet half-plane it is
     * in, at a distance 0 <= d < (R_i + cutoff_extra)/2, with its projection
     * on the panel (end points: first included, second excluded); of two
     * candidate panels less than 45 degrees apart only the closer one is
     * used (joints of a polyline). (Which particles see a ghost is the
     * caller's: sees_ghost().) For two candidate panels between 45 and
     * 120 degrees apart (a corner) it also gets the double mirror image
     * across both. Ghost order is deterministic.
     *
     * If @p pressure_sum is not null, it receives for every panel the exact
     * sum of P_i over the particles within R_i of the panel on its wet side
     * (projection on the panel) and @p pressure_count their number: eq. (1).
     * Both are this call's particles' share, to be reduced over the ranks
     * before use.
     *
     * @p scratch, if given, keeps the per-block ghost buffers from one call
     * to the next (no allocation once they have grown).
     */
    void
    build_ghosts(const std::vector<PanelGeometry> &geometry, const ParticleView &particles,
                 const GhostOptions &options, GhostSet &ghosts, std::vector<ExactSum> *pressure_sum,
                 std::vector<std::uint64_t> *pressure_count,
                 std::vector<GhostSet>      *scratch = nullptr) const;

    /**
     * Whether a fluid particle at @p x sees the single mirror ghosts across
     * panel @p p of @p geometry. Never if it is behind the panel's line by
     * more than @p behind (a particle on the other side of a body must not
     * see the fluid mirrored on this side). Never if its projection falls on
     * the chain beyond a corner of a body (a convex joint of 45 degrees or
     * more): beside the next face it sees that face's ghosts only. With
     * @p open_ends, moreover,
     * only if its projection falls on the chain of panels through p
     * (followed along prev and next, never back; not beyond a free end), and
     * then the line is that of the panel it projects on: a particle sees the
     * ghost of a neighbour across a straight chain exactly when the
     * neighbour sees its own ghost, so that the pairs come in mirror pairs (doc/theory/sph.md,
     * "Ghost pairs and the wall's energy").
     */
    static bool
    sees_ghost(const std::vector<PanelGeometry> &geometry, std::int32_t p, const Vec2 &x,
               Real behind, bool open_ends);

    /** Whether a ghost of panels (@p pa, @p pb) is the point image through
     * the convex joint of pa and its next panel pb (not a double mirror image
     * at a concave corner, which is never built at a convex joint). */
    static bool
    is_point_image(const std::vector<PanelGeometry> &geometry, const std::int32_t pa,
                   const std::int32_t pb)
    {
      return pb >= 0 && geometry[pa].next == pb &&
             cross(geometry[pa].tangent, geometry[pb].tangent) < 0.;
    }

    /** Whether @p x is in the wedge outside the joint of panel @p pa and its
     * next panel @p pb: beyond the end of pa (w >= 1) and before the start of
     * pb (w < 0), the ghosts' own convention for the end points. */
    static bool
    in_joint_wedge(const std::vector<PanelGeometry> &geometry, const std::int32_t pa,
                   const std::int32_t pb, const Vec2 &x)
    {
      const PanelGeometry &a = geometry[pa], &b = geometry[pb];
      return dot(x - a.a, a.tangent) >= a.length && dot(x - b.a, b.tangent) < 0.;
    }

    /**
     * The longest step over which no particle that approaches a panel can
     * end it more than its slack beyond the panel's line, at its speed of
     * approach: the minimum of @p factor (d_i + @p slack_per_radius R_i) /
     * v_n,i over the
     * particles i of @p particles on the wet side of a panel at
     * 0 <= d_i < R_i, with their projection on it, that move toward it at
     * v_n,i > 0 relative to the panel there. Infinity if none does. The same
     * for any number of threads (a minimum).
     */
    static Real
    approach_time_step(const std::vector<PanelGeometry> &geometry, const ParticleView &particles,
                       Real slack_per_radius, Real factor);

    /** What bounce_slivers() did to this call's particles (exact sums, to
     * be reduced over the ranks before use). */
    struct BounceResult
    {
      std::uint64_t         n_bounced = 0; ///< particles put back
      ExactSum              dE_K;          ///< change of sum 1/2 m v^2 [J/m]
      ExactSum              dE_P;          ///< change of -sum m g . x [J/m]
      std::vector<ExactSum> panel_energy;  ///< dE_K + dE_P per panel [J/m]
      /** Some particle crossed a panel by more than its slack: the caller
       * runs check_crossing() (which throws) only then. */
      bool deeper_crossing = false;
    };

    /**
     * A particle of the mirror-ghost method that sits on a wall feels no
     * normal force from its own ghost (the kernel gradient vanishes at
     * r = 0), so it can end a step a sliver beyond the wall. A particle that
     * crossed a panel during the step (as check_crossing() sees it) and ends
     * less than @p slack[i] beyond its line is put back: its position is
     * mirrored across the panel line and its velocity relative to the panel
     * reflected (an elastic bounce). Returns the count and the energy
     * changes, which the caller books as boundary work. Deterministic (the
     * bounces are applied in particle order).
     */
    BounceResult
    bounce_slivers(const std::vector<PanelGeometry> &before,
                   const std::vector<PanelGeometry> &after, const std::vector<Vec2> &x_before,
                   std::vector<Vec2> &x_after, std::vector<Vec2> &v, const std::vector<Real> &mass,
                   const std::vector<Real> &slack, const Vec2 &gravity, std::size_t n) const;

    /**
     * Throw RuntimeError if a particle went from the wet side of a panel
     * (geometry @p before, position @p x_before) to its dry side (geometry
     * @p after, position @p x_after) through the panel. @p id names
     * particles in the message, @p time is the time of @p after.
     */
    void
    check_crossing(const std::vector<PanelGeometry> &before,
                   const std::vector<PanelGeometry> &after, const std::vector<Vec2> &x_before,
                   const std::vector<Vec2> &x_after, const std::vector<std::uint32_t> &id,
                   std::size_t n, Real time) const;

  private:
    std::vector<PanelKinematics> kinematics;
    std::vector<std::uint32_t>   panel_group;
    std::vector<std::size_t>     group_begin;
    std::vector<std::size_t>     group_end;
  };
} // namespace fsi::sph

#endif
