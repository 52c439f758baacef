// SPDX-License-Identifier: LGPL-2.1-or-later
// ExactSum: the exact sum of doubles rounded once, the same bits for any
// order and any splitting into merged parts (doc/theory/parallel.md, 5.2).
#include "fluid/exact_sum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using fsi::sph::ExactSum;

namespace
{
  double
  sum_of(const std::vector<double> &terms)
  {
    ExactSum s;
    for (const double t : terms)
      s.add(t);
    return s.value();
  }

  bool
  same_bits(const double a, const double b)
  {
    return std::memcmp(&a, &b, sizeof a) == 0;
  }

  /** Terms over many binades and both signs, with heavy cancellation. */
  std::vector<double>
  random_terms(std::mt19937_64 &rng, const std::size_t n)
  {
    std::uniform_real_distribution<double> mantissa(-1., 1.);
    std::uniform_int_distribution<int>     exponent(-60, 60);
    std::vector<double>                    t(n);
    for (auto &x : t)
      x = std::ldexp(mantissa(rng), exponent(rng));
    return t;
  }
} // namespace

TEST(ExactSum, IsExactWhereTheFloatingPointSumIsNot)
{
  EXPECT_EQ(sum_of({1e300, 1., -1e300}), 1.);
  EXPECT_EQ(sum_of({1., 1e-300, -1.}), 1e-300);
  // 0.1 + 0.2 - 0.3 in exact arithmetic of the three doubles: 2^-55
  // (left to right in double: 5.55e-17).
  EXPECT_EQ(sum_of({0.1, 0.2, -0.3}), std::ldexp(1., -55));
  EXPECT_EQ(sum_of({-0.3, 0.2, 0.1}), std::ldexp(1., -55));
  EXPECT_EQ(sum_of({}), 0.);
  EXPECT_EQ(sum_of({3.5, -3.5}), 0.);
  EXPECT_FALSE(std::signbit(sum_of({-0., -0.})));
  EXPECT_EQ(sum_of({-2.5, 1.}), -1.5);
  // The largest double, and twice it (overflow), and back.
  const double big = std::numeric_limits<double>::max();
  EXPECT_EQ(sum_of({big}), big);
  EXPECT_EQ(sum_of({big, big}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(sum_of({big, big, -big}), big);
  EXPECT_EQ(sum_of({-big, -big}), -std::numeric_limits<double>::infinity());
}

TEST(ExactSum, AddsSubnormalsExactly)
{
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(sum_of({tiny}), tiny);
  EXPECT_EQ(sum_of({tiny, tiny, tiny}), 3. * tiny);
  const double min_normal = std::numeric_limits<double>::min();
  EXPECT_EQ(sum_of({min_normal, -tiny}), min_normal - tiny);
  EXPECT_EQ(sum_of({min_normal, tiny, -min_normal}), tiny);
}

TEST(ExactSum, RoundsOnceToNearestEven)
{
  // 1 + 2^-53 is a tie between 1 and 1 + 2^-52: to even, 1.
  EXPECT_EQ(sum_of({1., std::ldexp(1., -53)}), 1.);
  // A hair above the tie rounds up, however far below the hair lies.
  EXPECT_EQ(sum_of({1., std::ldexp(1., -53), std::ldexp(1., -200)}), 1. + std::ldexp(1., -52));
  // And a hair below rounds down.
  EXPECT_EQ(sum_of({1., std::ldexp(1., -53), -std::ldexp(1., -200)}), 1.);
  // 1 + 2^-52 + 2^-53 is a tie between odd and even: up to 1 + 2^-51.
  EXPECT_EQ(sum_of({1., std::ldexp(1., -52), std::ldexp(1., -53)}), 1. + std::ldexp(1., -51));
  // Negative sums round symmetrically.
  EXPECT_EQ(sum_of({-1., -std::ldexp(1., -53), -std::ldexp(1., -200)}),
            -(1. + std::ldexp(1., -52)));
}

TEST(ExactSum, AgreesWithALongDoubleSumOfFewBinades)
{
  // Integers below 2^40: every partial sum of up to 2^20 of them is exact in
  // double, so the plain sum is the reference.
  std::mt19937_64                             rng(3);
  std::uniform_int_distribution<std::int64_t> integer(-(std::int64_t(1) << 40), std::int64_t(1)
                                                                                  << 40);
  ExactSum                                    s;
  double                                      plain = 0.;
  for (int k = 0; k < 100000; ++k)
    {
      const double x = static_cast<double>(integer(rng)) * 0.125;
      s.add(x);
      plain += x;
    }
  EXPECT_EQ(s.value(), plain);
}

TEST(ExactSum, TheSameBitsForAnyOrderAndAnySplitting)
{
  std::mt19937_64           rng(17);
  const std::vector<double> terms = random_terms(rng, 5000);
  const double              ref   = sum_of(terms);
  // Not the naive sum: the test would not tell orders apart otherwise.
  double naive = 0.;
  for (const double t : terms)
    naive += t;
  std::vector<double> shuffled      = terms;
  bool                naive_differs = false;
  for (int trial = 0; trial < 100; ++trial)
    {
      std::shuffle(shuffled.begin(), shuffled.end(), rng);
      // Split into a random number of parts, each summed on its own, then
      // merged in a random order.
      const std::size_t                          n_parts = 1 + rng() % 8;
      std::vector<ExactSum>                      parts(n_parts);
      std::uniform_int_distribution<std::size_t> which(0, n_parts - 1);
      double                                     naive_shuffled = 0.;
      for (const double t : shuffled)
        {
          parts[which(rng)].add(t);
          naive_shuffled += t;
        }
      naive_differs = naive_differs || naive_shuffled != naive;
      std::vector<std::size_t> order(n_parts);
      for (std::size_t p = 0; p < n_parts; ++p)
        order[p] = p;
      std::shuffle(order.begin(), order.end(), rng);
      ExactSum total;
      for (const std::size_t p : order)
        total.merge(parts[p]);
      ASSERT_TRUE(same_bits(total.value(), ref)) << "trial " << trial;
    }
  EXPECT_TRUE(naive_differs); // the terms are hard enough to sum
}

TEST(ExactSum, MergeIsAssociative)
{
  std::mt19937_64 rng(5);
  ExactSum        a, b, c;
  for (const double t : random_terms(rng, 300))
    a.add(t);
  for (const double t : random_terms(rng, 200))
    b.add(t);
  for (const double t : random_terms(rng, 100))
    c.add(t);
  ExactSum ab = a; // (a + b) + c
  ab.merge(b);
  ab.merge(c);
  ExactSum bc = b; // a + (b + c)
  bc.merge(c);
  ExactSum a_bc = a;
  a_bc.merge(bc);
  EXPECT_TRUE(same_bits(ab.value(), a_bc.value()));
  ExactSum cleared = ab;
  cleared.clear();
  EXPECT_EQ(cleared.value(), 0.);
}

TEST(ExactSum, MoreAdditionsThanTheWordsHoldWithoutACarryPass)
{
  // 2^31 + 2^20 additions of (2^32 - 1) 2^14 = (2^32 - 1) 2^(32 x 34 - 1074),
  // the digit 2^32 - 1 of word 34: that word would pass 2^63 without the
  // carry pass every 2^30 additions.
  ExactSum            s;
  const double        x = 4294967295. * 16384.;
  const std::uint64_t n = (std::uint64_t(1) << 31) + (std::uint64_t(1) << 20);
  for (std::uint64_t k = 0; k < n; ++k)
    s.add(x);
  // n x < 2^64 exactly in integers, rounded once by the conversion.
  EXPECT_EQ(s.value(), static_cast<double>(n * 4294967295u) * 16384.);
}



TEST(ExactSum, InfinitiesAndNaNFollowIEEE)
{
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(sum_of({1., inf, -5.}), inf);
  EXPECT_EQ(sum_of({-inf, 1e308, 1e308}), -inf);
  EXPECT_TRUE(std::isnan(sum_of({inf, -inf})));
  EXPECT_TRUE(std::isnan(sum_of({1., std::numeric_limits<double>::quiet_NaN()})));
  ExactSum a, b;
  a.add(inf);
  b.add(2.);
  b.merge(a);
  EXPECT_EQ(b.value(), inf);
}
