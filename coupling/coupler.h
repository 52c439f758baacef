// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file coupler.h
 * @brief The CPS coupling of the SPH fluid and the FE solid (paper, section
 *        2.3, Fig. 3), its three load formulations and the interface energies.
 */
#ifndef FSI_COUPLING_COUPLER_H
#define FSI_COUPLING_COUPLER_H

#include "coupling/instability_monitor.h"
#include "coupling/panel_map.h"
#include "coupling/parameters.h"
#include "fluid/solver.h"
#include "structure/solid.h"

#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsi::coupling
{
  /** The interface ledger at the current time (per unit depth). */
  struct InterfaceEnergies
  {
    /** eq. (2): minus the work of the exchanged loads on the solid, i.e. the
     * energy the fluid gains as the FE side sees it [J/m]. */
    double E_fluid_body = 0.;
    /** eq. (40): E_body/fluid of the fluid, all its boundaries [J/m]. */
    double E_body_fluid = 0.;
    /** The wet panels' share of E_body_fluid [J/m]. */
    double E_body_fluid_wet = 0.;
    /** eq. (4): E_body_fluid - E_fluid_body, the energy the interface created [J/m]. */
    double E_interface = 0.;
    /** epsilon of eq. (48) used for the last step (0 for the other methods). */
    double epsilon = 0.;
    /** Fluid force on the structure, the loads of the last step [N/m]. */
    sph::Vec2 force;
    /** Their moment about the origin [N m/m] (about a point P:
     * moment - (P_x force.y - P_y force.x)). */
    double moment = 0.;
  };

  /** Wet panels that cross each other after the solid's step: the step
   * failed (the driver goes back to the state before it). */
  class PanelCrossing : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };



  /**
   * Owns the exchange between the fluid and the solid (the solvers never
   * call each other): the solid's wet faces become the fluid's panels
   * (positions and velocities, N), the fluid's panel loads become the solid's
   * face loads (N^T) by the chosen load method, and the interface ledger.
   * The order of a coupled step is CpsScheme's (cps_scheme.h).
   */
  class Coupler
  {
  public:
    /**
     * Checks the wet boundary names against the solid (which must be set
     * up) and the wet faces against the fluid's walls. Throws InputError.
     */
    Coupler(const Parameters &parameters, structure::Solid &solid, sph::Solver &fluid);

    /** Add the wet faces to the fluid as panel groups (after fluid.initialize()),
     * and take E_FS at the start. */
    void
    initialize();

    /** t^n: the solid's wet faces become the fluid's panels (their
     * positions and velocities now). */
    void
    send_panels();

    /** The fluid's first-stage loads of the step begun (the state at t^n),
     * by the chosen method (eqs. (1), (44), (45)-(49)), on the solid's faces through
     * N^T, held over the step of size @p dt. */
    void
    send_loads(const double dt);

    /** Adds the step of size @p dt just completed by both solvers to the
     * panel ledgers. */
    void
    book_step(const double dt);

    /** The interface ledger at the current time; @p fluid_now are the
     * fluid's diagnostics at the same time (the caller has them). */
    InterfaceEnergies
    energies(const sph::Diagnostics &fluid_now) const;

    /** The coupling's history columns for the fluid's diagnostics @p fluid_now
     * of the current time, (name, SI unit, value) together: E_fluid_body,
     * E_body_fluid_wet, E_interface, E_FS, dE_FS, E_outside, epsilon, Fx, Fy,
     * Mz, E_interface_over_E_TOT, E_interface_over_E_V,
     * particles_inside_bodies, then NAME_p per probe
     * (the ledger of section 2.4: E_FS = E_TOT + E_S and
     * dE_FS = E_interface + E_outside - E_S_dissipated; doc/output.md, which
     * lists the units). */
    HistoryColumns
    history_columns(const sph::Diagnostics &fluid_now) const;

    /** The number of fluid particles inside the solid's deformed outline
     * (all its boundary faces, straight between their vertices): none, if
     * the walls keep the water out of the body. Collective. */
    std::uint64_t
    particles_inside_bodies() const;

    /** The coupling's parameters. */
    const Parameters &
    parameters() const
    {
      return prm;
    }

    /** The number of wet boundary parts (in the order of `Wet boundaries`). */
    unsigned int
    n_parts() const
    {
      return static_cast<unsigned int>(part.size());
    }

    /** The fluid's panel group of wet part @p p. */
    unsigned int
    part_group(const unsigned int p) const
    {
      return part[p].group;
    }

    /** The name of wet part @p p. */
    const std::string &
    part_name(const unsigned int p) const
    {
      return part[p].name;
    }

    /** The panels of wet part @p p at the start of the last step. */
    const std::vector<sph::PanelKinematics> &
    panels(const unsigned int p) const
    {
      return part[p].panels;
    }

    /** The fluid's load on each panel of part @p p over the last step [N/m]
     * (what the solid received, after the load method). */
    const std::vector<sph::Vec2> &
    loads(const unsigned int p) const
    {
      return part[p].forces;
    }

    /** The impulse of those loads since t = 0, sum of F dt per panel [N s/m]:
     * the mean load over [t1, t2] is (I(t2) - I(t1)) / (t2 - t1). */
    const std::vector<sph::Vec2> &
    impulses(const unsigned int p) const
    {
      return part[p].impulse;
    }

    /** The interface ledger of one panel since t = 0 [J/m], each term the
     * energy the fluid gained (doc/theory/coupling.md, section 5). */
    struct PanelEnergy
    {
      /** The panel's share of E_body/fluid (eq. (40), the fluid's ghosts),
       * wall bounces included. */
      double body_fluid = 0.;
      /** The part of body_fluid that the wall bounces on the panel gave
       * (they exchange no force with it). */
      double bounces = 0.;
      /** Minus the work of the fluid's eq. (44) force on the panel (its RK4
       * mean over each step) at the panel's velocity in the fluid's step
       * (its mid point's at t^n). */
      double ghost_force = 0.;
      /** The panel's share of E_fluid/body: minus the work of the loads the
       * solid held over each step, (F^{n-1} + F^n)/2, on the displacement of
       * the panel's mid point over the step. */
      double fluid_body = 0.;
    };

    /** The ledger of each panel of part @p p. body_fluid - bounces -
     * ghost_force is the part of E_interface that the ghost pairs make (not a
     * force times the panel's velocity), bounces that of the wall bounces,
     * ghost_force - fluid_body the part that the CPS time levels make (the
     * solid's loads and displacement against the fluid's). */
    const std::vector<PanelEnergy> &
    panel_energies(const unsigned int p) const
    {
      return part[p].energy;
    }

    /** (name, pressure [Pa]) of each `Probes` item, read at its current
     * position on the wet face it is attached to. */
    std::vector<std::pair<std::string, double>>
    probe_values() const;

    /** The stability check after a step, with the fluid's diagnostics
     * @p fluid_now: a line saying what was crossed the first time a
     * criterion of Coupling/Instability ... is (InstabilityMonitor), else "". */
    std::string
    check_stability(const sph::Diagnostics &fluid_now);

    /** A checkpoint: named arrays of doubles. */
    using Record = std::map<std::string, std::vector<double>>;

    /** The coupling's state between steps: per wet part its panels at t^n,
     * the loads of the last step and the ones held before, the impulses and
     * the panels' energy ledger; epsilon (eqs. (48)-(49)) and E_FS at the start. */
    Record
    checkpoint() const;

    /** Back to a checkpoint() of a coupler of the same parameters, after
     * initialize(). Throws std::runtime_error (naming the array) if the
     * record does not fit. */
    void
    restore_checkpoint(const Record &record);

  private:
    struct Part
    {
      std::string                       name;
      unsigned int                      group   = 0; ///< fluid panel group
      std::size_t                       n_faces = 0;
      std::vector<sph::PanelKinematics> panels;  ///< at t^n
      std::vector<sph::Vec2>            forces;  ///< loads applied over the step
      std::vector<sph::Vec2>            impulse; ///< sum of forces dt since t = 0
      std::vector<sph::Vec2>            held;    ///< loads of the step before
      std::vector<PanelEnergy>          energy;  ///< ledger per panel
    };

    /** Where a probe sits: face @p face of part @p part, at the fraction
     * @p s from its first end. */
    struct ProbeAnchor
    {
      std::string  name;
      unsigned int part = 0;
      std::size_t  face = 0;
      double       s    = 0.;
    };
    /** The box spanned by the fluid's rigid walls, with a tolerance. */
    struct WallBox
    {
      double lo[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
      double hi[2] = {-std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()};
      double tol   = 0.;
      bool   empty = true; ///< no walls: nothing to check against
    };
    /** The panels of wet boundary part @p name, whose faces must lie in @p box. */
    void
    add_wet_part(const std::string &name, const WallBox &box);
    /** Where @p probe lies on the wet faces; throws InputError if on none. */
    ProbeAnchor
    anchor_of(const BodyProbe &probe) const;

    const Parameters         prm;
    std::vector<ProbeAnchor> probe_anchors;
    structure::Solid        &solid;
    sph::Solver             &fluid;
    PanelMap                 map;
    std::vector<Part>        part;
    InstabilityMonitor       monitor;
    double                   epsilon       = 0.;
    double                   E_FS_at_start = 0.; ///< E_TOT + E_S at initialize() [J/m]
  };
} // namespace fsi::coupling

#endif
