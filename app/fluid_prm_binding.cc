// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file fluid_prm_binding.cc
 * @brief Declaration and parsing of the "Fluid" section.
 */
#include "app/fluid_prm_binding.h"

#include "app/run_parameters.h"
#include "fluid/errors.h"
#include "structure/parameters.h"

#include <deal.II/base/patterns.h>

#include <sstream>

namespace fsi::app
{
  using dealii::ParameterHandler;
  namespace Patterns = dealii::Patterns;
  using structure::split_list;

  namespace
  {
    std::string
    to_string(const double x)
    {
      return Patterns::Tools::Convert<double>::to_string(x);
    }



    std::vector<double>
    numbers(const std::string &s, const std::string &entry, const unsigned int n)
    {
      const auto items = split_list(s, ',');
      if (items.size() != n)
        throw fsi::InputError(entry, "expected " + std::to_string(n) +
                                             " comma-separated numbers, got '" + s + "'");
      std::vector<double> out;
      for (const auto &i : items)
        try
          {
            std::size_t used = 0;
            out.push_back(std::stod(i, &used));
            if (used != i.size())
              throw std::invalid_argument(i);
          }
        catch (const std::exception &)
          {
            throw fsi::InputError(entry, "'" + i + "' is not a number");
          }
      return out;
    }



    sph::Rectangle
    rectangle(const std::string &s, const std::string &entry)
    {
      const auto v = numbers(s, entry, 4);
      return {{v[0], v[1]}, {v[2], v[3]}};
    }
  } // namespace



  void
  declare_fluid_parameters(ParameterHandler &prm)
  {
    const sph::Parameters d;   // the defaults live in fluid/parameters.h
    prm.declare_entry("Scheme", d.scheme, Patterns::Selection("Riemann|delta-SPH"),
                      "Riemann: Riemann-SPH in Leduc's mass-conserving form (paper eqs. 30-34); "
                      "delta-SPH: eqs. 11-14.");
    prm.declare_entry("Reconstruction", d.reconstruction,
                      Patterns::Selection("first order|MUSCL"),
                      "Riemann-SPH states at the interface: first order or MUSCL.");
    prm.declare_entry("Limiter", d.limiter, Patterns::Selection("minmod|van Leer"),
                      "Slope limiter of the MUSCL reconstruction.");
    prm.declare_entry("Reference density", to_string(d.reference_density), Patterns::Double(0.),
                      "rho_0 of the Tait equation of state (8) [kg/m^3].");
    prm.declare_entry("Speed of sound", to_string(d.speed_of_sound), Patterns::Double(),
                      "C_0 of eq. (8) [m/s].");
    prm.declare_entry("Gravity", to_string(d.gravity.x) + ", " + to_string(d.gravity.y),
                      Patterns::List(Patterns::Double(), 2, 2), "Body acceleration [m/s^2].");
    prm.declare_entry("Potential energy datum",
                      to_string(d.potential_datum.x) + ", " + to_string(d.potential_datum.y),
                      Patterns::List(Patterns::Double(), 2, 2),
                      "The point (x, y) of zero potential energy: E_P = -sum m g . (x - datum) "
                      "[m]. Sets the level of E_P and E_TOT (and so E_interface / E_TOT), "
                      "nothing else: e.g. the tank floor, for a positive E_TOT.");
    prm.declare_entry("Particle spacing", to_string(d.particle_spacing), Patterns::Double(),
                      "Reference particle spacing Delta x of the case, outside every resolution "
                      "zone [m].");
    prm.declare_entry("Kernel radius ratio", to_string(d.kernel_radius_ratio), Patterns::Double(),
                      "R / Delta x of the Wendland C2 kernel, at least 2 (paper: 3 in Table 1, 4 "
                      "in Table 2).");
    prm.declare_entry("CFL number", to_string(d.cfl), Patterns::Double(),
                      "dt = CFL min R_i / C_0, eq. (9); in (0, 1].");
    prm.declare_entry("Body force CFL number", to_string(d.body_force_cfl), Patterns::Double(),
                      "dt <= this * sqrt(min R_i / |g|); in (0, 1].");
    prm.declare_entry("Fixed time step", to_string(d.fixed_time_step), Patterns::Double(),
                      "If > 0, the fluid (and the coupled run) uses this step [s].");
    prm.declare_entry("Artificial viscosity alpha", to_string(d.alpha_delta), Patterns::Double(),
                      "alpha_delta of eq. (14) (delta-SPH).");
    prm.declare_entry("Density diffusion delta", to_string(d.delta_delta), Patterns::Double(),
                      "delta_delta of eq. (14) (delta-SPH).");
    prm.declare_entry("Wall viscosity alpha", to_string(d.wall_alpha), Patterns::Double(),
                      "alpha for fluid-ghost pairs (delta-SPH); negative: the same as "
                      "'Artificial viscosity alpha' (the paper).");
    prm.declare_entry("Wall bounce tolerance", to_string(d.wall_bounce_tolerance),
                      Patterns::Double(),
                      "A particle that ends a step less than this fraction of its spacing "
                      "beyond a wall it crossed is mirrored back with its normal velocity "
                      "reflected, the energy booked as boundary work (a particle on a wall "
                      "feels no force from its own ghost); 0: any crossing stops the run.");
    prm.declare_entry("Free wall ends", d.free_wall_ends, Patterns::Selection("closed|open"),
                      "Who sees the ghosts near the free end of a wall (an end that no "
                      "other panel continues): closed: every particle in range, also beyond "
                      "the end (a kernel-wide wall around it; those pairs exchange energy no "
                      "wall load carries); open: only the particles over the wall (every "
                      "pair has its mirror pair; the fluid beyond the end feels nothing of "
                      "the wall).");
    prm.declare_entry("Reorder interval", std::to_string(d.reorder_interval), Patterns::Integer(),
                      "Particles are cell-sorted every this many steps.");
    prm.declare_entry("Walls", "", Patterns::Anything(),
                      "Rigid walls: polylines 'x0, y0; x1, y1; ...' separated by '|', the fluid "
                      "on the left of each segment (a tank counter-clockwise) [m].");
    prm.declare_entry("Wall velocities", "", Patterns::Anything(),
                      "Velocities of the walls, 'vx, vy' per wall separated by '|' in the "
                      "order of 'Walls' (each wall translates rigidly); empty: all at rest "
                      "[m/s]. A fluid-only run with a moving wall reports the fluid's force on "
                      "the moving walls (history Fx, Fy) and their largest panel pressure.");
    prm.declare_entry("Moving wall panel length", to_string(d.moving_wall_panel_length),
                      Patterns::Double(),
                      "The segments of a moving wall are split into equal panels no longer "
                      "than this (0: one panel per segment) [m].");
    prm.declare_entry("Fluid blocks", "", Patterns::Anything(),
                      "Initial fluid at rest in hydrostatic equilibrium: rectangles 'x0, y0, x1, "
                      "y1' separated by ';' [m].");
    prm.declare_entry("Resolution zones", "", Patterns::Anything(),
                      "Rectangles with their own spacing: 'x0, y0, x1, y1: dx' separated by ';' "
                      "[m].");
    prm.declare_entry("Probes", "", Patterns::Anything(),
                      "Pressure probes (history columns NAME_p): 'NAME: x, y' separated by ';' "
                      "[m]; 'NAME: x, y, vx, vy' moves with the velocity (vx, vy) [m/s] from "
                      "(x, y) at t = 0 (a probe on a moving wall).");
  }



  sph::Parameters
  parse_fluid_parameters(ParameterHandler &prm)
  {
    sph::Parameters p;
    p.scheme            = prm.get("Scheme");
    p.reconstruction    = prm.get("Reconstruction");
    p.limiter           = prm.get("Limiter");
    p.reference_density = prm.get_double("Reference density");
    p.speed_of_sound    = prm.get_double("Speed of sound");
    const std::string g = prm.get("Gravity");
    const std::string datum = prm.get("Potential energy datum");
    p.particle_spacing    = prm.get_double("Particle spacing");
    p.kernel_radius_ratio = prm.get_double("Kernel radius ratio");
    p.cfl                 = prm.get_double("CFL number");
    p.body_force_cfl      = prm.get_double("Body force CFL number");
    p.fixed_time_step     = prm.get_double("Fixed time step");
    p.alpha_delta         = prm.get_double("Artificial viscosity alpha");
    p.delta_delta         = prm.get_double("Density diffusion delta");
    p.wall_alpha          = prm.get_double("Wall viscosity alpha");
    p.wall_bounce_tolerance = prm.get_double("Wall bounce tolerance");
    p.free_wall_ends        = prm.get("Free wall ends");
    const long reorder    = prm.get_integer("Reorder interval");
    p.moving_wall_panel_length = prm.get_double("Moving wall panel length");
    const std::string wall_velocities = prm.get("Wall velocities");
    const std::string walls = prm.get("Walls"), blocks = prm.get("Fluid blocks"),
                      zones = prm.get("Resolution zones"), probes = prm.get("Probes");

    const auto gv = numbers(g, "Gravity", 2);
    p.gravity     = {gv[0], gv[1]};
    const auto dv     = numbers(datum, "Potential energy datum", 2);
    p.potential_datum = {dv[0], dv[1]};
    if (reorder < 1)
      throw fsi::InputError("Reorder interval", "must be at least 1");
    p.reorder_interval = static_cast<unsigned int>(reorder);
    for (const auto &line : split_list(walls, '|'))
      {
        sph::WallPolyline w;
        for (const auto &pt : split_list(line, ';'))
          {
            const auto v = numbers(pt, "Walls", 2);
            w.points.push_back({v[0], v[1]});
          }
        p.walls.push_back(w);
      }
    const auto velocities = split_list(wall_velocities, '|');
    if (!velocities.empty() && velocities.size() != p.walls.size())
      throw fsi::InputError("Wall velocities",
                       "expected one velocity per wall (" + std::to_string(p.walls.size())
                         + "), got " + std::to_string(velocities.size()));
    for (std::size_t w = 0; w < velocities.size(); ++w)
      {
        const auto v        = numbers(velocities[w], "Wall velocities", 2);
        p.walls[w].velocity = {v[0], v[1]};
      }
    for (const auto &b : split_list(blocks, ';'))
      p.fluid_blocks.push_back({rectangle(b, "Fluid blocks"), {0., 0.}});
    for (const auto &z : split_list(zones, ';'))
      {
        const auto colon = z.find(':');
        if (colon == std::string::npos)
          throw fsi::InputError("Resolution zones", "expected 'x0, y0, x1, y1: dx', got '" + z + "'");
        sph::ResolutionZone zone;
        zone.region  = rectangle(z.substr(0, colon), "Resolution zones");
        zone.spacing = numbers(z.substr(colon + 1), "Resolution zones", 1)[0];
        p.resolution_zones.push_back(zone);
      }
    for (const auto &pr : split_list(probes, ';'))
      {
        const auto colon = pr.find(':');
        if (colon == std::string::npos)
          throw fsi::InputError("Probes", "expected 'NAME: x, y', got '" + pr + "'");
        const std::string values = pr.substr(colon + 1);
        const auto        v = numbers(values, "Probes", split_list(values, ',').size() == 4 ? 4 : 2);
        sph::Probe probe;
        probe.name     = structure::trim(pr.substr(0, colon));
        probe.position = {v[0], v[1]};
        if (v.size() == 4)
          probe.velocity = {v[2], v[3]};
        p.probes.push_back(probe);
      }
    try
      {
        p.validate();
      }
    catch (const sph::InputError &e)
      {
        throw translate_fluid_error(e);
      }
    return p;
  }



  fsi::InputError
  translate_fluid_error(const sph::InputError &e)
  {
    return fsi::InputError(e.entry(), e.message());
  }
} // namespace fsi::app
