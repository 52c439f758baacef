// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file static_condensation.cc
 * @brief condense_pressure: eq. (13) of doc/theory/solid.md.
 */
#include "structure/static_condensation.h"

#include <deal.II/base/exceptions.h>

namespace fsi::structure
{
  void
  condense_pressure(const dealii::FullMatrix<double> &Kup, const dealii::FullMatrix<double> &Minv,
                    const dealii::FullMatrix<double> &KJJ, dealii::FullMatrix<double> &T,
                    dealii::FullMatrix<double> &K)
  {
    const unsigned int n = Kup.m(), m = Kup.n();
    AssertThrow(m <= 6, dealii::ExcMessage("element pressure space too large"));
    // MKM = M^-1 KJJ M^-1
    double MKM[6][6], tmp[6][6];
    for (unsigned int a = 0; a < m; ++a)
      for (unsigned int b = 0; b < m; ++b)
        {
          tmp[a][b] = 0.;
          for (unsigned int c = 0; c < m; ++c)
            tmp[a][b] += Minv(a, c) * KJJ(c, b);
        }
    for (unsigned int a = 0; a < m; ++a)
      for (unsigned int b = 0; b < m; ++b)
        {
          MKM[a][b] = 0.;
          for (unsigned int c = 0; c < m; ++c)
            MKM[a][b] += tmp[a][c] * Minv(c, b);
        }
    // T = Kup MKM, K += T Kup^T
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int b = 0; b < m; ++b)
        {
          T(i, b) = 0.;
          for (unsigned int c = 0; c < m; ++c)
            T(i, b) += Kup(i, c) * MKM[c][b];
        }
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        {
          double sum = 0.;
          for (unsigned int b = 0; b < m; ++b)
            sum += T(i, b) * Kup(j, b);
          K(i, j) += sum;
        }
  }



  void
  condense_pressure_full_matrix(const dealii::FullMatrix<double> &Kup,
                                const dealii::FullMatrix<double> &Minv,
                                const dealii::FullMatrix<double> &KJJ,
                                dealii::FullMatrix<double>       &K)
  {
    dealii::FullMatrix<double> MKM(Kup.n(), Kup.n());
    MKM.triple_product(KJJ, Minv, Minv);          // M^-1 KJJ M^-1
    K.triple_product(MKM, Kup, Kup, false, true); // K += Kup MKM Kup^T
  }
} // namespace fsi::structure
