// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file thread_communicator.h
 * @brief K virtual ranks as threads of one process, for the fluid's tests
 * of its collectives without mpirun (doc/theory/parallel.md, plan step 3).
 */
#ifndef FSI_TESTS_UNIT_FLUID_THREAD_COMMUNICATOR_H
#define FSI_TESTS_UNIT_FLUID_THREAD_COMMUNICATOR_H

#include "fluid/communicator.h"

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace fsi::sph::test
{
  /** What the virtual ranks share: a slot per rank and a barrier. */
  class ThreadWorld
  {
  public:
    explicit ThreadWorld(const unsigned int n_ranks)
      : n(n_ranks)
      , slots(n_ranks, nullptr)
    {
    }

    /** Every rank waits here until all have arrived. */
    void
    barrier()
    {
      std::unique_lock<std::mutex> lock(mutex);
      const unsigned long          g = generation;
      if (++arrived == n)
        {
          arrived = 0;
          ++generation;
          arrival.notify_all();
          return;
        }
      arrival.wait(lock, [&]() { return generation != g; });
    }

    const unsigned int        n;
    std::vector<const void *> slots; ///< what each rank posts for a collective

  private:
    std::mutex              mutex;
    std::condition_variable arrival;
    unsigned int            arrived    = 0;
    unsigned long           generation = 0;
  };



  /** Rank @p r of a ThreadWorld. Each collective: post, barrier, read
   * everyone's post, barrier (nobody changes a post before all have read). */
  class ThreadCommunicator : public Communicator
  {
  public:
    ThreadCommunicator(ThreadWorld &world, const unsigned int r)
      : world(world)
      , r(r)
    {
    }

    unsigned int
    rank() const override
    {
      return r;
    }

    unsigned int
    size() const override
    {
      return world.n;
    }

    void
    max(double *values, const std::size_t n) override
    {
      combine(values, n, [](double &a, const double b) { a = std::max(a, b); });
    }

    void
    sum(ExactSum *sums, const std::size_t n) override
    {
      // Merged in rank order here; any order gives the same bits.
      combine(
        sums, n, [](ExactSum &a, const ExactSum &b) { a.merge(b); }, ExactSum());
    }

    void
    sum(std::uint64_t *counts, const std::size_t n) override
    {
      combine(counts, n, [](std::uint64_t &a, const std::uint64_t b) { a += b; });
    }

    void
    broadcast(std::vector<double> &data, const unsigned int root) override
    {
      world.slots[r] = &data;
      world.barrier();
      const std::vector<double> copy = *static_cast<const std::vector<double> *>(world.slots[root]);
      world.barrier();
      data = copy;
    }

    void
    exchange(const std::vector<std::vector<std::uint8_t>> &to_send,
             std::vector<std::vector<std::uint8_t>>       &received) override
    {
      world.slots[r] = &to_send;
      world.barrier();
      received.assign(world.n, {});
      for (unsigned int s = 0; s < world.n; ++s)
        {
          const auto &from =
            *static_cast<const std::vector<std::vector<std::uint8_t>> *>(world.slots[s]);
          if (r < from.size())
            received[s] = from[r];
        }
      world.barrier();
    }

    using Communicator::max;
    using Communicator::sum;

    /** Runs @p body(comm) on @p n_ranks threads, one rank each. */
    static void
    run(const unsigned int n_ranks, const std::function<void(Communicator &)> &body)
    {
      ThreadWorld              world(n_ranks);
      std::vector<std::thread> threads;
      for (unsigned int k = 0; k < n_ranks; ++k)
        threads.emplace_back([&world, &body, k]() {
          ThreadCommunicator comm(world, k);
          body(comm);
        });
      for (auto &t : threads)
        t.join();
    }

  private:
    /** values[i] = combine over the ranks of their values[i], from @p init
     * (default: rank 0's value) in rank order. */
    template <class T, class Op>
    void
    combine(T *values, const std::size_t n, const Op &op)
    {
      world.slots[r] = values;
      world.barrier();
      std::vector<T> result(static_cast<const T *>(world.slots[0]),
                            static_cast<const T *>(world.slots[0]) + n);
      for (unsigned int s = 1; s < world.n; ++s)
        for (std::size_t i = 0; i < n; ++i)
          op(result[i], static_cast<const T *>(world.slots[s])[i]);
      world.barrier();
      std::copy(result.begin(), result.end(), values);
    }

    template <class T, class Op>
    void
    combine(T *values, const std::size_t n, const Op &op, const T &init)
    {
      world.slots[r] = values;
      world.barrier();
      std::vector<T> result(n, init);
      for (unsigned int s = 0; s < world.n; ++s)
        for (std::size_t i = 0; i < n; ++i)
          op(result[i], static_cast<const T *>(world.slots[s])[i]);
      world.barrier();
      std::copy(result.begin(), result.end(), values);
    }

    ThreadWorld       &world;
    const unsigned int r;
  };
} // namespace fsi::sph::test

#endif
