// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file exact_sum.h
 * @brief A sum of doubles that does not depend on the order of its terms:
 * Kulisch's long accumulator (doc/theory/parallel.md, section 5.2).
 */
#ifndef FSI_FLUID_EXACT_SUM_H
#define FSI_FLUID_EXACT_SUM_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace fsi::sph
{
  /**
   * The exact sum of any number of doubles, rounded once (to nearest, ties
   * to even) when it is read.
   *
   * Every finite double is an integer multiple of 2^-1074, so a sum of
   * doubles is an integer in those units, less than 2^2098 in magnitude. It
   * is kept in 66 signed 64-bit words, word k standing for 2^(32 k - 1074)
   * and holding a 32-bit digit in its low half; the high half is headroom
   * for carries, propagated every 2^30 additions. Integer addition is
   * associative and commutative: the words, and so value(), are the same
   * for any order of add() and merge(), that is for any number of threads
   * (and, later, of MPI ranks) and any way of splitting the terms. value()
   * is the correctly rounded sum, within half an ulp of the exact one.
   *
   * Infinities and NaN follow IEEE: value() is NaN if a NaN was added or
   * both infinities, else the infinity that was added, else the (rounded)
   * finite sum, which overflows to an infinity beyond the largest double.
   * A zero result is +0.
   */
  class ExactSum
  {
    // GCC's 128-bit integer (__extension__: no -Wpedantic warning).
    __extension__ typedef unsigned __int128 u128;

  public:
    /** Adds @p x exactly. */
    void
    add(const double x)
    {
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      const unsigned biased = static_cast<unsigned>(bits >> 52) & 0x7ffu;
      if (biased == 0x7ffu) // infinity or NaN
        {
          nonfinite |= (bits & ((std::uint64_t(1) << 52) - 1))
                         ? nan_bit
                         : ((bits >> 63) ? minus_inf_bit : plus_inf_bit);
          return;
        }
      // x = mantissa 2^(position - 1074), position >= 0 (zero adds nothing).
      const std::uint64_t normal   = biased != 0;
      const std::uint64_t mantissa = (bits & ((std::uint64_t(1) << 52) - 1)) | (normal << 52);
      const unsigned      position = biased - static_cast<unsigned>(normal);
      const u128          wide     = static_cast<u128>(mantissa) << (position & 31u);
      // Negation without a branch: (d ^ s) - s with s = 0 or -1.
      const auto          s     = -static_cast<std::int64_t>(bits >> 63);
      constexpr auto      digit = std::uint64_t(0xffffffffu);
      std::int64_t *const w     = words.data() + (position >> 5);
      w[0] += (static_cast<std::int64_t>(static_cast<std::uint64_t>(wide) & digit) ^ s) - s;
      w[1] += (static_cast<std::int64_t>(static_cast<std::uint64_t>(wide >> 32) & digit) ^ s) - s;
      w[2] += (static_cast<std::int64_t>(static_cast<std::uint64_t>(wide >> 64)) ^ s) - s;
      if (++pending == max_pending)
        normalize();
    }

    /** Adds the terms of @p other (exactly). */
    void
    merge(const ExactSum &other)
    {
      normalize();
      ExactSum b = other;
      b.normalize();
      for (int k = 0; k < n_words; ++k)
        words[k] += b.words[k];
      nonfinite |= b.nonfinite;
      normalize();
    }

    /** Forgets every term. */
    void
    clear()
    {
      words.fill(0);
      nonfinite = 0;
      pending   = 0;
    }

    /** The sum, rounded to the nearest double (ties to even). */
    double
    value() const
    {
      if (nonfinite & nan_bit || (nonfinite & plus_inf_bit && nonfinite & minus_inf_bit))
        return std::numeric_limits<double>::quiet_NaN();
      if (nonfinite & plus_inf_bit)
        return std::numeric_limits<double>::infinity();
      if (nonfinite & minus_inf_bit)
        return -std::numeric_limits<double>::infinity();

      ExactSum s = *this;
      s.normalize();
      // The magnitude, in digits of [0, 2^32) (the top word holds the sign).
      bool negative = s.words[n_words - 1] < 0;
      if (negative)
        {
          for (auto &w : s.words)
            w = -w;
          s.normalize();
        }
      int top = n_words - 1;
      while (top >= 0 && s.words[top] == 0)
        --top;
      if (top < 0)
        return 0.;
      // The highest 64 bits of the magnitude (M, its bit 63 set), the
      // exponent of its lowest bit, and whether any bit below is set.
      const auto d = [&](const int k) -> std::uint64_t {
        return k >= 0 ? static_cast<std::uint64_t>(s.words[k]) : 0;
      };
      u128 head =
        (static_cast<u128>(d(top)) << 64) | (static_cast<u128>(d(top - 1)) << 32) | d(top - 2);
      int  lowest = 32 * (top - 2); // bit 0 of head, in units of 2^-1074
      bool sticky = false;
      for (int k = top - 3; k >= 0 && !sticky; --k)
        sticky = s.words[k] != 0;
      // head's top digit is at its bits [64, 96): keep its highest 64 bits.
      int leading = 95;
      while (!((head >> leading) & 1))
        --leading;
      const int drop_head = leading - 63;
      sticky              = sticky || (head & ((static_cast<u128>(1) << drop_head) - 1)) != 0;
      std::uint64_t M     = static_cast<std::uint64_t>(head >> drop_head);
      lowest += drop_head;
      // The significand: 53 bits rounded to nearest even; of a subnormal
      // (below 2^52 units) the bits from 2^-1074 up, which are all there is.
      const int           drop = std::max(11, -lowest);
      const std::uint64_t rest = M & ((std::uint64_t(1) << drop) - 1);
      const std::uint64_t half = std::uint64_t(1) << (drop - 1);
      M >>= drop;
      lowest += drop;
      if (rest > half || (rest == half && (sticky || (M & 1))))
        ++M;
      const double r = std::ldexp(static_cast<double>(M), lowest - 1074);
      return negative ? -r : r;
    }

  private:
    static constexpr int          n_words     = 66;
    static constexpr std::int64_t max_pending = std::int64_t(1) << 30;
    static constexpr unsigned     nan_bit = 1, plus_inf_bit = 2, minus_inf_bit = 4;

    /** Carries out of every word but the top one: words [0, n_words - 1)
     * in [0, 2^32), the top word signed. */
    void
    normalize()
    {
      for (int k = 0; k < n_words - 1; ++k)
        {
          const std::int64_t carry = words[k] >> 32; // floor division
          words[k] -= carry * (std::int64_t(1) << 32);
          words[k + 1] += carry;
        }
      pending = 0;
    }

    std::array<std::int64_t, n_words> words{};
    std::int64_t                      pending   = 0;
    unsigned                          nonfinite = 0;
  };


  /** The sums of per-thread accumulators of @p K sums each (exact: the
   * same for any number of threads and any split of the terms). */
  template <std::size_t K>
  std::array<ExactSum, K>
  merged(const std::vector<std::array<ExactSum, K>> &per_thread)
  {
    std::array<ExactSum, K> all;
    for (const auto &t : per_thread)
      for (std::size_t k = 0; k < K; ++k)
        all[k].merge(t[k]);
    return all;
  }
} // namespace fsi::sph

#endif
