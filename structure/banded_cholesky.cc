// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file banded_cholesky.cc
 * @brief Band Cholesky through LAPACK.
 */
#include "structure/banded_cholesky.h"

#include <algorithm>
#include <cstdlib>

extern "C"
{
  void dpbtrf_(const char *uplo, const int *n, const int *kd, double *ab, const int *ldab, int *info);
  void dpbtrs_(const char *uplo, const int *n, const int *kd, const int *nrhs, const double *ab,
               const int *ldab, double *b, const int *ldb, int *info);
}

namespace fsi::structure
{
  void
  BandedCholesky::factorize(const dealii::SparseMatrix<double> &matrix)
  {
    n  = matrix.m();
    kd = 0;
    for (int i = 0; i < n; ++i)
      for (auto e = matrix.begin(i); e != matrix.end(i); ++e)
        if (e->value() != 0.)
          kd = std::max(kd, std::abs(static_cast<int>(e->column()) - i));
    // A band wider than a quarter of the matrix gains nothing over a sparse LU.
    banded = kd < n / 4 + 1;
    if (banded)
      {
        const int ld = kd + 1;
        band.assign(static_cast<std::size_t>(ld) * n, 0.);
        for (int i = 0; i < n; ++i)
          for (auto e = matrix.begin(i); e != matrix.end(i); ++e)
            {
              const int j = e->column();
              if (j >= i)   // upper triangle: ab(kd + i - j, j) = a(i, j)
                band[static_cast<std::size_t>(j) * ld + kd + i - j] = e->value();
            }
        int info = 0;
        dpbtrf_("U", &n, &kd, band.data(), &ld, &info);
        banded = info == 0;
      }
    if (!banded)
      fallback.initialize(matrix);
  }



  void
  BandedCholesky::solve(dealii::Vector<double> &rhs) const
  {
    if (!banded)
      {
        fallback.solve(rhs);
        return;
      }
    const int ld = kd + 1, nrhs = 1;
    int       info = 0;
    dpbtrs_("U", &n, &kd, &nrhs, band.data(), &ld, rhs.begin(), &n, &info);
  }
} // namespace fsi::structure
