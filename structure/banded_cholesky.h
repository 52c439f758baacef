// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file banded_cholesky.h
 * @brief Direct solver for the solid's symmetric positive definite effective
 *        matrices: band Cholesky on a dof numbering along the body's long
 *        axis, with UMFPACK as the fallback for indefinite matrices.
 *
 * The meshes of the paper (4 x 40 cells) have a half-bandwidth of a few tens,
 * where a band factorization costs a fraction of a general sparse LU and its
 * triangular solves need no iterative refinement.
 */
#ifndef FSI_STRUCTURE_BANDED_CHOLESKY_H
#define FSI_STRUCTURE_BANDED_CHOLESKY_H

#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace fsi::structure
{
  class BandedCholesky
  {
  public:
    /** Factorizes @p matrix (symmetric); falls back to UMFPACK if it is not positive definite. */
    void
    factorize(const dealii::SparseMatrix<double> &matrix);

    /** Solves in place. */
    void
    solve(dealii::Vector<double> &rhs) const;

    /** True when the last factorization used the band Cholesky path. */
    bool
    is_banded() const
    {
      return banded;
    }

    unsigned int
    bandwidth() const
    {
      return kd;
    }

  private:
    bool                        banded = false;
    int                         n = 0, kd = 0;
    std::vector<double>         band; ///< L by rows: row i holds L(i, i-kd .. i)
    dealii::SparseDirectUMFPACK fallback;
  };
} // namespace fsi::structure

#endif
