// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file coupler.cc
 * @brief CPS exchange, load formulations (eqs. (1), (44), (45)-(49)), interface energies.
 */
#include "coupling/coupler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace fsi::coupling
{
  Coupler::Coupler(const Parameters &parameters, structure::Solid &solid, sph::Solver &fluid)
    : prm(parameters)
    , solid(solid)
    , fluid(fluid)
    , map(parameters.panels_per_face)
    , monitor(parameters.instability)
  {
    // The box of the fluid's rigid walls: a wet face must lie inside it.
    WallBox box;
    for (const auto &w : fluid.parameters().walls)
      for (const auto &p : w.points)
        {
          box.lo[0] = std::min(box.lo[0], p.x), box.hi[0] = std::max(box.hi[0], p.x);
          box.lo[1] = std::min(box.lo[1], p.y), box.hi[1] = std::max(box.hi[1], p.y);
        }
    box.tol   = 1e-9 * std::max(1., std::max(box.hi[0] - box.lo[0], box.hi[1] - box.lo[1]));
    box.empty = fluid.parameters().walls.empty();

    for (const auto &name : prm.wet_boundaries)
      add_wet_part(name, box);
    for (const auto &probe : prm.probes)
      probe_anchors.push_back(anchor_of(probe));
  }



  void
  Coupler::add_wet_part(const std::string &name, const WallBox &box)
  {
    const auto names = solid.boundary_names();
    if (std::find(names.begin(), names.end(), name) == names.end())
      {
        std::string known;
        for (const auto &n : names)
          known += (known.empty() ? "" : ", ") + n;
        throw InputError("Wet boundaries", "the structure mesh has no boundary part '" + name +
                                             "' (it has: " + known + ")");
      }
    const auto &clamped = solid.parameters().boundary.clamped;
    if (std::find(clamped.begin(), clamped.end(), name) != clamped.end())
      throw InputError("Wet boundaries",
                       "'" + name +
                         "' is clamped (Structure/Boundary conditions/Clamped): a face that "
                         "cannot move is a wall of the fluid (Fluid/Walls), not a wet face");
    Part p;
    p.name           = name;
    const auto faces = solid.interface_faces(name);
    p.n_faces        = faces.size();
    if (faces.empty())
      throw InputError("Wet boundaries", "boundary part '" + name + "' has no faces");
    if (!box.empty)
      for (std::size_t f = 0; f < faces.size(); ++f)
        for (const auto &x : faces[f].x)
          if (x[0] < box.lo[0] - box.tol || x[0] > box.hi[0] + box.tol ||
              x[1] < box.lo[1] - box.tol || x[1] > box.hi[1] + box.tol)
            {
              std::ostringstream m;
              m << "face " << f << " of '" << name << "' has an end at (" << x[0] << ", " << x[1]
                << "), outside the fluid domain [" << box.lo[0] << ", " << box.hi[0] << "] x ["
                << box.lo[1] << ", " << box.hi[1] << "] spanned by Fluid/Walls";
              throw InputError("Wet boundaries", m.str());
            }
    p.panels = map.panels(faces);
    p.forces.assign(p.panels.size(), sph::Vec2());
    p.impulse.assign(p.panels.size(), sph::Vec2());
    p.held.assign(p.panels.size(), sph::Vec2());
    p.energy.assign(p.panels.size(), PanelEnergy());
    part.push_back(std::move(p));
  }



  Coupler::ProbeAnchor
  Coupler::anchor_of(const BodyProbe &probe) const
  {
    // On a wet face: within 1e-6 of the face's length.
    for (const auto &f : fluid.parameters().probes)
      if (f.name == probe.name)
        throw InputError("Probes",
                         "probe name '" + probe.name + "' is also a name of Fluid/Probes");
    ProbeAnchor anchor{probe.name, 0, 0, 0.};
    double      best = std::numeric_limits<double>::max();
    for (unsigned int k = 0; k < part.size(); ++k)
      {
        const auto faces = solid.interface_faces(part[k].name);
        for (std::size_t f = 0; f < faces.size(); ++f)
          {
            const auto   a = faces[f].x[0], b = faces[f].x[1];
            const double L2 = (b - a).norm_square();
            const double s =
              std::clamp(((dealii::Point<2>(probe.x, probe.y) - a) * (b - a)) / L2, 0., 1.);
            const double d = (dealii::Point<2>(probe.x, probe.y) - (a + s * (b - a))).norm();
            if (d < best)
              {
                best   = d;
                anchor = {probe.name, k, f, s};
              }
          }
      }
    if (part.empty() ||
        best > 1e-6 * solid.interface_faces(part[anchor.part].name)[anchor.face].length)
      {
        std::ostringstream m;
        m << "probe '" << probe.name << "' at (" << probe.x << ", " << probe.y
          << ") is not on a wet face: the nearest, face " << anchor.face << " of '"
          << part[anchor.part].name << "', is " << best << " m away";
        throw InputError("Probes", m.str());
      }
    return anchor;
  }



  std::vector<std::pair<std::string, double>>
  Coupler::probe_values() const
  {
    // The current faces of each wet part, once per call.
    std::vector<std::vector<structure::InterfaceFace>> faces(part.size());
    for (const auto &anchor : probe_anchors)
      if (faces[anchor.part].empty())
        faces[anchor.part] = solid.interface_faces(part[anchor.part].name);
    std::vector<std::pair<std::string, double>> out;
    for (const auto &anchor : probe_anchors)
      {
        const auto &face = faces[anchor.part][anchor.face];
        const auto  a = face.x[0], b = face.x[1];
        const auto  x = a + anchor.s * (b - a);
        out.emplace_back(anchor.name, fluid.probe_pressure(sph::Vec2(x[0], x[1])));
      }
    return out;
  }



  void
  Coupler::initialize()
  {
    for (auto &p : part)
      {
        p.panels = map.panels(solid.interface_faces(p.name));
        p.group  = fluid.add_panel_group(p.panels);
      }
    E_FS_at_start = fluid.diagnostics().E_TOT + solid.energies().total();
  }



  void
  Coupler::send_panels()
  {
    std::vector<sph::PanelKinematics>                 all;
    std::vector<std::pair<unsigned int, std::size_t>> owner; // (part, panel) of each of all
    for (unsigned int q = 0; q < part.size(); ++q)
      {
        part[q].panels = map.panels(solid.interface_faces(part[q].name));
        for (std::size_t j = 0; j < part[q].panels.size(); ++j)
          {
            all.push_back(part[q].panels[j]);
            owner.emplace_back(q, j);
          }
      }
    // A wet surface that folds through itself has no wet side.
    const auto [i, j] = PanelMap::first_crossing(all);
    if (i < all.size())
      {
        const auto mid = [&](const std::size_t k) {
          const sph::Vec2 m = 0.5 * (all[k].x_begin + all[k].x_end);
          return "(x = " + std::to_string(m.x) + ", y = " + std::to_string(m.y) + ")";
        };
        std::ostringstream s;
        s << "wet panel " << owner[i].second << " of '" << part[owner[i].first].name << "' "
          << mid(i) << " crosses wet panel " << owner[j].second << " of '"
          << part[owner[j].first].name << "' " << mid(j) << " at t = " << solid.time() << " s";
        throw PanelCrossing(s.str());
      }
    for (auto &p : part)
      fluid.set_panel_kinematics(p.group, p.panels);
  }



  void
  Coupler::send_loads(const double dt)
  {
    // The fluid's loads at t^n (first RK stage of this step), or with
    // `Load time level = step mean` (called after the fluid's step) its
    // eq. (44) forces averaged over the step.
    const bool mean = prm.step_mean_loads;
    double     P_fb = 0.; // d E_fluid/body / dt of the eq. (44) forces and the t^n velocities
    for (auto &p : part)
      {
        const auto &loads = fluid.panel_loads(p.group);
        for (std::size_t j = 0; j < p.panels.size(); ++j)
          {
            if (prm.load_method == LoadMethod::averaged_pressure)
              {
                // eq. (1): -P_k S_k n_k with n_k the body's outward normal.
                // The fluid is on the panel's left, so S_k n_k is the panel
                // vector t turned left, (-t_y, t_x).
                const sph::Vec2 t = p.panels[j].x_end - p.panels[j].x_begin;
                p.forces[j]       = loads[j].averaged_pressure * sph::Vec2(t.y, -t.x);
              }
            else
              p.forces[j] = mean ? loads[j].force_rk_mean : loads[j].force; // eq. (44)
          }
        P_fb -= PanelMap::power(p.panels, p.forces);
      }

    epsilon = 0.;
    if (prm.load_method == LoadMethod::energy_conservative)
      {
        // eq. (48) with E_body/fluid over all the fluid's boundaries (eq. (4)
        // balances the whole fluid against the solid), its first-stage rate,
        // and E_fluid/body as the solid received it so far.
        // (`Energy balance = wet panels`: the wet panels' share only.) With
        // `Energy correction steps` N, 1/N of the gap per step.
        double     E_bf = 0., P_bf = 0.;
        const auto add = [&](const unsigned int g) {
          for (const auto &l : fluid.panel_loads(g))
            {
              // Step mean: the step's mean power, and E_body/fluid at t^n
              // (work is already at t^{n+1}).
              E_bf += mean ? l.work - dt * l.power : l.work;
              P_bf += mean ? l.power : l.power_first_stage;
            }
        };
        if (prm.balance_wet_panels)
          for (const auto &p : part)
            add(p.group);
        else
          for (unsigned int g = 0; g < fluid.n_panel_groups(); ++g)
            add(g);
        const double E_fb = -solid.interface_work();
        const double den  = P_fb * dt;
        if (den != 0.)
          {
            const double e = ((E_bf - E_fb) / prm.correction_steps + (P_bf - P_fb) * dt) / den;
            if (std::isfinite(e))
              epsilon = std::clamp(e, -prm.epsilon_limit, prm.epsilon_limit); // eq. (49)
          }
        for (auto &p : part)
          for (auto &f : p.forces)
            f = (1. + epsilon) * f; // eq. (45)
      }

    for (auto &p : part)
      {
        for (std::size_t j = 0; j < p.forces.size(); ++j)
          p.impulse[j] += dt * p.forces[j];
        solid.set_interface_loads(p.name, map.face_end_forces(p.forces, p.n_faces));
      }
  }



  void
  Coupler::book_step(const double dt)
  {
    for (auto &p : part)
      {
        const auto &loads = fluid.panel_loads(p.group);
        const auto  now   = map.panels(solid.interface_faces(p.name)); // t^{n+1}
        for (std::size_t j = 0; j < p.panels.size(); ++j)
          {
            const sph::PanelKinematics &then = p.panels[j];
            PanelEnergy                &e    = p.energy[j];
            e.body_fluid                     = loads[j].work;
            e.bounces                        = loads[j].bounce_work;
            e.ghost_force -= dt * dot(loads[j].force_rk_mean, 0.5 * (then.v_begin + then.v_end));
            const sph::Vec2 du =
              0.5 * ((now[j].x_begin - then.x_begin) + (now[j].x_end - then.x_end));
            e.fluid_body -= dot(0.5 * (p.held[j] + p.forces[j]), du);
            p.held[j] = p.forces[j];
          }
      }
  }



  std::string
  Coupler::check_stability(const sph::Diagnostics &fluid_now)
  {
    return monitor.update(fluid_now.time, energies(fluid_now).E_interface, fluid_now.E_TOT);
  }



  InterfaceEnergies
  Coupler::energies(const sph::Diagnostics &fluid_now) const
  {
    InterfaceEnergies e;
    e.E_fluid_body = -solid.interface_work();
    e.E_body_fluid = fluid_now.E_body_fluid;
    for (const auto &p : part)
      {
        for (const auto &l : fluid.panel_loads(p.group))
          e.E_body_fluid_wet += l.work;
        for (const auto &f : p.forces)
          e.force += f;
        e.moment += PanelMap::moment(p.panels, p.forces);
      }
    e.E_interface = e.E_body_fluid - e.E_fluid_body;
    e.epsilon     = epsilon;
    return e;
  }



  HistoryColumns
  Coupler::history_columns(const sph::Diagnostics &d) const
  {
    // Per unit depth: energies J/m, forces N/m, the moment N m/m.
    const InterfaceEnergies ie   = energies(d);
    const auto             &se   = solid.energies();
    const double            E_FS = d.E_TOT + se.total();
    HistoryColumns          c    = {{"E_fluid_body", "J/m", ie.E_fluid_body},
                                    {"E_body_fluid_wet", "J/m", ie.E_body_fluid_wet},
                                    {"E_interface", "J/m", ie.E_interface},
                                    {"E_FS", "J/m", E_FS},
                                    {"dE_FS", "J/m", E_FS - E_FS_at_start},
                                    {"E_outside", "J/m", se.w_imposed},
                                    {"epsilon", "1", ie.epsilon},
                                    {"Fx", "N/m", ie.force.x},
                                    {"Fy", "N/m", ie.force.y},
                                    {"Mz", "N m/m", ie.moment},
                                    {"E_interface_over_E_TOT", "1",
                         d.E_TOT != 0. ? ie.E_interface / d.E_TOT : 0.},
                                    {"E_interface_over_E_V", "1", d.E_V != 0. ? ie.E_interface / d.E_V : 0.}};
    c.push_back({"particles_inside_bodies", "1", double(particles_inside_bodies())});
    for (const auto &[name, p] : probe_values())
      c.push_back({name + "_p", "Pa", p});
    return c;
  }



  std::uint64_t
  Coupler::particles_inside_bodies() const
  {
    std::vector<std::array<sph::Vec2, 2>> outline;
    for (const auto &f : solid.outline())
      outline.push_back({{sph::Vec2(f.x[0][0], f.x[0][1]), sph::Vec2(f.x[1][0], f.x[1][1])}});
    return fluid.count_inside(outline);
  }
} // namespace fsi::coupling
