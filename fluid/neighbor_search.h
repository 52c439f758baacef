// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file neighbor_search.h
 * @brief NeighborSearch: the fluid's Verlet candidates (cells, skins,
 * positions of the build), the ghosts' cells and the exact neighbour lists
 * of a stage (doc/theory/parallel.md section 1.2; doc/theory/sph.md,
 * "Neighbour search with resolution zones").
 */
#ifndef FSI_FLUID_NEIGHBOR_SEARCH_H
#define FSI_FLUID_NEIGHBOR_SEARCH_H

#include "fluid/block_passes.h"
#include "fluid/cell_list.h"
#include "fluid/communicator.h"
#include "fluid/errors.h"
#include "fluid/panel_boundary.h"
#include "fluid/types.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <vector>

namespace fsi::sph
{
  /** Runs @p build, a cell list of the first @p n of @p points (particle
   * positions in storage order); a SpanError gets the id (@p ids) and
   * position of the particle that left the others. */
  template <class Build>
  void
  naming_the_escapee(const std::vector<std::uint32_t> &ids, const std::vector<Vec2> &points,
                     const std::size_t n, Build &&build)
  {
    try
      {
        build();
      }
    catch (const SpanError &e)
      {
        if (e.point >= n)
          throw;
        std::ostringstream s;
        s << e.what() << "; particle " << ids[e.point]
          << " is the farthest from the others (x = " << points[e.point].x
          << ", y = " << points[e.point].y << ")";
        throw RuntimeError(s.str());
      }
  }



  /** The stage's points the search reads: the fluid points [0, n_fluid)
   * (owned [0, n_owned), then the halo of other ranks' particles), then the
   * ghosts [n_fluid, x.size()). */
  struct StagePoints
  {
    const std::vector<Vec2> &x; ///< positions [m]
    const std::vector<Vec2> &v; ///< velocities [m/s]
    const std::vector<Real> &R; ///< kernel radii [m]
    std::size_t              n_owned;
    std::size_t              n_fluid;
  };



  /** Where the fluid points are, for a candidate build: one rank (no gids,
   * the storage index is the gid) or several (the gids of the points and
   * the halo's global grid and box). */
  struct PointOwners
  {
    const std::vector<std::uint32_t> *ids = nullptr; ///< particle ids of the owned points
    const std::uint32_t  *owned_gid       = nullptr; ///< several ranks: gids of the owned points
    const std::uint32_t  *point_gid       = nullptr; ///< several ranks: gids of the fluid points
    const CellList::Grid *grid = nullptr;       ///< several ranks: the halo's grid (null: one rank)
    Vec2                  box_lower, box_upper; ///< several ranks: the halo's box
  };



  /**
   * The neighbour search of the fluid (doc/theory/sph.md): Verlet candidates,
   * the fluid pairs with r_ij < R_ij + skin at the positions of their build
   * (exact while no particle has moved by half the skin, or with resolution
   * zones its own skin s_i), rebuilt when they no longer hold; and at every
   * stage the exact neighbours, the candidates within R_ij and the ghosts
   * within R_ij. On several ranks the points are the owned particles and
   * their halo, on the grid one rank would lay (doc/theory/parallel.md,
   * section 2): the lists of one rank.
   */
  class NeighborSearch
  {
  public:
    /** The radii of the case, [@p r_min, @p r_max] over every rank [m];
     * the candidates become invalid. */
    void
    set_radii(Real r_min, Real r_max);

    /** The candidates become invalid (the particles were reordered,
     * distributed or restored). */
    void
    invalidate()
    {
      candidates_valid = false;
    }

    /** Whether candidates were built since the last invalidate(). */
    bool
    has_candidates() const
    {
      return candidates_valid;
    }

    /** Whether the candidates are those of the @p n owned particles. */
    bool
    is_valid(const std::size_t n) const
    {
      return candidates_valid && x_verlet.size() == n;
    }

    /** Whether the candidates are valid and still hold every neighbour (no
     * particle of @p x [0, n) has moved by half the skin, or by its own
     * skin, since the build), on every rank: a collective, called by every
     * rank at every stage. */
    bool
    holds(Communicator &comm, const std::vector<Vec2> &x, std::size_t n) const;

    /** Several ranks: the largest candidate reach of any pair, over every
     * rank: R + skin for one radius; with zones the largest R_i + 2 s_i
     * (the skins of the owned points set here, of the time step @p dt). */
    Real
    reach(Communicator &comm, const StagePoints &p, Real dt, const PointOwners &owners);

    /** The candidates of the fluid points of @p p, their skins of the time
     * step @p dt (zones) and partner radii. */
    void
    build(const StagePoints &p, Real dt, const PointOwners &owners);

    /** As build(), with the skins @p skins of the points (a restore). */
    void
    build_with_skins(const StagePoints &p, std::vector<Real> skins, const PointOwners &owners);

    /** The candidates are those of the owned points at @p x [0, n). */
    void
    set_built_at(const std::vector<Vec2> &x, std::size_t n);

    /** A restore on several ranks with zones: the skins of the build by
     * gid, used by the builds until set again (empty: off). */
    void
    use_skins_by_gid(std::vector<Real> skins)
    {
      restored_skins = std::move(skins);
    }

    /** The cells of the stage's @p ng ghosts @p ghost: on @p grid (several
     * ranks) or their own (@p max_cells at most); cells of R_max, graded
     * cells of R_min with zones. */
    void
    build_ghost_cells(const GhostSet &ghost, std::size_t ng, const CellList::Grid *grid,
                      std::size_t max_cells);

    /**
     * The exact neighbour lists of the stage, block by block on the
     * calling OpenMP team: for each fluid point i its candidates within
     * R_ij, those j < i then those j > i, and for an owned one the ghosts
     * within R_ij that it sees (@p ghost, @p geometry, @p open_ends); then
     * @p visit(i, list, n_list) for each owned i, while its list is in
     * the cache (the fused gradient pass).
     */
    template <bool uniform, class Visit>
    void
    build_lists(const StagePoints &p, const GhostSet &ghost,
                const std::vector<PanelGeometry> &geometry, bool open_ends, const Visit &visit);

    /** The Verlet candidates. */
    const NeighborList &
    candidates() const
    {
      return candidate_list;
    }

    /** The exact neighbours of the stage. */
    const NeighborList &
    neighbors() const
    {
      return neighbor_list;
    }

    /** The positions of the owned points at the last build [m]. */
    const std::vector<Vec2> &
    build_positions() const
    {
      return x_verlet;
    }

    /** Zones: each point's skin s_i at the last build [m]. */
    const std::vector<Real> &
    skins() const
    {
      return verlet_skin_i;
    }

    /** Per owned point, the largest radius among its candidates and itself
     * (zones: the reach of its ghosts) [m]. */
    const std::vector<Real> &
    partner_radii() const
    {
      return partner_radius;
    }

  private:
    /** The skins s_i of the points [@p first, @p last) (zones). */
    void
    set_skins(const StagePoints &p, std::size_t first, std::size_t last, Real dt,
              const PointOwners &owners);

    /** The candidates of the points with the skins set. */
    void
    build_candidates(const StagePoints &p, const PointOwners &owners);

    /** partner_radius of the candidates. */
    void
    set_partner_radius(const StagePoints &p);

    /** The fluid neighbours of point @p i within R_ij, appended to @p list:
     * first those j < i, then those j > i; returns how many are j < i. */
    template <bool uniform>
    std::size_t
    fluid_neighbors(const StagePoints &p, std::size_t i, std::vector<ParticleIndex> &list) const;

    /** The ghosts within R_ij that point @p i sees, appended to @p list in
     * cell order. */
    void
    ghost_neighbors(const StagePoints &p, const GhostSet &ghost,
                    const std::vector<PanelGeometry> &geometry, bool open_ends, std::size_t i,
                    std::vector<ParticleIndex> &list) const;

    Real     radius_min = 0., radius_max = 0.; ///< [m]
    Real     verlet_skin = 0.;                 ///< one radius: the skin [m]
    CellList cells;                            ///< fluid points, at the last candidate build
    CellList ghost_cells;                      ///< ghosts of the stage
    /** Fluid pairs with r_ij < R_ij + verlet_skin at the positions x_verlet;
     * exact while no particle has moved by skin/2. */
    NeighborList      candidate_list;
    NeighborList      neighbor_list; ///< exact neighbours of the stage
    std::vector<Vec2> x_verlet;
    bool              candidates_valid = false;
    /** Zones: each point's skin at the last build [m] and its reach
     * R_i + 2 s_i. */
    std::vector<Real> verlet_skin_i;
    std::vector<Real> verlet_reach;
    std::vector<Real> partner_radius;
    /** A restore on several ranks with zones: the skins of the Verlet
     * build by gid, for its rebuild (empty otherwise). */
    std::vector<Real> restored_skins;
    /** Each thread's blocks of the list sweep, by their times in the
     * earlier stages (fluid/block_passes.h). */
    BlockShares list_shares;
  };



  template <bool uniform>
  inline std::size_t
  NeighborSearch::fluid_neighbors(const StagePoints &p, const std::size_t i,
                                  std::vector<ParticleIndex> &list) const
  {
    // Compact the candidates within R_ij (branch-free), those j < i, then
    // those j > i (the candidates' order).
    const Vec2 *const          X        = p.x.data();
    const Real *const          RR       = p.R.data();
    const Vec2                 xi       = X[i];
    const Real                 Ri       = RR[i];
    const std::size_t          first    = list.size();
    const ParticleIndex *const cb       = candidate_list.begin(i);
    const std::size_t          nc       = candidate_list.end(i) - cb;
    const std::size_t          nc_lower = candidate_list.upper(i) - cb;
    list.resize(first + nc);
    ParticleIndex *out     = list.data() + first;
    std::size_t    m       = 0;
    std::size_t    m_lower = 0;
    for (std::size_t k = 0; k < nc; ++k)
      {
        if (k == nc_lower)
          m_lower = m;
        const ParticleIndex j   = cb[k];
        const Real          Rij = uniform ? Ri : 0.5 * (Ri + RR[j]);
        out[m]                  = j;
        m += (norm_square(xi - X[j]) < Rij * Rij) ? 1 : 0;
      }
    if (nc_lower == nc)
      m_lower = m;
    list.resize(first + m);
    return m_lower;
  }



  inline void
  NeighborSearch::ghost_neighbors(const StagePoints &p, const GhostSet &ghost,
                                  const std::vector<PanelGeometry> &geometry, const bool open_ends,
                                  const std::size_t i, std::vector<ParticleIndex> &list) const
  {
    // In cell order: the ghosts of sorted[k0, k1) within R_ij. A single
    // mirror ghost only for a particle on its panel's side (and over its
    // chain with open ends; corner ghosts: as they are; the point image
    // through a convex joint only for a particle in the joint's outside
    // wedge, as its mother, so that those pairs too come in mirror pairs). A particle up to
    // half its kernel radius beyond a wall's line still sees that wall's
    // ghosts (they push it back: a particle a sliver beyond is put back at
    // the end of the step, one deeper has crossed the wall); one farther
    // beyond is on the other side of a body.
    const std::size_t n = p.n_fluid; // ghosts follow the fluid points
    if (p.x.size() == n)
      return;
    constexpr Real behind      = PanelBoundary::behind_ghost_depth;
    const Vec2     xi          = p.x[i];
    const Real     Ri          = p.R[i];
    const auto     take_ghosts = [&](const std::uint32_t k0, const std::uint32_t k1) {
      for (std::uint32_t k = k0; k < k1; ++k)
        {
          const std::uint32_t g   = ghost_cells.sorted[k];
          const auto          j   = static_cast<ParticleIndex>(n + g);
          const Real          Rij = 0.5 * (Ri + p.R[j]);
          if (!(norm_square(xi - p.x[j]) < Rij * Rij))
            continue;
          const std::int32_t pa = ghost.panel_a[g], pb = ghost.panel_b[g];
          // The ghost of a particle behind the line, on the wet side: for
          // its neighbours, not for itself.
          if (ghost.mother[g] == i && pb < 0 &&
              dot(p.x[j] - geometry[pa].a, geometry[pa].normal) > 0.)
            continue;
          if (pb < 0 ? PanelBoundary::sees_ghost(geometry, pa, xi, behind * Ri, open_ends)
                         : !PanelBoundary::is_point_image(geometry, pa, pb) ||
                         PanelBoundary::in_joint_wedge(geometry, pa, pb, xi))
            list.push_back(j);
        }
    };
    if (ghost_cells.graded())
      {
        ghost_cells.for_each_cell_near(xi, Ri, 1., take_ghosts);
        return;
      }
    int cx, cy;
    ghost_cells.cell_coordinates(xi, cx, cy);
    const int rg = ghost_cells.range;
    for (int jy = std::max(cy - rg, 0); jy <= std::min(cy + rg, ghost_cells.n_y - 1); ++jy)
      {
        const std::size_t row = static_cast<std::size_t>(jy) * ghost_cells.n_x;
        take_ghosts(ghost_cells.cell_start[row + std::max(cx - rg, 0)],
                    ghost_cells.cell_start[row + std::min(cx + rg, ghost_cells.n_x - 1) + 1]);
      }
  }



  template <bool uniform, class Visit>
  void
  NeighborSearch::build_lists(const StagePoints &p, const GhostSet &ghost,
                              const std::vector<PanelGeometry> &geometry, const bool open_ends,
                              const Visit &visit)
  {
    // Several ranks: the halo points (n_fluid > n) get their fluid
    // neighbours too, for the held blocks' pairs, but no ghosts (and no
    // visit: their gradients come from their owners, M2).
    const std::size_t n        = p.n_owned;
    const std::size_t nf       = p.n_fluid;
    const std::size_t n_blocks = (nf + particle_block_size - 1) / particle_block_size;
    neighbor_list.prepare(nf);

    // Each thread's blocks by their times in the earlier stages (BlockShares).
    const auto block_lists = [&](const std::size_t b) {
      // The list is filled in a thread-local vector and copied into the
      // block once: push_back on neighbor_list.block(b) itself writes its
      // vector header, which shares a cache line with the headers of the
      // blocks the other threads fill (false sharing; doc/theory/sph.md
      // section 8).
      thread_local std::vector<ParticleIndex> list;
      list.clear();
      const std::size_t i_end = std::min(nf, (b + 1) * particle_block_size);
      for (std::size_t i = b * particle_block_size; i < i_end; ++i)
        {
          const std::size_t first   = list.size();
          const std::size_t m_lower = fluid_neighbors<uniform>(p, i, list);
          const std::size_t middle  = list.size();
          if (i >= n)
            {
              neighbor_list.set_range(i, static_cast<std::uint32_t>(first),
                                      static_cast<std::uint32_t>(first + m_lower),
                                      static_cast<std::uint32_t>(middle),
                                      static_cast<std::uint32_t>(middle));
              continue;
            }
          ghost_neighbors(p, ghost, geometry, open_ends, i, list);
          neighbor_list.set_range(i, static_cast<std::uint32_t>(first),
                                  static_cast<std::uint32_t>(first + m_lower),
                                  static_cast<std::uint32_t>(middle),
                                  static_cast<std::uint32_t>(list.size()));
          visit(i, list.data() + first, list.size() - first);
        }
      neighbor_list.block(b).assign(list.begin(), list.end());
    };
#pragma omp parallel
    run_share(n_blocks, list_shares, block_lists);
  }
} // namespace fsi::sph

#endif
