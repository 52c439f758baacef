// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file panel_sweep.h
 * @brief Which panels a particle may have crossed during a step: the crossing
 * test of one path against one panel, and a grid of the panels' swept regions
 * that gives each path the few panels it can cross.
 */
#ifndef FSI_FLUID_PANEL_SWEEP_H
#define FSI_FLUID_PANEL_SWEEP_H

#include "fluid/panel_boundary.h"
#include "fluid/types.h"

#include <cstdint>
#include <vector>

namespace fsi::sph
{
  /**
   * If the path x_before -> x_after of a step went from the wet side of a
   * panel (geometry @p before at its start, @p after at its end) to its dry
   * side through the panel, not past its ends: the final signed distance
   * (< 0). Otherwise +1. The crossing point is where the path meets the
   * panel line, found by linear interpolation of the two signed distances in
   * the step's time.
   */
  Real
  crossing_depth(const PanelGeometry &before, const PanelGeometry &after, const Vec2 &x_before,
                 const Vec2 &x_after);

  /**
   * How far the crossing point of crossing_depth() (on a path no longer
   * than @p P) can lie from the panel interpolated at the crossing's time,
   * the convex combination of its four end points: zero for a panel that
   * translates, of the order of the step's turn and stretch times the path
   * and panel lengths otherwise; +inf when no bound holds (a panel that
   * shrinks to nothing in the step). The derivation is in panel_sweep.cc.
   */
  Real
  crossing_offset_bound(const PanelGeometry &before, const PanelGeometry &after, Real P);

  /**
   * The panels each path of a step may cross. Every panel's swept region
   * (the bounding box of its end points at the start and the end of the
   * step, widened by a bound on how far the crossing point of
   * crossing_depth() can lie from the interpolated panel: zero for panels
   * that translate, second order in the step for panels that turn or
   * stretch) is entered in a uniform grid; a path is given the panels of the
   * cells its bounding box meets. So crossing_depth() < 0 only for panels
   * that candidates() lists, and the crossing check costs O(particles +
   * panels) instead of O(particles x panels) (600 plate panels and 131,600
   * particles in the Scolan wedge at 1 mm). Unit test: test_panel_sweep.cc,
   * against every pair.
   */
  class SweptPanelIndex
  {
  public:
    /** Index the panels (@p before, @p after) for the paths
     * x_before[i] -> x_after[i], i < n. Keeps references to the four
     * vectors: they must outlive the index and not change. */
    void
    build(const std::vector<PanelGeometry> &before, const std::vector<PanelGeometry> &after,
          const std::vector<Vec2> &x_before, const std::vector<Vec2> &x_after, std::size_t n);

    /** The panels path @p i may cross, ascending and without repeats, into
     * @p out (cleared first). */
    void
    candidates(std::size_t i, std::vector<std::uint32_t> &out) const;

    /** Grid cells (for the tests and the benchmark). */
    std::size_t
    n_cells() const
    {
      return static_cast<std::size_t>(n_x) * n_y;
    }

  private:
    void
    cell_range(const Vec2 &lo, const Vec2 &hi, int &x0, int &x1, int &y0, int &y1) const;

    const std::vector<Vec2>   *path_begin = nullptr;
    const std::vector<Vec2>   *path_end   = nullptr;
    Vec2                       origin;
    Real                       size = 1.;
    int                        n_x = 0, n_y = 0;
    std::vector<std::uint32_t> cell_start;  ///< n_x n_y + 1 offsets into cell_panels
    std::vector<std::uint32_t> cell_panels; ///< panel indices by cell, ascending in each
  };
} // namespace fsi::sph

#endif
