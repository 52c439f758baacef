// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file test_banded_cholesky.cc
 * @brief The hand-written band Cholesky against UMFPACK on random banded
 *        matrices: the same solutions for SPD matrices, the fallback for
 *        indefinite ones.
 */
#include "structure/banded_cholesky.h"

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace fsi::structure;
using namespace dealii;

namespace
{
  /** A random symmetric matrix of size @p n and half-bandwidth @p kd, with
   * the diagonal @p shift times the largest row sum of the off-diagonal
   * magnitudes (at least 1) (shift > 1: diagonally dominant, hence SPD;
   * shift < 0: indefinite). Some entries inside the band are left out, so
   * that the band is not full. */
  struct BandedCase
  {
    SparsityPattern      pattern;
    SparseMatrix<double> matrix;

    BandedCase(const unsigned int n, const unsigned int kd, const double shift,
               const unsigned int seed)
    {
      std::mt19937                                              rng(seed);
      std::uniform_real_distribution<double>                    value(-1., 1.);
      std::bernoulli_distribution                               keep(0.7);
      DynamicSparsityPattern                                    dsp(n, n);
      std::vector<std::vector<std::pair<unsigned int, double>>> upper(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          dsp.add(i, i);
          for (unsigned int j = i + 1; j <= std::min(n - 1, i + kd); ++j)
            if (j == i + kd || keep(rng)) // the outermost diagonal is always there
              {
                dsp.add(i, j);
                dsp.add(j, i);
                upper[i].emplace_back(j, value(rng));
              }
        }
      pattern.copy_from(dsp);
      matrix.reinit(pattern);
      std::vector<double> row_sum(n, 0.);
      for (unsigned int i = 0; i < n; ++i)
        for (const auto &[j, a] : upper[i])
          {
            matrix.set(i, j, a);
            matrix.set(j, i, a);
            row_sum[i] += std::abs(a);
            row_sum[j] += std::abs(a);
          }
      const double largest = std::max(1., *std::max_element(row_sum.begin(), row_sum.end()));
      for (unsigned int i = 0; i < n; ++i)
        matrix.set(i, i, shift * largest * (1. + 0.5 * std::abs(value(rng))));
    }
  };

  Vector<double>
  random_vector(const unsigned int n, const unsigned int seed)
  {
    std::mt19937                           rng(seed);
    std::uniform_real_distribution<double> value(-1., 1.);
    Vector<double>                         v(n);
    for (auto &x : v)
      x = value(rng);
    return v;
  }
} // namespace

// SPD band matrices of the size and bandwidth of the solid's meshes (1458
// dofs, half-bandwidth 41 for the 4 x 40 Q2 plate) and of small extremes:
// the band path is taken, finds the bandwidth, and solves as UMFPACK does.
// A band wider than a quarter of the matrix goes to UMFPACK (the band would
// gain nothing), with the same solution.
TEST(BandedCholesky, SolvesSpdBandMatricesAsUmfpackDoes)
{
  unsigned int seed = 1;
  for (const auto &[n, kd] : {std::pair{1u, 0u},
                              {7u, 1u},
                              {50u, 6u},
                              {400u, 30u},
                              {1458u, 41u},
                              {1458u, 120u},
                              {300u, 299u}})
    {
      const BandedCase c(n, kd, 1.2, seed++);
      BandedCholesky   band;
      band.factorize(c.matrix);
      EXPECT_EQ(band.is_banded(), kd < n / 4 + 1) << n << " x " << n << ", kd = " << kd;
      EXPECT_EQ(band.bandwidth(), kd) << n << " x " << n;

      SparseDirectUMFPACK umfpack;
      umfpack.initialize(c.matrix);
      const Vector<double> b      = random_vector(n, seed++);
      Vector<double>       x_band = b, x_lu = b;
      band.solve(x_band);
      umfpack.solve(x_lu);
      Vector<double> diff = x_band;
      diff -= x_lu;
      EXPECT_LT(diff.linfty_norm(), 1e-12 * x_lu.linfty_norm())
        << n << " x " << n << ", kd = " << kd;

      // And it is a solution: |A x - b| at round-off.
      Vector<double> r(n);
      c.matrix.vmult(r, x_band);
      r -= b;
      EXPECT_LT(r.linfty_norm(), 1e-12 * b.linfty_norm()) << n << " x " << n;
    }
}

// An indefinite matrix (negative diagonal): the band factorization fails and
// UMFPACK takes over, with the same solution as UMFPACK alone.
TEST(BandedCholesky, FallsBackToUmfpackForIndefiniteMatrices)
{
  const unsigned int n = 200;
  const BandedCase   c(n, 12, -1.5, 7);
  BandedCholesky     band;
  band.factorize(c.matrix);
  EXPECT_FALSE(band.is_banded());

  SparseDirectUMFPACK umfpack;
  umfpack.initialize(c.matrix);
  const Vector<double> b      = random_vector(n, 8);
  Vector<double>       x_band = b, x_lu = b;
  band.solve(x_band);
  umfpack.solve(x_lu);
  Vector<double> diff = x_band;
  diff -= x_lu;
  EXPECT_LT(diff.linfty_norm(), 1e-12 * x_lu.linfty_norm());
}

// Refactorizing with another matrix replaces the factors (the solid
// refactorizes when dt or the tangent changes).
TEST(BandedCholesky, RefactorizationReplacesTheFactors)
{
  const BandedCase a(100, 5, 1.5, 11), b(100, 9, 2.0, 12);
  BandedCholesky   band;
  band.factorize(a.matrix);
  band.factorize(b.matrix);
  EXPECT_EQ(band.bandwidth(), 9u);
  const Vector<double> rhs = random_vector(100, 13);
  Vector<double>       x   = rhs, r(100);
  band.solve(x);
  b.matrix.vmult(r, x);
  r -= rhs;
  EXPECT_LT(r.linfty_norm(), 1e-12 * rhs.linfty_norm());
}
