// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file decomposition.h
 * @brief Recursive coordinate bisection of the particles into subdomains
 * (the MPI decomposition of issue 18, doc/theory/parallel.md), with the halo
 * each subdomain needs.
 */
#ifndef FSI_FLUID_DECOMPOSITION_H
#define FSI_FLUID_DECOMPOSITION_H

#include "fluid/types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fsi::sph
{
  /**
   * A partition of the plane into @p n_parts boxes by recursive coordinate
   * bisection: the points of a box are cut across the longer side of their
   * extent at the weighted median, so that the two sides hold weights in
   * the proportion of the parts they get (n/2 and n - n/2; any n >= 1, not
   * only powers of two). The weight of a particle is its cost, e.g. its
   * number of pairs, so that resolution zones (many small, cheap particles
   * and few large ones) balance by work, not by count.
   *
   * The cuts depend only on the points, their weights and n_parts (ties in
   * a coordinate are broken by the index), and each cut lies halfway between
   * two distinct coordinates, so that no point is on a boundary. The boxes
   * cover the whole plane: the outer ones extend to infinity.
   */
  class Decomposition
  {
  public:
    /** A box [lo, hi) of the partition (infinite sides are +-inf). */
    struct Box
    {
      Vec2 lo, hi;
    };

    /** The bisection of points [0, x.size()) with weights @p w (w.size() ==
     * x.size(), each >= 0) into @p n_parts >= 1 parts. */
    static Decomposition
    bisect(const std::vector<Vec2> &x, const std::vector<Real> &w, unsigned int n_parts);

    unsigned int
    n_parts() const
    {
      return static_cast<unsigned int>(boxes.size());
    }

    /** The box of part @p p. */
    const Box &
    box(const unsigned int p) const
    {
      return boxes[p];
    }

    /** The part whose box holds @p x. */
    unsigned int
    owner(const Vec2 &x) const;

    /** The owner of each of @p x. */
    std::vector<unsigned int>
    owners(const std::vector<Vec2> &x) const;

    /**
     * The halo of part @p p: the indices (ascending) of the points of @p x
     * owned by other parts and closer than @p reach to box p. With @p reach
     * = max R_ij (plus the Verlet skin), every pair of the SPH sum between a
     * point of p and one outside p has its outside point in p's halo.
     */
    std::vector<std::size_t>
    halo(unsigned int p, const std::vector<Vec2> &x, Real reach) const;

    /** The largest part's weight over the mean part weight (1 = balanced). */
    Real
    imbalance(const std::vector<Vec2> &x, const std::vector<Real> &w) const;

  private:
    /** A node of the bisection tree: a cut (axis 0 = x, 1 = y) with the
     * nodes below and above it, or a leaf (part >= 0). */
    struct Node
    {
      int          axis  = -1;
      Real         cut   = 0.;
      std::int32_t below = -1, above = -1;
      std::int32_t part = -1;
    };

    std::int32_t
    build(const std::vector<Vec2> &x, const std::vector<Real> &w, std::vector<std::size_t> &ids,
          std::size_t begin, std::size_t end, unsigned int n_parts, const Box &region);

    std::vector<Node> nodes;
    std::vector<Box>  boxes;
  };
} // namespace fsi::sph

#endif
