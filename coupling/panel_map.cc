// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file panel_map.cc
 * @brief The interpolation N and its transpose between FE faces and SPH panels.
 */
#include "coupling/panel_map.h"

#include <algorithm>
#include <stdexcept>

namespace fsi::coupling
{
  namespace
  {
    sph::Vec2
    to_sph(const dealii::Tensor<1, 2> &x)
    {
      return sph::Vec2(x[0], x[1]);
    }
  } // namespace



  std::vector<sph::PanelKinematics>
  PanelMap::panels(const std::vector<structure::InterfaceFace> &faces) const
  {
    std::vector<sph::PanelKinematics> out;
    out.reserve(faces.size() * k);
    for (const auto &f : faces)
      {
        const sph::Vec2 X0 = to_sph(f.x[0]), X1 = to_sph(f.x[1]);
        const sph::Vec2 V0 = to_sph(f.v[0]), V1 = to_sph(f.v[1]);
        for (unsigned int j = 0; j < k; ++j)
          {
            const double         s0 = double(j) / k, s1 = double(j + 1) / k;
            sph::PanelKinematics p;
            // Fluid on the left: from s1 back to s0.
            p.x_begin = (1. - s1) * X0 + s1 * X1;
            p.x_end   = (1. - s0) * X0 + s0 * X1;
            p.v_begin = (1. - s1) * V0 + s1 * V1;
            p.v_end   = (1. - s0) * V0 + s0 * V1;
            if (j == k - 1)
              {
                p.x_begin = X1;
                p.v_begin = V1;
              }
            if (j == 0)
              {
                p.x_end = X0;
                p.v_end = V0;
              }
            out.push_back(p);
          }
      }
    return out;
  }



  std::vector<std::array<structure::Vec, 2>>
  PanelMap::face_end_forces(const std::vector<sph::Vec2> &panel_forces,
                            const std::size_t             n_faces) const
  {
    if (panel_forces.size() != n_faces * k)
      throw std::logic_error("PanelMap: " + std::to_string(panel_forces.size()) +
                             " panel forces for " + std::to_string(n_faces) + " faces of " +
                             std::to_string(k) + " panels");
    std::vector<std::array<structure::Vec, 2>> out(n_faces);
    for (std::size_t f = 0; f < n_faces; ++f)
      {
        sph::Vec2 F0, F1;
        for (unsigned int j = 0; j < k; ++j)
          {
            const sph::Vec2 half = 0.5 * panel_forces[f * k + j];
            const double    s0 = double(j) / k, s1 = double(j + 1) / k;
            F0 += ((1. - s0) + (1. - s1)) * half;
            F1 += (s0 + s1) * half;
          }
        out[f][0][0] = F0.x;
        out[f][0][1] = F0.y;
        out[f][1][0] = F1.x;
        out[f][1][1] = F1.y;
      }
    return out;
  }



  double
  PanelMap::power(const std::vector<sph::PanelKinematics> &panels,
                  const std::vector<sph::Vec2>            &forces)
  {
    double p = 0.;
    for (std::size_t j = 0; j < panels.size(); ++j)
      p += dot(forces[j], 0.5 * (panels[j].v_begin + panels[j].v_end));
    return p;
  }



  double
  PanelMap::moment(const std::vector<sph::PanelKinematics> &panels,
                   const std::vector<sph::Vec2>            &forces)
  {
    double m = 0.;
    for (std::size_t j = 0; j < panels.size(); ++j)
      m += cross(0.5 * (panels[j].x_begin + panels[j].x_end), forces[j]);
    return m;
  }


  std::pair<std::size_t, std::size_t>
  PanelMap::first_crossing(const std::vector<sph::PanelKinematics> &panels)
  {
    // The sign of the turn a -> b -> c; a proper crossing has the ends of
    // each segment strictly on both sides of the other.
    const auto turn = [](const sph::Vec2 &a, const sph::Vec2 &b, const sph::Vec2 &c) {
      const double z = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      return (z > 0.) - (z < 0.);
    };
    const std::size_t n = panels.size();
    for (std::size_t i = 0; i < n; ++i)
      {
        const sph::Vec2 a = panels[i].x_begin, b = panels[i].x_end;
        for (std::size_t j = i + 1; j < n; ++j)
          {
            const sph::Vec2 c = panels[j].x_begin, d = panels[j].x_end;
            // Bounding boxes first: most pairs are far apart.
            if (std::max(c.x, d.x) < std::min(a.x, b.x) ||
                std::min(c.x, d.x) > std::max(a.x, b.x) ||
                std::max(c.y, d.y) < std::min(a.y, b.y) || std::min(c.y, d.y) > std::max(a.y, b.y))
              continue;
            if (turn(a, b, c) * turn(a, b, d) < 0 && turn(c, d, a) * turn(c, d, b) < 0)
              return {i, j};
          }
      }
    return {n, n};
  }
} // namespace fsi::coupling
