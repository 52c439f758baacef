// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file panel_map.h
 * @brief FE wet faces <-> SPH panels: positions and velocities by the FE
 *        face interpolation N, loads back by its transpose N^T.
 */
#ifndef FSI_COUPLING_PANEL_MAP_H
#define FSI_COUPLING_PANEL_MAP_H

#include "fluid/panel_boundary.h"
#include "structure/solid.h"

#include <array>
#include <utility>
#include <vector>

namespace fsi::coupling
{
  /**
   * Each straight FE face (end points X0, X1 of structure::InterfaceFace, the
   * body on the left of X0 -> X1) is split into k equal SPH panels. Panel j
   * spans s in [j/k, (j+1)/k] of x(s) = (1 - s) X0 + s X1 and gets the
   * velocity v(s) = (1 - s) V0 + s V1 at its ends (N). The fluid wants the
   * fluid on the left of its panels, so each panel runs from s_{j+1} to s_j.
   *
   * A panel force F_j (uniform along the panel) goes half to each panel end
   * and from there to the face ends with the weights (1 - s, s) (N^T). The
   * power is then the same on both sides for any velocities:
   * sum_faces F0.V0 + F1.V1 = sum_panels F_j . (v_begin + v_end)/2.
   */
  class PanelMap
  {
  public:
    explicit PanelMap(const unsigned int panels_per_face)
      : k(panels_per_face)
    {
    }

    unsigned int
    panels_per_face() const
    {
      return k;
    }

    /** The panels of @p faces, in face order (panel index f k + j). */
    std::vector<sph::PanelKinematics>
    panels(const std::vector<structure::InterfaceFace> &faces) const;

    /** End-point forces of each of @p n_faces faces from the panel forces (N^T). */
    std::vector<std::array<structure::Vec, 2>>
    face_end_forces(const std::vector<sph::Vec2> &panel_forces, const std::size_t n_faces) const;

    /** sum_j F_j . (v_begin + v_end)/2: the power of uniform panel forces [W/m]. */
    static double
    power(const std::vector<sph::PanelKinematics> &panels, const std::vector<sph::Vec2> &forces);

    /** sum_j (x_begin + x_end)/2 x F_j (z component): the moment about the
     * origin of uniform panel forces [N m/m], the same as that of their end
     * forces at the face ends (N^T at the panel mid point). */
    static double
    moment(const std::vector<sph::PanelKinematics> &panels, const std::vector<sph::Vec2> &forces);

    /** The first pair (i < j, in order) of @p panels whose segments cross
     * properly (not at a shared end point, not collinear), or (n, n) if no
     * two cross: a wet surface that folds through itself. */
    static std::pair<std::size_t, std::size_t>
    first_crossing(const std::vector<sph::PanelKinematics> &panels);

  private:
    unsigned int k;
  };
} // namespace fsi::coupling

#endif
