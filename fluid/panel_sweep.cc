// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file panel_sweep.cc
 * @brief crossing_depth() and SweptPanelIndex.
 */
#include "fluid/panel_sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsi::sph
{
  Real
  crossing_depth(const PanelGeometry &before, const PanelGeometry &after, const Vec2 &x_before,
                 const Vec2 &x_after)
  {
    const Real d0 = dot(x_before - before.a, before.normal);
    const Real d1 = dot(x_after - after.a, after.normal);
    if (!(d0 >= 0. && d1 < 0.))
      return 1.;
    // Where the path meets the panel line, in the panel's coordinate.
    const Real w  = d0 / (d0 - d1);
    const Vec2 xc = x_before + w * (x_after - x_before);
    const Vec2 a  = before.a + w * (after.a - before.a);
    const Vec2 b  = before.b + w * (after.b - before.b);
    const Real s  = dot(xc - a, b - a) / norm_square(b - a);
    return s >= 0. && s <= 1. ? d1 : 1.;
  }



  // With u = x - a and nu = the left normal of (b - a), both linear in w,
  // g(w) = u . nu is quadratic: g(w) - [(1 - w) g(0) + w g(1)] =
  // -w (1 - w) du . dnu, at most |du| |dnu| / 4. At the w of crossing_depth(),
  // (1 - w) g(0) + w g(1) = d0 d1 (L1 - L0) / (d0 - d1), at most
  // |L1 - L0| (d0 + |d1|), and d0 + |d1| = d0 - d1 <= P + |da| +
  // |x_after - a1| |n1 - n0|, where |x_after - a1| <= P + |da| + L_max +
  // |dnu| + dist (the crossing point is in the panel's slab, within dist of
  // it). The distance is |g| / |nu| with |nu| >= min(L0, L1) - |dnu|; solved
  // for dist.
  Real
  crossing_offset_bound(const PanelGeometry &before, const PanelGeometry &after, const Real P)
  {
    const Real da   = norm(after.a - before.a);
    const Real dnu  = norm((after.b - after.a) - (before.b - before.a));
    const Real dn   = norm(after.normal - before.normal);
    const Real L0   = norm(before.b - before.a);
    const Real L1   = norm(after.b - after.a);
    const Real Lmin = std::min(L0, L1) - dnu;
    const Real Lmax = std::max(L0, L1);
    if (!(Lmin > 0.))
      return std::numeric_limits<Real>::infinity();
    const Real du    = P + da;
    const Real dL    = std::abs(L1 - L0);
    const Real num   = du * dnu / 4. + dL * (du + dn * (du + Lmax + dnu));
    const Real denom = 1. - dL * dn / Lmin;
    if (!(denom > 0.5))
      return std::numeric_limits<Real>::infinity();
    return num / (Lmin * denom);
  }



  void
  SweptPanelIndex::cell_range(const Vec2 &lo, const Vec2 &hi, int &x0, int &x1, int &y0,
                              int &y1) const
  {
    // Monotone in the coordinates: a point inside [lo, hi] falls in a cell of
    // the range. Clamped to the grid (which covers every path).
    const auto cx = [this](const Real v) {
      const Real c = std::floor((v - origin.x) / size);
      return static_cast<int>(std::clamp(c, Real(0), Real(n_x - 1)));
    };
    const auto cy = [this](const Real v) {
      const Real c = std::floor((v - origin.y) / size);
      return static_cast<int>(std::clamp(c, Real(0), Real(n_y - 1)));
    };
    x0 = cx(lo.x);
    x1 = cx(hi.x);
    y0 = cy(lo.y);
    y1 = cy(hi.y);
  }



  void
  SweptPanelIndex::build(const std::vector<PanelGeometry> &before,
                         const std::vector<PanelGeometry> &after, const std::vector<Vec2> &x_before,
                         const std::vector<Vec2> &x_after, const std::size_t n)
  {
    path_begin           = &x_before;
    path_end             = &x_after;
    const std::size_t np = after.size();

    // The grid covers the paths (panels outside them are clipped to it).
    Vec2 lo{std::numeric_limits<Real>::max(), std::numeric_limits<Real>::max()};
    Vec2 hi{-lo.x, -lo.y};
    Real P2 = 0.;
    for (std::size_t i = 0; i < n; ++i)
      {
        lo.x = std::min({lo.x, x_before[i].x, x_after[i].x});
        lo.y = std::min({lo.y, x_before[i].y, x_after[i].y});
        hi.x = std::max({hi.x, x_before[i].x, x_after[i].x});
        hi.y = std::max({hi.y, x_before[i].y, x_after[i].y});
        P2   = std::max(P2, norm_square(x_after[i] - x_before[i]));
      }
    if (n == 0)
      lo = hi = Vec2();
    const Real P      = std::sqrt(P2);
    const Real extent = std::max({hi.x - lo.x, hi.y - lo.y, Real(1e-12)});
    // About 16 sqrt(panels) cells along the longer side (at most 1024): a
    // few panels per cell where they are dense; at least a path long.
    const Real per_side = std::clamp(16. * std::sqrt(static_cast<Real>(np)), 1., 1024.);
    size                = std::max(extent / per_side, P);
    origin              = lo;
    n_x                 = static_cast<int>((hi.x - lo.x) / size) + 1;
    n_y                 = static_cast<int>((hi.y - lo.y) / size) + 1;
    const Real eps =
      1e-9 *
      (1. + extent + std::max(std::abs(lo.x) + std::abs(lo.y), std::abs(hi.x) + std::abs(hi.y)));

    // Each panel's cell range, then a counting sort by cell (panels in
    // ascending order within each cell).
    std::vector<int> range(4 * np);
    for (std::size_t k = 0; k < np; ++k)
      {
        const PanelGeometry &g0 = before[k], &g1 = after[k];
        const Real           m = crossing_offset_bound(g0, g1, P) + eps;
        if (!std::isfinite(m))
          {
            range[4 * k]     = 0;
            range[4 * k + 1] = n_x - 1;
            range[4 * k + 2] = 0;
            range[4 * k + 3] = n_y - 1;
            continue;
          }
        const Vec2 plo{std::min({g0.a.x, g0.b.x, g1.a.x, g1.b.x}) - m,
                       std::min({g0.a.y, g0.b.y, g1.a.y, g1.b.y}) - m};
        const Vec2 phi{std::max({g0.a.x, g0.b.x, g1.a.x, g1.b.x}) + m,
                       std::max({g0.a.y, g0.b.y, g1.a.y, g1.b.y}) + m};
        if (phi.x < lo.x || phi.y < lo.y || plo.x > hi.x || plo.y > hi.y)
          {
            range[4 * k]     = 1; // empty: no path comes near
            range[4 * k + 1] = 0;
            range[4 * k + 2] = 0;
            range[4 * k + 3] = 0;
            continue;
          }
        cell_range(plo, phi, range[4 * k], range[4 * k + 1], range[4 * k + 2], range[4 * k + 3]);
      }
    cell_start.assign(n_cells() + 1, 0);
    for (std::size_t k = 0; k < np; ++k)
      for (int y = range[4 * k + 2]; y <= range[4 * k + 3]; ++y)
        for (int x = range[4 * k]; x <= range[4 * k + 1]; ++x)
          ++cell_start[static_cast<std::size_t>(y) * n_x + x + 1];
    for (std::size_t c = 0; c < n_cells(); ++c)
      cell_start[c + 1] += cell_start[c];
    cell_panels.resize(cell_start.back());
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t k = 0; k < np; ++k)
      for (int y = range[4 * k + 2]; y <= range[4 * k + 3]; ++y)
        for (int x = range[4 * k]; x <= range[4 * k + 1]; ++x)
          cell_panels[fill[static_cast<std::size_t>(y) * n_x + x]++] =
            static_cast<std::uint32_t>(k);
  }



  void
  SweptPanelIndex::candidates(const std::size_t i, std::vector<std::uint32_t> &out) const
  {
    out.clear();
    const Vec2 &p = (*path_begin)[i], &q = (*path_end)[i];
    int         x0, x1, y0, y1;
    cell_range({std::min(p.x, q.x), std::min(p.y, q.y)}, {std::max(p.x, q.x), std::max(p.y, q.y)},
               x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        {
          const std::size_t c = static_cast<std::size_t>(y) * n_x + x;
          out.insert(out.end(), cell_panels.begin() + cell_start[c],
                     cell_panels.begin() + cell_start[c + 1]);
        }
    if (x0 != x1 || y0 != y1)
      {
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
      }
  }
} // namespace fsi::sph
