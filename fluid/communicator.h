// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file communicator.h
 * @brief What the fluid asks of its ranks (doc/theory/parallel.md, plan step
 * 3): their number, reductions whose results do not depend on the order of
 * the ranks (maximum, exact sums, integer sums), a broadcast and a sparse
 * exchange of byte buffers. SerialCommunicator is one rank; an MPI one (the
 * app's) and a test one (virtual ranks as threads) implement the same
 * interface, so that the fluid itself needs no MPI.
 */
#ifndef FSI_FLUID_COMMUNICATOR_H
#define FSI_FLUID_COMMUNICATOR_H

#include "fluid/exact_sum.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace fsi::sph
{
  /**
   * The collectives of the fluid's ranks. Every rank calls every collective
   * in the same order (as with MPI). All results are the same on every rank
   * and do not depend on the order in which the ranks' parts are combined.
   */
  class Communicator
  {
  public:
    virtual ~Communicator() = default;

    /** This rank, in [0, size()). */
    virtual unsigned int
    rank() const = 0;

    /** The number of ranks. */
    virtual unsigned int
    size() const = 0;

    /** In place: the element-wise maximum over the ranks of @p values
     * (@p n of them, the same n on every rank). */
    virtual void
    max(double *values, std::size_t n) = 0;

    /** In place: the exact sums over the ranks of @p sums (merged). */
    virtual void
    sum(ExactSum *sums, std::size_t n) = 0;

    /** In place: the element-wise sums over the ranks of @p counts. */
    virtual void
    sum(std::uint64_t *counts, std::size_t n) = 0;

    /** @p data of rank @p root, on every rank (resized there). */
    virtual void
    broadcast(std::vector<double> &data, unsigned int root) = 0;

    /** Sparse exchange: rank r gets in received[s] what rank s put in
     * to_send[r] (to_send has size() buffers; empty ones are not sent,
     * received[s] is then empty). Includes the buffer a rank sends itself. */
    virtual void
    exchange(const std::vector<std::vector<std::uint8_t>> &to_send,
             std::vector<std::vector<std::uint8_t>>       &received) = 0;

    /** The maximum of one value over the ranks. */
    double
    max(const double value)
    {
      double v = value;
      max(&v, 1);
      return v;
    }

    /** The minimum of one value over the ranks. */
    double
    min(const double value)
    {
      double v = -value;
      max(&v, 1);
      return -v;
    }

    /** The exact sum over the ranks of one accumulator, rounded once. */
    double
    sum(const ExactSum &value)
    {
      ExactSum s = value;
      sum(&s, 1);
      return s.value();
    }
  };



  /** The bytes of @p values, for Communicator::exchange(). */
  template <class T>
  std::vector<std::uint8_t>
  to_bytes(const std::vector<T> &values)
  {
    std::vector<std::uint8_t> bytes(values.size() * sizeof(T));
    if (!values.empty())
      std::memcpy(bytes.data(), values.data(), bytes.size());
    return bytes;
  }

  /** The values whose bytes to_bytes() gave. */
  template <class T>
  std::vector<T>
  from_bytes(const std::vector<std::uint8_t> &bytes)
  {
    std::vector<T> values(bytes.size() / sizeof(T));
    if (!values.empty())
      std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
    return values;
  }



  /** One rank: every collective returns its input. */
  class SerialCommunicator : public Communicator
  {
  public:
    unsigned int
    rank() const override
    {
      return 0;
    }

    unsigned int
    size() const override
    {
      return 1;
    }

    void
    max(double *, std::size_t) override
    {
    }

    void
    sum(ExactSum *, std::size_t) override
    {
    }

    void
    sum(std::uint64_t *, std::size_t) override
    {
    }

    void
    broadcast(std::vector<double> &, unsigned int) override
    {
    }

    void
    exchange(const std::vector<std::vector<std::uint8_t>> &to_send,
             std::vector<std::vector<std::uint8_t>>       &received) override
    {
      received.assign(1, to_send.empty() ? std::vector<std::uint8_t>() : to_send[0]);
    }

    using Communicator::max;
    using Communicator::sum;
  };
} // namespace fsi::sph

#endif
