// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file block_passes.h
 * @brief Two passes over the particle blocks on the OpenMP team, with an
 *        optional task of the caller's run by the same team.
 */
#ifndef FSI_FLUID_BLOCK_PASSES_H
#define FSI_FLUID_BLOCK_PASSES_H

#include <omp.h>

#include <cstddef>
#include <functional>

namespace fsi::sph
{
  /**
   * Runs @p first(b) for every block b in [0, @p n_first), then @p second(b)
   * for every b in [0, @p n_second), on the OpenMP team (each block's work writes its own
   * entries only, so the results do not depend on the threads).
   *
   * Without @p team_task: two worksharing loops with static schedules, so
   * that a thread takes the same contiguous blocks in both passes and in
   * every other pass of the stage (their particles' fields and lists stay
   * in its own cache; with dynamic schedules they were read from the other
   * core's: doc/theory/sph.md, "Static schedules"). With
   * it: @p team_task is an OpenMP task and the blocks are tasks of the same
   * team (taskloop), so that one thread takes @p team_task while the others
   * take blocks, and it joins them when it is done. (A deferred task beside a
   * worksharing loop would not do: the loop has no task scheduling point
   * before its barrier, so the task would start only once the loop is done.)
   * @p team_task must not throw. Returns the wall time of @p team_task [s]
   * (0 without one).
   */
  template <class First, class Second>
  double
  run_block_passes(const std::size_t n_first, const First &first, const std::size_t n_second,
                   const Second &second, const std::function<void()> *team_task)
  {
    if (team_task == nullptr)
      {
#pragma omp parallel
        {
#pragma omp for schedule(static)
          for (std::size_t b = 0; b < n_first; ++b)
            first(b);
#pragma omp for schedule(static)
          for (std::size_t b = 0; b < n_second; ++b)
            second(b);
        }
        return 0.;
      }
    double task_seconds = 0.;
#pragma omp parallel
#pragma omp single
    {
      // Off for the pragma: clang-format 14 would align its 'shared' with the 'grainsize' below
      // and shift the task's block (.clang-format).
      // clang-format off
#pragma omp task shared(task_seconds)
      // clang-format on
      {
        const double t = omp_get_wtime();
        (*team_task)();
        task_seconds = omp_get_wtime() - t;
      }
#pragma omp taskloop grainsize(1)
      for (std::size_t b = 0; b < n_first; ++b)
        first(b);
#pragma omp taskloop grainsize(1)
      for (std::size_t b = 0; b < n_second; ++b)
        second(b);
    }
    return task_seconds;
  }
} // namespace fsi::sph

#endif
