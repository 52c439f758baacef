// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file test_static_condensation.cc
 * @brief The condensation of the element pressure (FullMatrix::triple_product)
 *        against the sums written out, on random element blocks of the sizes
 *        the solid uses (Q1: 8 x 1, Q2: 18 x 3, Q3: 32 x 6), and its
 *        symmetry and sign.
 */
#include "structure/static_condensation.h"

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fsi::structure;
using dealii::FullMatrix;

namespace
{
  FullMatrix<double>
  random_matrix(const unsigned int m, const unsigned int n, std::mt19937 &rng)
  {
    std::uniform_real_distribution<double> value(-1., 1.);
    FullMatrix<double>                     A(m, n);
    for (unsigned int i = 0; i < m; ++i)
      for (unsigned int j = 0; j < n; ++j)
        A(i, j) = value(rng);
    return A;
  }

  /** A random symmetric positive definite m x m matrix. */
  FullMatrix<double>
  random_spd(const unsigned int m, std::mt19937 &rng)
  {
    const FullMatrix<double> B = random_matrix(m, m, rng);
    FullMatrix<double>       S(m, m);
    B.Tmmult(S, B);
    for (unsigned int i = 0; i < m; ++i)
      S(i, i) += m;
    return S;
  }

  /** K + Kup M^-1 KJJ M^-1 Kup^T, every sum written out. */
  FullMatrix<double>
  condensed_by_sums(const FullMatrix<double> &Kup, const FullMatrix<double> &Minv,
                    const FullMatrix<double> &KJJ, const FullMatrix<double> &K)
  {
    const unsigned int n = Kup.m(), m = Kup.n();
    FullMatrix<double> result(K);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        for (unsigned int a = 0; a < m; ++a)
          for (unsigned int b = 0; b < m; ++b)
            for (unsigned int c = 0; c < m; ++c)
              for (unsigned int d = 0; d < m; ++d)
                result(i, j) += Kup(i, a) * Minv(a, b) * KJJ(b, c) * Minv(c, d) * Kup(j, d);
    return result;
  }
} // namespace



TEST(StaticCondensation, EqualsTheSumsWrittenOut)
{
  std::mt19937 rng(7);
  for (const auto &[n, m] : {std::pair{8u, 1u}, std::pair{18u, 3u}, std::pair{32u, 6u}})
    {
      const FullMatrix<double> Kup = random_matrix(n, m, rng);
      FullMatrix<double>       Minv(m, m);
      Minv.invert(random_spd(m, rng));
      const FullMatrix<double> KJJ = random_spd(m, rng);
      const FullMatrix<double> K0  = random_matrix(n, n, rng);

      FullMatrix<double> condensed(K0);
      FullMatrix<double> MKM_scratch;
      condense_pressure(Kup, Minv, KJJ, MKM_scratch, condensed);
      const FullMatrix<double> reference = condensed_by_sums(Kup, Minv, KJJ, K0);
      double                   scale = 0., error = 0.;
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < n; ++j)
          {
            scale = std::max(scale, std::abs(reference(i, j) - K0(i, j)));
            error = std::max(error, std::abs(condensed(i, j) - reference(i, j)));
          }
      EXPECT_GT(scale, 0.1) << n << " x " << m; // the condensed part is not empty
      EXPECT_LE(error, 1e-13 * scale) << n << " x " << m;
    }
}



TEST(StaticCondensation, CondensedPartIsSymmetricPositive)
{
  // Kup MKM Kup^T with MKM SPD: symmetric and x^T (K - K0) x >= 0.
  std::mt19937             rng(11);
  const unsigned int       n = 18, m = 3;
  const FullMatrix<double> Kup = random_matrix(n, m, rng);
  FullMatrix<double>       Minv(m, m);
  Minv.invert(random_spd(m, rng));
  const FullMatrix<double> KJJ = random_spd(m, rng);
  FullMatrix<double>       K(n, n);
  FullMatrix<double>       MKM_scratch;
  condense_pressure(Kup, Minv, KJJ, MKM_scratch, K);
  for (unsigned int i = 0; i < n; ++i)
    for (unsigned int j = 0; j < n; ++j)
      EXPECT_NEAR(K(i, j), K(j, i), 1e-13 * std::abs(K(i, i)));
  std::uniform_real_distribution<double> value(-1., 1.);
  for (unsigned int trial = 0; trial < 20; ++trial)
    {
      dealii::Vector<double> x(n), Kx(n);
      for (unsigned int i = 0; i < n; ++i)
        x[i] = value(rng);
      K.vmult(Kx, x);
      EXPECT_GE(x * Kx, -1e-12);
    }
}
