// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file errors.h
 * @brief Exceptions of the SPH library (house style C6): InputError for bad
 * user input, RuntimeError for failures during a run, SPH_ASSERT for
 * programming invariants checked in debug builds only.
 */
#ifndef FSI_FLUID_ERRORS_H
#define FSI_FLUID_ERRORS_H

#include <cstddef>
#include <stdexcept>
#include <string>

namespace fsi::sph
{
  /**
   * An invalid input. It names the entry relative to the `Fluid` section of
   * the parameter file (for example "Speed of sound" or "Fluid blocks"), so
   * that the caller can prefix the section and the file position.
   * what() reads "'<entry>': <message>".
   */
  class InputError : public std::runtime_error
  {
  public:
    /**
     * @param[in] entry name of the entry relative to the `Fluid` section
     * @param[in] message what is wrong and how to fix it
     */
    InputError(const std::string &entry, const std::string &message)
      : std::runtime_error("'" + entry + "': " + message)
      , entry_name(entry)
      , text(message)
    {
    }

    /** The entry, relative to the `Fluid` section. */
    const std::string &
    entry() const
    {
      return entry_name;
    }

    /** The message without the entry name. */
    const std::string &
    message() const
    {
      return text;
    }

  private:
    std::string entry_name;
    std::string text;
  };

  /** A failure during a run, e.g. a particle that crossed a wall. */
  class RuntimeError : public std::runtime_error
  {
  public:
    explicit RuntimeError(const std::string &message)
      : std::runtime_error(message)
    {
    }
  };

  /** A RuntimeError that every rank throws at the same point of a step:
   * the ranks agreed on it (Solver's failure checks on several ranks), so
   * they can stop together and write the last good state. The message is
   * that of the lowest rank that failed. */
  class SharedRuntimeError : public RuntimeError
  {
  public:
    using RuntimeError::RuntimeError;
  };

  /** The points of a cell list span more cells than allowed (a particle
   * has left the domain); @c point is the index of the point farthest from
   * their median. */
  class SpanError : public RuntimeError
  {
  public:
    SpanError(const std::string &message, const std::size_t farthest)
      : RuntimeError(message)
      , point(farthest)
    {
    }
    std::size_t point;
  };
} // namespace fsi::sph

/** Programming invariant, checked only in debug builds (compiled out under
 * NDEBUG). Throws fsi::sph::RuntimeError so that tests can observe it. */
#ifdef NDEBUG
#define SPH_ASSERT(cond, msg) ((void)0)
#else
#define SPH_ASSERT(cond, msg)                                                                      \
  do                                                                                               \
    {                                                                                              \
      if (!(cond))                                                                                 \
        throw ::fsi::sph::RuntimeError(std::string("assertion '") + #cond + "' failed: " + (msg) + \
                                       " (" + __FILE__ + ":" + std::to_string(__LINE__) + ")");    \
    }                                                                                              \
  while (false)
#endif

#endif
