// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file cell_list.h
 * @brief Uniform cell list for the neighbour search with mixed radii, and
 * the blocked neighbour list built from it.
 */
#ifndef FSI_FLUID_CELL_LIST_H
#define FSI_FLUID_CELL_LIST_H

#include "fluid/types.h"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace fsi::sph
{
  /** Fixed number of particles per block: the unit of OpenMP work and of
   * every ordered reduction (sums are formed per block, then added in block
   * order, so that results do not depend on the number of threads). */
  constexpr std::size_t particle_block_size = 256;

  /**
   * A uniform grid of square cells over the bounding box of a point set, with
   * the points counting-sorted by cell (stable, so the order is
   * deterministic). With a cell size of at least max_i R_i / search_range,
   * every pair with r_ij < R_ij = (R_i + R_j)/2 lies within search_range
   * cells in x and y (search_range = 2 with half cells tests about 30 %
   * fewer candidates than 1 with full cells).
   */
  class CellList
  {
  public:
    /** A grid of square cells: cell (0, 0) has its lower corner at origin. */
    struct Grid
    {
      Vec2 origin;
      Real size = 0.;
      int  n_x  = 0;
      int  n_y  = 0;
    };

    /** The grid build() lays over points with the bounding box [lo, hi]:
     * half a cell of margin below, cells of @p cell_size. Ranks that know
     * the global bounding box (a max reduction) lay the same grid. */
    static Grid
    grid_over(const Vec2 &lo, const Vec2 &hi, Real cell_size);

    /** The bounding box of the points [0, n); for none, lo = +max and
     * hi = -max, which a min/max reduction over ranks ignores. */
    static void
    bounding_box(const std::vector<Vec2> &points, std::size_t n, Vec2 &lo, Vec2 &hi);

    /** As build(), on a grid given (a global grid on several ranks: every
     * point must lie in it). */
    void
    build_on(const Grid &grid, const std::vector<Vec2> &points, std::size_t n, int search_range = 1,
             const std::uint32_t *gid = nullptr);

    /**
     * Sort the points [0, n) of @p points into cells of size @p cell_size.
     * Throws RuntimeError if the bounding box would need more than
     * @p max_cells cells (a particle far away from the others). Within a
     * cell the points are in the order of their global indices @p gid (one
     * per point, all distinct), or of their storage indices without: the
     * cells then depend on the global indices only, not on where each point
     * is stored (doc/theory/parallel.md, section 2, condition 2).
     */
    void
    build(const std::vector<Vec2> &points, std::size_t n, Real cell_size, std::size_t max_cells = 0,
          int search_range = 1, const std::uint32_t *gid = nullptr);

    /**
     * The same, for points of very different radii (resolution zones): cells
     * may be smaller than the largest radius, and each cell keeps the largest
     * radius of its points, so that a search visits only the cells that can
     * hold a neighbour (graded()). @p radii has one entry per point.
     */
    void
    build_graded(const std::vector<Vec2> &points, const std::vector<Real> &radii, std::size_t n,
                 Real cell_size, std::size_t max_cells = 0, const std::uint32_t *gid = nullptr);

    /** build_graded() on a given @p grid (the global grid of several ranks,
     * as build_on()). */
    void
    build_graded_on(const Grid &grid, const std::vector<Vec2> &points,
                    const std::vector<Real> &radii, std::size_t n, const std::uint32_t *gid);

    /** Built by build_graded(). */
    bool
    graded() const
    {
      return !cell_max_radius.empty();
    }

    /**
     * Graded lists only: call @p f(k0, k1) for the ranges [k0, k1) of
     * `sorted` of every cell that may hold a point j with
     * |x - x_j| < factor (R + R_j) / 2 (the cell's nearest point is closer
     * than factor (R + its largest radius) / 2), in row-major cell order.
     */
    template <typename F>
    void
    for_each_cell_near(const Vec2 &x, Real R, Real factor, const F &f) const
    {
      int cx, cy;
      cell_coordinates(x, cx, cy);
      const Real reach_max = 0.5 * factor * (R + max_radius);
      const int  K         = static_cast<int>(reach_max / size) + 1;
      const int  jx0 = std::max(cx - K, 0), jx1 = std::min(cx + K, n_x - 1);
      for (int jy = std::max(cy - K, 0); jy <= std::min(cy + K, n_y - 1); ++jy)
        {
          const Real        y0  = origin.y + jy * size;
          const Real        dy  = std::max({y0 - x.y, x.y - (y0 + size), Real(0.)});
          const std::size_t row = static_cast<std::size_t>(jy) * n_x;
          // A row out of reach, or empty over the range (its cells are
          // contiguous in `sorted`), is skipped whole: the same cells are
          // visited, far fewer tested (ghosts: mostly empty cells).
          if (!(dy < reach_max) || cell_start[row + jx0] == cell_start[row + jx1 + 1])
            continue;
          for (int jx = jx0; jx <= jx1; ++jx)
            {
              const std::size_t c = row + jx;
              if (cell_start[c] == cell_start[c + 1])
                continue;
              const Real x0    = origin.x + jx * size;
              const Real dx    = std::max({x0 - x.x, x.x - (x0 + size), Real(0.)});
              const Real reach = 0.5 * factor * (R + cell_max_radius[c]);
              if (dx * dx + dy * dy < reach * reach)
                f(cell_start[c], cell_start[c + 1]);
            }
        }
    }

    /** Cell coordinates of a point, clamped to the grid. */
    void
    cell_coordinates(const Vec2 &x, int &cx, int &cy) const;

    /** Row-major cell index of a point. */
    std::size_t
    cell_index(const Vec2 &x) const;

    /**
     * All indices j != i among the sorted points with
     * |x_i - x_j| < (R_i + R_j)/2 + @p skin, in cell order. @p radii has one
     * entry per point. Appends to @p out. The cell size must be at least
     * (max_i R_i + skin) / range. A graded list (build_graded()) takes a
     * skin relative to each pair's radius instead, @p skin_ratio (the pairs
     * with r_ij < (1 + skin_ratio) R_ij), and visits only the cells that can
     * hold such a pair, in the same cell order.
     */
    void
    find_neighbors(const std::vector<Vec2> &points, const std::vector<Real> &radii, ParticleIndex i,
                   std::vector<ParticleIndex> &out, Real skin = 0., Real skin_ratio = 0.) const;

    int                        range = 1;       ///< cells searched on each side
    int                        n_x   = 0;       ///< cells in x
    int                        n_y   = 0;       ///< cells in y
    Real                       size  = 0.;      ///< cell size [m]
    Vec2                       origin;          ///< lower corner of cell (0, 0)
    std::vector<std::uint32_t> cell_start;      ///< n_x n_y + 1 offsets into sorted
    std::vector<ParticleIndex> sorted;          ///< point indices sorted by cell
    std::vector<Real>          cell_max_radius; ///< graded lists: largest radius per cell
    Real                       max_radius = 0.; ///< graded lists: largest radius

  private:
    /** cell_max_radius and max_radius of the sorted points. */
    void
    set_cell_radii(const std::vector<Real> &radii);
  };



  /** How the points of a NeighborList are told apart: by default by their
   * storage index (fluid = the targets; j is an upper neighbour of i when
   * j > i). */
  struct PointLayout
  {
    const std::uint32_t *gid     = nullptr; ///< global index per point, or nullptr
    std::size_t          n_fluid = 0;       ///< fluid points [0, n_fluid); 0: the targets
  };



  /**
   * Neighbour lists of the target points [0, n_targets) (the fluid
   * particles) among all points of a stage (fluid and ghost particles),
   * stored per block of particle_block_size targets. Built in parallel; the
   * lists are identical for any number of threads. Each list holds first the
   * neighbours j < n_targets (fluid), then the others (ghosts):
   * [begin(i), split(i)) and [split(i), end(i)). The fluid part holds first
   * the neighbours j < i, then those j > i, [upper(i), split(i)) (the half
   * list of the symmetric interaction sweep); each part in cell order.
   *
   * On several ranks (doc/theory/parallel.md) "fluid" and "lower/upper" are
   * told by a PointLayout instead of by storage indices: fluid points are
   * [0, n_fluid) (owned targets first, then the halo), and j is an upper
   * neighbour of i when gid_j > gid_i. With the cells built from the same
   * gids, the lists are then the same pairs in the same order however the
   * points are stored.
   */
  class NeighborList
  {
  public:
    /** Build from a cell list over @p points with radii @p radii: the pairs
     * with r_ij < R_ij + @p skin (a Verlet list for @p skin > 0). */
    void
    build(const CellList &cells, const std::vector<Vec2> &points, const std::vector<Real> &radii,
          std::size_t n_targets, Real skin = 0., Real skin_ratio = 0.,
          const PointLayout &layout = PointLayout());

    /** First neighbour of target i. */
    const ParticleIndex *
    begin(const std::size_t i) const
    {
      return blocks[i / particle_block_size].data() + first[i];
    }

    /** First fluid neighbour j > i of target i. */
    const ParticleIndex *
    upper(const std::size_t i) const
    {
      return blocks[i / particle_block_size].data() + upper_first[i];
    }

    /** First neighbour of target i that is not a target (a ghost). */
    const ParticleIndex *
    split(const std::size_t i) const
    {
      return blocks[i / particle_block_size].data() + middle[i];
    }

    /** One past the last neighbour of target i. */
    const ParticleIndex *
    end(const std::size_t i) const
    {
      return blocks[i / particle_block_size].data() + last[i];
    }

    /** Total number of ordered pairs (i, j) with r_ij < R_ij. */
    std::size_t
    n_pairs() const;

    /** @name Filling the lists from a fused sweep (see Solver::gradient_sweep):
     * prepare(n), then per block b: block(b).clear(), and for every target i
     * of the block set_range(i, first, upper, split, last) with offsets into
     * block(b). */
    ///@{
    void
    prepare(std::size_t n_targets);

    std::vector<ParticleIndex> &
    block(const std::size_t b)
    {
      return blocks[b];
    }

    void
    set_range(const std::size_t i, const std::uint32_t begin_offset,
              const std::uint32_t upper_offset, const std::uint32_t split_offset,
              const std::uint32_t end_offset)
    {
      first[i]       = begin_offset;
      upper_first[i] = upper_offset;
      middle[i]      = split_offset;
      last[i]        = end_offset;
    }
    ///@}

  private:
    std::vector<std::vector<ParticleIndex>> blocks;
    std::vector<std::uint32_t>              first;       ///< offset of i in its block
    std::vector<std::uint32_t>              upper_first; ///< first fluid j > i
    std::vector<std::uint32_t>              middle;      ///< first ghost, in its block
    std::vector<std::uint32_t>              last;        ///< one past, in its block
  };
} // namespace fsi::sph

#endif
