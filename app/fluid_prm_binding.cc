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
#include <deal.II/base/point.h>

#include <array>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

namespace fsi::app
{
  using dealii::ParameterHandler;
  namespace Patterns = dealii::Patterns;

  namespace
  {
    namespace Tools = Patterns::Tools;

    // The list entries' types. Patterns::Tools::Convert gives each its
    // grammar from its rank: ',' inside a point, ';' between the items of
    // a list of points, '|' between lists of them; ':' between a name (or a
    // rectangle) and its value.
    using Point      = dealii::Point<2>;
    using Box        = std::array<double, 4>; // x0, y0, x1, y1
    using Walls      = std::vector<std::vector<Point>>;
    using Blocks     = std::vector<Box>;
    using Zones      = std::vector<std::pair<Box, double>>;
    using Probes     = std::vector<std::pair<std::string, std::vector<double>>>;
    using Velocities = std::vector<Point>;

    /** A number or the one word 'acoustic' (`Wall viscosity alpha`): the
     * parameter handler then refuses anything else with the file, the line
     * and the entry, as for every other entry. */
    class NumberOrAcoustic : public Patterns::PatternBase
    {
    public:
      bool
      match(const std::string &value) const override
      {
        return value == "acoustic" || Patterns::Double().match(value);
      }

      std::string
      description(const OutputStyle style = Machine) const override
      {
        return style == Machine ? "[Double or acoustic]"
                                : "A floating point number, or the word 'acoustic'";
      }

      std::unique_ptr<Patterns::PatternBase>
      clone() const override
      {
        return std::make_unique<NumberOrAcoustic>();
      }
    };



    /** 'vx, vy | vx, vy | ...': one per wall, separated as the walls are. */
    std::unique_ptr<Patterns::PatternBase>
    velocities_pattern()
    {
      return std::make_unique<Patterns::List>(*Tools::Convert<Point>::to_pattern(), 0,
                                              Patterns::List::max_int_value, "|");
    }



    std::string
    to_string(const double x)
    {
      return Tools::Convert<double>::to_string(x);
    }



    sph::Vec2
    vec2(const Point &p)
    {
      return {p[0], p[1]};
    }



    sph::Rectangle
    rectangle(const Box &b)
    {
      return {{b[0], b[1]}, {b[2], b[3]}};
    }
  } // namespace



  namespace
  {
    /** The scheme, the equation of state, the resolution, the time step and
     * the fluid's viscosity and diffusion. */
    void
    declare_scheme_entries(ParameterHandler &prm, const sph::Parameters &d)
    {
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
                        *Tools::Convert<Point>::to_pattern(), "Body acceleration [m/s^2].");
      prm.declare_entry("Potential energy datum",
                        to_string(d.potential_datum.x) + ", " + to_string(d.potential_datum.y),
                        *Tools::Convert<Point>::to_pattern(),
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
    }

    /** What the fluid does at rigid walls. */
    void
    declare_wall_entries(ParameterHandler &prm, const sph::Parameters &d)
    {
      prm.declare_entry("Wall viscosity alpha", to_string(d.wall_alpha), NumberOrAcoustic(),
                        "alpha for fluid-ghost pairs (delta-SPH); negative: the same as "
                        "'Artificial viscosity alpha' (the paper); acoustic: 2 / (R/dx), so "
                        "that a particle at dx/2 from a wall meets the acoustic impedance "
                        "rho_0 C_0 of the Riemann solver's ghost pair (doc/theory/sph.md, "
                        "\"The wall's acoustic impedance\").");
      prm.declare_entry("Wall bounce tolerance", to_string(d.wall_bounce_tolerance),
                        Patterns::Double(),
                        "A particle that ends a step less than this fraction of its spacing "
                        "beyond a wall it crossed is mirrored back with its normal velocity "
                        "reflected, the energy booked as boundary work (a particle on a wall "
                        "feels no force from its own ghost); 0: any crossing stops the run.");
      prm.declare_entry("Wall approach factor", to_string(d.wall_approach_factor),
                        Patterns::Double(),
                        "With a wall bounce tolerance, dt <= this * (d + tolerance dx) / v_n "
                        "over the particles within R of a wall panel that approach it at v_n "
                        "(d their distance): a particle then ends a step at most a sliver "
                        "beyond the wall, where the bounce puts it back; in [0, 1], 0: no "
                        "such bound.");
      prm.declare_entry("Free wall ends", d.free_wall_ends, Patterns::Selection("closed|open"),
                        "Who sees the ghosts near the free end of a wall (an end that no "
                        "other panel continues): closed: every particle in range, also beyond "
                        "the end (a kernel-wide wall around it; those pairs exchange energy no "
                        "wall load carries); open: only the particles over the wall, and in "
                        "the wedge outside a body's corner the point images through the "
                        "corner (every pair has its mirror pair; the fluid beyond the end "
                        "feels nothing of the wall; doc/theory/sph.md section 4).");
      prm.declare_entry("Ghost mirror", d.ghost_mirror, Patterns::Selection("own panel|pair plane"),
                        "own panel: a particle's ghost is its mirror image across its closest "
                        "panel (eqs. (16)-(17)); pair plane: a pair of a particle and the ghost "
                        "of a neighbour mirrored across another panel of the same smooth chain "
                        "(or across a panel whose velocity varies) is mirrored across a plane "
                        "and wall velocity it shares with its mirror pair, its load half on "
                        "each panel: the joints of a curved or bending wall then exchange no "
                        "energy that no wall load carries (doc/theory/sph.md section 4).");
    }

    /** The particles' order and distribution, the walls, the fluid, the
     * resolution zones and the probes. */
    void
    declare_geometry_entries(ParameterHandler &prm, const sph::Parameters &d)
    {
      prm.declare_entry("Reorder interval", std::to_string(d.reorder_interval), Patterns::Integer(),
                        "Particles are cell-sorted every this many steps.");
      prm.declare_entry("Imbalance tolerance", to_string(d.imbalance_tolerance),
                        Patterns::Double(0.),
                        "On several MPI ranks: at a reorder, the ranks' boxes are bisected again "
                        "(weighted by each particle's candidate pairs) when the largest rank's "
                        "weight exceeds the mean by more than this fraction; else they are kept "
                        "and only the particles that left their box move. The results do not "
                        "depend on it.");
      prm.declare_entry("Walls", "", *Tools::Convert<Walls>::to_pattern(),
                        "Rigid walls: polylines 'x0, y0; x1, y1; ...' separated by '|', the fluid "
                        "on the left of each segment (a tank counter-clockwise) [m].");
      prm.declare_entry("Wall velocities", "", *velocities_pattern(),
                        "Velocities of the walls, 'vx, vy' per wall separated by '|' in the "
                        "order of 'Walls' (each wall translates rigidly); empty: all at rest "
                        "[m/s]. A fluid-only run with a moving wall reports the fluid's force on "
                        "the moving walls (history Fx, Fy) and their largest panel pressure.");
      prm.declare_entry("Moving wall panel length", to_string(d.moving_wall_panel_length),
                        Patterns::Double(),
                        "The segments of a moving wall are split into equal panels no longer "
                        "than this (0: one panel per segment) [m].");
      prm.declare_entry("Fluid blocks", "", *Tools::Convert<Blocks>::to_pattern(),
                        "Initial fluid at rest in hydrostatic equilibrium: rectangles 'x0, y0, x1, "
                        "y1' separated by ';' [m].");
      prm.declare_entry("Resolution zones", "", *Tools::Convert<Zones>::to_pattern(),
                        "Rectangles with their own spacing: 'x0, y0, x1, y1: dx' separated by ';' "
                        "[m].");
      prm.declare_entry("Probes", "", *Tools::Convert<Probes>::to_pattern(),
                        "Pressure probes (history columns NAME_p): 'NAME: x, y' separated by ';' "
                        "[m]; 'NAME: x, y, vx, vy' moves with the velocity (vx, vy) [m/s] from "
                        "(x, y) at t = 0 (a probe on a moving wall).");
    }
  } // namespace



  void
  declare_fluid_parameters(ParameterHandler &prm)
  {
    const sph::Parameters d; // the defaults live in fluid/parameters.h
    declare_scheme_entries(prm, d);
    declare_wall_entries(prm, d);
    declare_geometry_entries(prm, d);
  }



  sph::Parameters
  parse_fluid_parameters(ParameterHandler &prm)
  {
    sph::Parameters p;
    p.scheme                     = prm.get("Scheme");
    p.reconstruction             = prm.get("Reconstruction");
    p.limiter                    = prm.get("Limiter");
    p.reference_density          = prm.get_double("Reference density");
    p.speed_of_sound             = prm.get_double("Speed of sound");
    const std::string g          = prm.get("Gravity");
    const std::string datum      = prm.get("Potential energy datum");
    p.particle_spacing           = prm.get_double("Particle spacing");
    p.kernel_radius_ratio        = prm.get_double("Kernel radius ratio");
    p.cfl                        = prm.get_double("CFL number");
    p.body_force_cfl             = prm.get_double("Body force CFL number");
    p.fixed_time_step            = prm.get_double("Fixed time step");
    p.alpha_delta                = prm.get_double("Artificial viscosity alpha");
    p.delta_delta                = prm.get_double("Density diffusion delta");
    const std::string wall_alpha = prm.get("Wall viscosity alpha");
    p.wall_bounce_tolerance      = prm.get_double("Wall bounce tolerance");
    p.wall_approach_factor       = prm.get_double("Wall approach factor");
    p.free_wall_ends             = prm.get("Free wall ends");
    p.ghost_mirror               = prm.get("Ghost mirror");
    const long reorder           = prm.get_integer("Reorder interval");
    p.imbalance_tolerance        = prm.get_double("Imbalance tolerance");
    p.moving_wall_panel_length   = prm.get_double("Moving wall panel length");
    const auto walls             = Tools::Convert<Walls>::to_value(prm.get("Walls"));
    const auto velocities =
      Tools::Convert<Velocities>::to_value(prm.get("Wall velocities"), *velocities_pattern());
    const auto blocks = Tools::Convert<Blocks>::to_value(prm.get("Fluid blocks"));
    const auto zones  = Tools::Convert<Zones>::to_value(prm.get("Resolution zones"));
    const auto probes = Tools::Convert<Probes>::to_value(prm.get("Probes"));

    p.gravity         = vec2(Tools::Convert<Point>::to_value(g));
    p.potential_datum = vec2(Tools::Convert<Point>::to_value(datum));
    if (reorder < 1)
      throw fsi::InputError("Reorder interval", "must be at least 1");
    // The entry's pattern admits a number or 'acoustic' only.
    p.wall_alpha       = wall_alpha == "acoustic" ? 2. / p.kernel_radius_ratio
                                                  : Tools::Convert<double>::to_value(wall_alpha);
    p.reorder_interval = static_cast<unsigned int>(reorder);
    for (const auto &line : walls)
      {
        sph::WallPolyline w;
        for (const auto &pt : line)
          w.points.push_back(vec2(pt));
        p.walls.push_back(w);
      }
    if (!velocities.empty() && velocities.size() != p.walls.size())
      throw fsi::InputError("Wall velocities", "expected one velocity per wall (" +
                                                 std::to_string(p.walls.size()) + "), got " +
                                                 std::to_string(velocities.size()));
    for (std::size_t w = 0; w < velocities.size(); ++w)
      p.walls[w].velocity = vec2(velocities[w]);
    for (const auto &b : blocks)
      p.fluid_blocks.push_back({rectangle(b), {0., 0.}});
    for (const auto &[box, spacing] : zones)
      p.resolution_zones.push_back({rectangle(box), spacing});
    for (const auto &[name, v] : probes)
      {
        if (v.size() != 2 && v.size() != 4)
          throw fsi::InputError("Probes",
                                "probe '" + name + "': expected 'x, y' or 'x, y, vx, vy'");
        sph::Probe probe;
        probe.name     = name;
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
