// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file parameters.cc
 * @brief Validation of sph::Parameters.
 */
#include "fluid/parameters.h"

#include "fluid/errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace fsi::sph
{
  namespace
  {
    std::string
    str(const Real x)
    {
      std::ostringstream s;
      s.precision(6);
      s << x;
      return s.str();
    }

    std::string
    str(const Vec2 &v)
    {
      return "(" + str(v.x) + ", " + str(v.y) + ")";
    }

    std::string
    str(const Rectangle &r)
    {
      return "[" + str(r.lower.x) + ", " + str(r.upper.x) + "] x [" + str(r.lower.y) + ", " +
             str(r.upper.y) + "]";
    }

    bool
    finite(const Vec2 &v)
    {
      return std::isfinite(v.x) && std::isfinite(v.y);
    }

    void
    require_positive(const Real x, const char *entry, const char *what)
    {
      if (!(std::isfinite(x) && x > 0.))
        throw InputError(entry, std::string(what) + " must be a finite number > 0, " + "but is " +
                                  str(x) + ".");
    }

    void
    require_in_unit_interval(const Real x, const char *entry)
    {
      if (!(std::isfinite(x) && x > 0. && x <= 1.))
        throw InputError(entry, "must lie in (0, 1], but is " + str(x) +
                                  "; the paper uses 0.375 for the CFL number.");
    }

    void
    check_rectangle(const Rectangle &r, const char *entry, const std::string &which)
    {
      if (!finite(r.lower) || !finite(r.upper) || !(r.lower.x < r.upper.x) ||
          !(r.lower.y < r.upper.y))
        throw InputError(entry, which + " " + str(r) +
                                  " is empty: give the lower corner first, then "
                                  "the upper corner, with lower < upper in x and y.");
    }

    /** Whether the segment [a, b] meets the open rectangle r (Liang-Barsky
     * clipping against the rectangle shrunk by a relative tolerance). */
    bool
    segment_meets_interior(const Vec2 &a, const Vec2 &b, const Rectangle &r)
    {
      const Real eps  = 1e-9 * std::max(r.upper.x - r.lower.x, r.upper.y - r.lower.y);
      const Real xmin = r.lower.x + eps, xmax = r.upper.x - eps;
      const Real ymin = r.lower.y + eps, ymax = r.upper.y - eps;
      const Vec2 d  = b - a;
      Real       t0 = 0., t1 = 1.;
      const Real p[4] = {-d.x, d.x, -d.y, d.y};
      const Real q[4] = {a.x - xmin, xmax - a.x, a.y - ymin, ymax - a.y};
      for (int k = 0; k < 4; ++k)
        {
          if (p[k] == 0.)
            {
              if (q[k] <= 0.)
                return false;
              continue;
            }
          const Real t = q[k] / p[k];
          if (p[k] < 0.)
            t0 = std::max(t0, t);
          else
            t1 = std::min(t1, t);
          if (t0 >= t1)
            return false;
        }
      return true;
    }

    bool
    contains(const Rectangle &outer, const Rectangle &inner)
    {
      return outer.lower.x <= inner.lower.x && outer.lower.y <= inner.lower.y &&
             inner.upper.x <= outer.upper.x && inner.upper.y <= outer.upper.y;
    }

    bool
    interiors_intersect(const Rectangle &a, const Rectangle &b)
    {
      return a.lower.x < b.upper.x && b.lower.x < a.upper.x && a.lower.y < b.upper.y &&
             b.lower.y < a.upper.y;
    }
  } // namespace



  Scheme
  Parameters::scheme_type() const
  {
    return scheme == "delta-SPH" ? Scheme::delta_sph : Scheme::riemann;
  }



  Reconstruction
  Parameters::reconstruction_type() const
  {
    return reconstruction == "first order" ? Reconstruction::first_order : Reconstruction::muscl;
  }



  Limiter
  Parameters::limiter_type() const
  {
    return limiter == "van Leer" ? Limiter::van_leer : Limiter::minmod;
  }



  namespace
  {
    /** The signed distance of @p p to the closest segment of @p walls
     * (positive on the wet side: walls keep the fluid on their left). */
    Real
    side_of_walls(const std::vector<WallPolyline> &walls, const Vec2 &p)
    {
      // The closest wall segment decides on which side p lies.
      Real best = std::numeric_limits<Real>::max(), side = 0.;
      for (const auto &wall : walls)
        for (std::size_t k = 0; k + 1 < wall.points.size(); ++k)
          {
            const Vec2 a = wall.points[k], b = wall.points[k + 1];
            const Vec2 t = b - a;
            const Real s = std::clamp(dot(p - a, t) / norm_square(t), 0., 1.);
            const Real d = norm(p - (a + s * t));
            // Prefer segments whose interior is closest; at a shared
            // end point the larger |signed distance| decides.
            const Real signed_d = dot(p - a, left_normal(t)) / norm(t);
            if (d < best - 1e-12 * (1. + d) ||
                (std::abs(d - best) <= 1e-12 * (1. + d) && std::abs(signed_d) > std::abs(side)))
              {
                best = d;
                side = signed_d;
              }
          }
      return side;
    }



    /** The scheme's choices and the scalar entries. */
    void
    validate_choices_and_numbers(const Parameters &prm)
    {
      if (prm.scheme != "Riemann" && prm.scheme != "delta-SPH")
        throw InputError("Scheme",
                         "unknown scheme '" + prm.scheme + "'; choose 'Riemann' or 'delta-SPH'.");
      if (prm.reconstruction != "first order" && prm.reconstruction != "MUSCL")
        throw InputError("Reconstruction", "unknown reconstruction '" + prm.reconstruction +
                                             "'; choose 'first order' or 'MUSCL'.");
      if (prm.limiter != "minmod" && prm.limiter != "van Leer")
        throw InputError("Limiter",
                         "unknown limiter '" + prm.limiter + "'; choose 'minmod' or 'van Leer'.");

      require_positive(prm.reference_density, "Reference density", "the density rho_0");
      require_positive(prm.speed_of_sound, "Speed of sound", "the speed of sound C_0");
      if (!finite(prm.gravity))
        throw InputError("Gravity", "must be a finite vector, but is " + str(prm.gravity) + ".");
      if (!finite(prm.potential_datum))
        throw InputError("Potential energy datum",
                         "must be a finite point, but is " + str(prm.potential_datum) + ".");
      require_positive(prm.particle_spacing, "Particle spacing", "the particle spacing");
      if (!(std::isfinite(prm.kernel_radius_ratio) && prm.kernel_radius_ratio >= 2. &&
            prm.kernel_radius_ratio <= 8.))
        throw InputError("Kernel radius ratio", "R / Delta x must lie in [2, 8], but is " +
                                                  str(prm.kernel_radius_ratio) +
                                                  "; below 2 the Wendland kernel has too few "
                                                  "neighbours (the paper uses 3 and 4).");
      require_in_unit_interval(prm.cfl, "CFL number");
      require_in_unit_interval(prm.body_force_cfl, "Body force CFL number");
      if (!(std::isfinite(prm.fixed_time_step) && prm.fixed_time_step >= 0.))
        throw InputError("Fixed time step", "must be >= 0 (0 selects eq. (9)), but is " +
                                              str(prm.fixed_time_step) + ".");
      if (!(std::isfinite(prm.alpha_delta) && prm.alpha_delta >= 0.))
        throw InputError("Artificial viscosity alpha",
                         "must be >= 0, but is " + str(prm.alpha_delta) + ".");
      if (prm.free_wall_ends != "closed" && prm.free_wall_ends != "open")
        throw InputError("Free wall ends",
                         "unknown choice '" + prm.free_wall_ends + "' (closed or open)");
      if (prm.ghost_mirror != "own panel" && prm.ghost_mirror != "pair plane")
        throw InputError("Ghost mirror",
                         "unknown choice '" + prm.ghost_mirror + "' (own panel or pair plane)");
      if (!(prm.wall_bounce_tolerance >= 0. && prm.wall_bounce_tolerance <= 0.5))
        throw InputError("Wall bounce tolerance",
                         "must be in [0, 0.5] (a fraction of the particle spacing)");
      if (!(prm.wall_approach_factor >= 0. && prm.wall_approach_factor <= 1.))
        throw InputError("Wall approach factor",
                         "must be in [0, 1] (0: no bound on the step from wall approach)");
      if (!std::isfinite(prm.wall_alpha))
        throw InputError("Wall viscosity alpha",
                         "must be finite (negative: use 'Artificial viscosity alpha').");
      if (!(std::isfinite(prm.delta_delta) && prm.delta_delta >= 0.))
        throw InputError("Density diffusion delta",
                         "must be >= 0, but is " + str(prm.delta_delta) + ".");
      if (prm.reorder_interval < 1)
        throw InputError("Reorder interval", "must be at least 1.");
    }



    /** Walls: polylines with at least one segment of non-zero length. */
    void
    validate_walls(const Parameters &prm)
    {
      // Walls: polylines with at least one segment of non-zero length.
      for (std::size_t w = 0; w < prm.walls.size(); ++w)
        {
          const auto &pts = prm.walls[w].points;
          if (pts.size() < 2)
            throw InputError("Walls",
                             "wall " + std::to_string(w + 1) + " has fewer than two points.");
          for (std::size_t k = 0; k < pts.size(); ++k)
            {
              if (!finite(pts[k]))
                throw InputError("Walls", "wall " + std::to_string(w + 1) +
                                            " has a point that is not finite.");
              if (k > 0 && norm(pts[k] - pts[k - 1]) <= 0.)
                throw InputError("Walls", "wall " + std::to_string(w + 1) + " repeats the point " +
                                            str(pts[k]) + " (a segment of zero length).");
            }
          if (!finite(prm.walls[w].velocity))
            throw InputError("Wall velocities",
                             "wall " + std::to_string(w + 1) + " has no finite velocity.");
        }
      if (!(std::isfinite(prm.moving_wall_panel_length) && prm.moving_wall_panel_length >= 0.))
        throw InputError("Moving wall panel length",
                         "must be >= 0, but is " + str(prm.moving_wall_panel_length) + ".");
    }



    /** Resolution zones: positive spacings, nested or disjoint, graded. */
    void
    validate_zones(const Parameters &prm)
    {
      // Resolution zones: positive spacings, nested or disjoint, graded.
      for (std::size_t z = 0; z < prm.resolution_zones.size(); ++z)
        {
          const auto       &zone  = prm.resolution_zones[z];
          const std::string which = "zone " + std::to_string(z + 1);
          check_rectangle(zone.region, "Resolution zones", which);
          if (!(std::isfinite(zone.spacing) && zone.spacing > 0.))
            throw InputError("Resolution zones",
                             which + " has spacing " + str(zone.spacing) + "; it must be > 0.");
        }
      for (std::size_t a = 0; a < prm.resolution_zones.size(); ++a)
        {
          const auto &za = prm.resolution_zones[a];
          // The parent is the smallest zone that contains za, else the case.
          Real parent_spacing = prm.particle_spacing;
          Real parent_area    = std::numeric_limits<Real>::max();
          for (std::size_t b = 0; b < prm.resolution_zones.size(); ++b)
            {
              if (a == b)
                continue;
              const auto &zb = prm.resolution_zones[b];
              if (!interiors_intersect(za.region, zb.region))
                continue;
              const bool a_in_b = contains(zb.region, za.region);
              const bool b_in_a = contains(za.region, zb.region);
              if (a_in_b && b_in_a)
                throw InputError("Resolution zones",
                                 "zones " + std::to_string(std::min(a, b) + 1) + " and " +
                                   std::to_string(std::max(a, b) + 1) + " are the same rectangle.");
              if (!a_in_b && !b_in_a)
                throw InputError("Resolution zones",
                                 "zones " + std::to_string(std::min(a, b) + 1) + " " +
                                   str(prm.resolution_zones[std::min(a, b)].region) + " and " +
                                   std::to_string(std::max(a, b) + 1) + " " +
                                   str(prm.resolution_zones[std::max(a, b)].region) +
                                   " overlap; zones must be disjoint or nested.");
              const Real area =
                (zb.region.upper.x - zb.region.lower.x) * (zb.region.upper.y - zb.region.lower.y);
              if (a_in_b && area < parent_area)
                {
                  parent_area    = area;
                  parent_spacing = zb.spacing;
                }
            }
          const Real ratio = std::max(parent_spacing / za.spacing, za.spacing / parent_spacing);
          if (ratio > 2. + 1e-12)
            throw InputError("Resolution zones", "zone " + std::to_string(a + 1) + " has spacing " +
                                                   str(za.spacing) + " inside a spacing of " +
                                                   str(parent_spacing) +
                                                   ": the ratio must not exceed 2; nest "
                                                   "intermediate zones to grade the spacing.");
        }
    }



    /** Fluid blocks: non-empty, inside the walls, not cut by a wall. */
    void
    validate_blocks(const Parameters &prm)
    {
      // Fluid blocks: non-empty, inside the prm.walls, not cut by a wall.
      if (prm.fluid_blocks.empty())
        throw InputError("Fluid blocks", "at least one fluid block is needed.");
      for (std::size_t f = 0; f < prm.fluid_blocks.size(); ++f)
        {
          const Rectangle  &r     = prm.fluid_blocks[f].region;
          const std::string which = "block " + std::to_string(f + 1);
          check_rectangle(r, "Fluid blocks", which);
          if (prm.walls.empty())
            continue;
          for (std::size_t w = 0; w < prm.walls.size(); ++w)
            for (std::size_t k = 0; k + 1 < prm.walls[w].points.size(); ++k)
              if (segment_meets_interior(prm.walls[w].points[k], prm.walls[w].points[k + 1], r))
                throw InputError("Fluid blocks", which + " " + str(r) + " is cut by segment " +
                                                   std::to_string(k + 1) + " of wall " +
                                                   std::to_string(w + 1) + ".");
          // Sample points: the centre and the four corners moved inwards.
          const Vec2 c          = 0.5 * (r.lower + r.upper);
          const Vec2 h          = 0.5 * (r.upper - r.lower);
          const Vec2 samples[5] = {c, c + Vec2(-0.99 * h.x, -0.99 * h.y),
                                   c + Vec2(0.99 * h.x, -0.99 * h.y),
                                   c + Vec2(0.99 * h.x, 0.99 * h.y),
                                   c + Vec2(-0.99 * h.x, 0.99 * h.y)};
          for (const Vec2 &p : samples)
            {
              const Real side = side_of_walls(prm.walls, p);
              if (side < 0.)
                throw InputError("Fluid blocks", which + " " + str(r) +
                                                   " lies outside the walls: the point " + str(p) +
                                                   " is on the dry side of the closest wall "
                                                   "(walls keep the fluid on their left).");
            }
        }
    }



    /** The bounding box of a wall's points (at t = 0) [m]. */
    Rectangle
    bounding_box(const WallPolyline &wall)
    {
      Rectangle box{wall.points.front(), wall.points.front()};
      for (const Vec2 &q : wall.points)
        {
          box.lower = {std::min(box.lower.x, q.x), std::min(box.lower.y, q.y)};
          box.upper = {std::max(box.upper.x, q.x), std::max(box.upper.y, q.y)};
        }
      return box;
    }



    /** Probes: unique names usable as column names, inside the walls' extent. */
    void
    validate_probes(const Parameters &prm)
    {
      // Probes: unique names usable as column names.
      std::set<std::string> names;
      for (const auto &probe : prm.probes)
        {
          if (probe.name.empty() || probe.name.find_first_of(" ,\t\"") != std::string::npos)
            throw InputError("Probes", "probe name '" + probe.name +
                                         "' must be non-empty without spaces or commas.");
          if (!names.insert(probe.name).second)
            throw InputError("Probes", "probe name '" + probe.name + "' is used twice.");
          if (!finite(probe.position) || !finite(probe.velocity))
            throw InputError("Probes",
                             "probe '" + probe.name + "' has no finite position or velocity.");
        }
      // A probe outside the bounding box of every wall (at t = 0) reads no
      // fluid the walls hold: a misplaced point (a sign, a unit). An open
      // tank's probes may sit above the water, inside the walls' extent.
      // The walls are valid here (validate_walls ran before).
      if (prm.walls.empty())
        return;
      std::vector<Rectangle> boxes;
      for (const auto &wall : prm.walls)
        boxes.push_back(bounding_box(wall));
      for (const auto &probe : prm.probes)
        {
          bool inside = false;
          for (const Rectangle &b : boxes)
            {
              // A wall along an axis has a flat box: a probe on it is inside.
              const Real eps = 1e-9 * std::max(b.upper.x - b.lower.x, b.upper.y - b.lower.y);
              inside =
                inside ||
                (b.lower.x - eps <= probe.position.x && probe.position.x <= b.upper.x + eps &&
                 b.lower.y - eps <= probe.position.y && probe.position.y <= b.upper.y + eps);
            }
          if (!inside)
            {
              std::string extent;
              for (std::size_t w = 0; w < boxes.size(); ++w)
                extent +=
                  (w > 0 ? ", wall " : "wall ") + std::to_string(w + 1) + " " + str(boxes[w]);
              throw InputError("Probes", "probe '" + probe.name + "' at " + str(probe.position) +
                                           " lies outside the bounding box of every wall (" +
                                           extent +
                                           "): a probe must lie within the walls' "
                                           "extent (above the water is fine).");
            }
        }
    }



    /** A fixed time step beyond the acoustic limit (CFL = 1 in eq. (9)). */
    void
    validate_time_step(const Parameters &prm)
    {
      // A fixed time step beyond the acoustic limit (CFL = 1 in eq. (9)).
      if (prm.fixed_time_step > 0.)
        {
          Real dx_min = prm.particle_spacing;
          for (const auto &zone : prm.resolution_zones)
            dx_min = std::min(dx_min, zone.spacing);
          const Real limit = prm.kernel_radius_ratio * dx_min / prm.speed_of_sound;
          if (prm.fixed_time_step > limit)
            throw InputError("Fixed time step", str(prm.fixed_time_step) +
                                                  " s exceeds min R / C_0 = " + str(limit) +
                                                  " s (eq. (9) with CFL = 1).");
        }
    }
  } // namespace



  void
  Parameters::validate() const
  {
    validate_choices_and_numbers(*this);
    validate_walls(*this);
    validate_zones(*this);
    validate_blocks(*this);
    validate_probes(*this);
    validate_time_step(*this);
  }
} // namespace fsi::sph
