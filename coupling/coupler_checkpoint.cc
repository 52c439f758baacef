// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file coupler_checkpoint.cc
 * @brief Coupler::checkpoint and restore_checkpoint: the coupling's state as
 *        named arrays of doubles (the driver writes them to HDF5).
 */
#include "coupling/coupler.h"

#include <stdexcept>

namespace fsi::coupling
{
  namespace
  {
    // A field added to it must be added to the checkpoint too.
    static_assert(sizeof(Coupler::PanelEnergy) == 4 * sizeof(double), "checkpoint every energy");

    constexpr std::size_t panel_width  = 8; ///< x_begin, x_end, v_begin, v_end
    constexpr std::size_t energy_width = 4; ///< body_fluid, bounces, ghost_force, fluid_body

    std::vector<double>
    flatten(const std::vector<sph::Vec2> &v)
    {
      std::vector<double> out;
      for (const auto &x : v)
        out.insert(out.end(), {x.x, x.y});
      return out;
    }

    const std::vector<double> &
    array_of(const Coupler::Record &record, const std::string &name, const std::size_t size)
    {
      const auto it = record.find(name);
      if (it == record.end())
        throw std::runtime_error("the coupling checkpoint has no array '" + name + "'");
      if (it->second.size() != size)
        throw std::runtime_error("the coupling checkpoint's array '" + name + "' has " +
                                 std::to_string(it->second.size()) +
                                 " values where this case has " + std::to_string(size));
      return it->second;
    }

    void
    read_vectors(const Coupler::Record &record, const std::string &name, std::vector<sph::Vec2> &v)
    {
      const auto &a = array_of(record, name, 2 * v.size());
      for (std::size_t i = 0; i < v.size(); ++i)
        v[i] = sph::Vec2(a[2 * i], a[2 * i + 1]);
    }
  } // namespace



  Coupler::Record
  Coupler::checkpoint() const
  {
    Record r;
    for (const auto &p : part)
      {
        const std::string   at = "parts/" + p.name + "/";
        std::vector<double> k, e;
        for (const auto &pk : p.panels)
          k.insert(k.end(), {pk.x_begin.x, pk.x_begin.y, pk.x_end.x, pk.x_end.y, pk.v_begin.x,
                             pk.v_begin.y, pk.v_end.x, pk.v_end.y});
        for (const auto &pe : p.energy)
          e.insert(e.end(), {pe.body_fluid, pe.bounces, pe.ghost_force, pe.fluid_body});
        r[at + "panels"]  = std::move(k);
        r[at + "forces"]  = flatten(p.forces);
        r[at + "impulse"] = flatten(p.impulse);
        r[at + "held"]    = flatten(p.held);
        r[at + "energy"]  = std::move(e);
      }
    r["scalars"] = {epsilon, E_FS_at_start};
    for (const auto &[name, values] : monitor.checkpoint())
      r["instability/" + name] = values;
    return r;
  }



  void
  Coupler::restore_checkpoint(const Record &record)
  {
    for (auto &p : part)
      {
        const std::string at = "parts/" + p.name + "/";
        const std::size_t n  = p.panels.size();
        const auto       &k  = array_of(record, at + "panels", panel_width * n);
        for (std::size_t j = 0; j < n; ++j)
          {
            const double *a = &k[panel_width * j];
            p.panels[j]     = {sph::Vec2(a[0], a[1]), sph::Vec2(a[2], a[3]), sph::Vec2(a[4], a[5]),
                               sph::Vec2(a[6], a[7])};
          }
        read_vectors(record, at + "forces", p.forces);
        read_vectors(record, at + "impulse", p.impulse);
        read_vectors(record, at + "held", p.held);
        const auto &e = array_of(record, at + "energy", energy_width * p.energy.size());
        for (std::size_t j = 0; j < p.energy.size(); ++j)
          p.energy[j] = {e[4 * j], e[4 * j + 1], e[4 * j + 2], e[4 * j + 3]};
      }
    const auto &s = array_of(record, "scalars", 2);
    epsilon       = s[0];
    E_FS_at_start = s[1];
    Record m;
    for (const auto &[name, values] : record)
      if (name.rfind("instability/", 0) == 0)
        m[name.substr(std::string("instability/").size())] = values;
    monitor.restore_checkpoint(m);
  }
} // namespace fsi::coupling
