// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file progress.cc
 * @brief Progress line.
 */
#include "app/progress.h"

#include <unistd.h>

#include <cstdio>

namespace fsi::app
{
  Progress::Progress(const double interval, const double t0, const double t_end,
                     const unsigned int first_step)
    : interval(interval)
    , t0(t0)
    , t_end(t_end)
    , start(Clock::now())
    , last(start)
    , first_step(first_step)
    , last_step(first_step)
    , tty(isatty(fileno(stderr)))
  {
  }



  double
  Progress::elapsed() const
  {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }



  void
  Progress::update(const unsigned int step, const double t)
  {
    if (interval <= 0.)
      return;
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last).count() < interval)
      return;
    last = now;
    print(step, t, false);
  }



  void
  Progress::finish(const unsigned int step, const double t)
  {
    if (interval <= 0.)
      return;
    print(step, t, true);
  }



  void
  Progress::print(const unsigned int step, const double t, const bool final)
  {
    const double wall = elapsed();
    const double rate = wall > 0. ? (step - first_step) / wall : 0.;
    const double frac = t_end > t0 ? (t - t0) / (t_end - t0) : 1.;
    const double eta  = frac > 0. ? wall * (1. - frac) / frac : 0.;
    const int    e    = static_cast<int>(eta + 0.5);
    const int    w    = static_cast<int>(wall + 0.5);
    if (final)
      std::fprintf(stderr, "%sdone: %u steps, t = %.6g s, %.1f steps/s, wall %02d:%02d:%02d\n",
                   tty ? "\r\033[K" : "", step, t, rate, w / 3600, (w / 60) % 60, w % 60);
    else
      std::fprintf(stderr,
                   "%sstep %u  t = %.6g s / %.6g s (%.1f %%)  %.1f steps/s  ETA %02d:%02d:%02d%s",
                   tty ? "\r\033[K" : "", step, t, t_end, 100. * frac, rate, e / 3600,
                   (e / 60) % 60, e % 60, tty ? "" : "\n");
    std::fflush(stderr);
  }
} // namespace fsi::app
