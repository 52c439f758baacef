// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file progress.h
 * @brief Progress line on stderr: step, simulated time, steps/s, ETA.
 */
#ifndef FSI_APP_PROGRESS_H
#define FSI_APP_PROGRESS_H

#include <chrono>

namespace fsi::app
{
  class Progress
  {
  public:
    /** @p interval: wall seconds between lines (0: never); @p t0, @p t_end:
     * simulated span; @p first_step: the step number at @p t0 (a restart). */
    Progress(const double interval, const double t0, const double t_end,
             const unsigned int first_step = 0);

    /** Prints a line if @p interval has passed since the last one. */
    void
    update(const unsigned int step, const double t);

    /** Final line with the totals. */
    void
    finish(const unsigned int step, const double t);

    /** Wall seconds since construction. */
    double
    elapsed() const;

  private:
    void
    print(const unsigned int step, const double t, const bool final);

    using Clock = std::chrono::steady_clock;
    double            interval, t0, t_end;
    Clock::time_point start, last;
    unsigned int      first_step = 0;
    unsigned int      last_step  = 0;
    bool              tty;
  };
} // namespace fsi::app

#endif
