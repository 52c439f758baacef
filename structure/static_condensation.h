// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file static_condensation.h
 * @brief The element pressure of the three-field form condensed out of the
 *        element tangent: K += Kup M^-1 KJJ M^-1 Kup^T (doc/theory/solid.md
 *        eq. (13)).
 */
#ifndef FSI_STRUCTURE_STATIC_CONDENSATION_H
#define FSI_STRUCTURE_STATIC_CONDENSATION_H

#include <deal.II/lac/full_matrix.h>

namespace fsi::structure
{
  /**
   * K += Kup M^-1 KJJ M^-1 Kup^T for an element with K of n x n, Kup of
   * n x m, M^-1 = @p Minv and @p KJJ of m x m, m <= 6 pressure modes. Small
   * dense products by hand (bench/condensation: against deal.II's
   * FullMatrix products, which call BLAS above 300 multiplications, see
   * doc/theory/solid.md). @p T is scratch of n x m.
   */
  void
  condense_pressure(const dealii::FullMatrix<double> &Kup, const dealii::FullMatrix<double> &Minv,
                    const dealii::FullMatrix<double> &KJJ, dealii::FullMatrix<double> &T,
                    dealii::FullMatrix<double> &K);

  /** The same with deal.II's FullMatrix::triple_product (the reference of
   * the unit test and the bench). */
  void
  condense_pressure_full_matrix(const dealii::FullMatrix<double> &Kup,
                                const dealii::FullMatrix<double> &Minv,
                                const dealii::FullMatrix<double> &KJJ,
                                dealii::FullMatrix<double>       &K);
} // namespace fsi::structure

#endif
