// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file condensation.cc
 * @brief Benchmark: the condensation of the element pressure (eq. (13) of
 *        doc/theory/solid.md) with deal.II's FullMatrix::triple_product (the
 *        solid's) against the hand loops it replaced, per element, for the
 *        element sizes of Q1, Q2 and Q3 (8 x 1, 18 x 3, 32 x 6).
 *
 * Usage: condensation [--repeats N]
 */
#include "structure/static_condensation.h"

#include <deal.II/lac/full_matrix.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

using dealii::FullMatrix;

namespace
{
  /** The hand loops the solid used until 2026-12-17. */
  void
  condense_by_hand(const FullMatrix<double> &Kup, const FullMatrix<double> &Minv,
                   const FullMatrix<double> &KJJ, FullMatrix<double> &T, FullMatrix<double> &K)
  {
    const unsigned int n = Kup.m(), m = Kup.n();
    double             MKM[6][6], tmp[6][6];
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
} // namespace

int
main(int argc, char **argv)
{
  unsigned int repeats = 200000;
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], "--repeats") == 0 && k + 1 < argc)
      repeats = static_cast<unsigned int>(std::atoi(argv[++k]));
  std::mt19937                           rng(3);
  std::uniform_real_distribution<double> value(-1., 1.);
  for (const auto &[n, m] : {std::pair{8u, 1u}, std::pair{18u, 3u}, std::pair{32u, 6u}})
    {
      FullMatrix<double> Kup(n, m), Minv(m, m), KJJ(m, m), K(n, n), T(n, m), MKM_scratch(m, m);
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < m; ++j)
          Kup(i, j) = value(rng);
      for (unsigned int i = 0; i < m; ++i)
        {
          Minv(i, i) = 1. + value(rng) * 0.1;
          KJJ(i, i)  = 1. + value(rng) * 0.1;
        }
      double seconds[2];
      for (int variant = 0; variant < 2; ++variant)
        {
          K             = 0.;
          const auto t0 = std::chrono::steady_clock::now();
          for (unsigned int r = 0; r < repeats; ++r)
            if (variant == 0)
              condense_by_hand(Kup, Minv, KJJ, T, K);
            else
              fsi::structure::condense_pressure(Kup, Minv, KJJ, MKM_scratch, K);
          seconds[variant] =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          if (K(0, 0) == 12345.) // keep the work
            std::puts("");
        }
      std::printf("case=condensation n=%u m=%u repeats=%u ns_per_element_hand=%.1f "
                  "ns_per_element_triple_product=%.1f\n",
                  n, m, repeats, 1e9 * seconds[0] / repeats, 1e9 * seconds[1] / repeats);
    }
}
