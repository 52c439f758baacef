// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file log_stream.h
 * @brief The run's log: buffered until the output directory exists, then
 *        written to log.txt and echoed to the terminal (by rank 0 of an MPI
 *        run; the other ranks' logs are discarded).
 */
#ifndef FSI_APP_LOG_STREAM_H
#define FSI_APP_LOG_STREAM_H

#include <fstream>
#include <iostream>
#include <streambuf>
#include <string>

namespace fsi::app
{
  class LogBuffer : public std::streambuf
  {
  public:
    /** From now on, write to @p file (after what was buffered) and echo to stdout. */
    void
    attach(const std::string &file, const bool append)
    {
      out.open(file, append ? std::ios::app : std::ios::out);
      out << pending;
      std::cout << pending;
      pending.clear();
      attached = true;
    }

    /** From now on, drop what is written (and what was buffered). */
    void
    discard()
    {
      pending.clear();
      discarding = true;
    }

  protected:
    int_type
    overflow(int_type c) override
    {
      if (c == traits_type::eof())
        return traits_type::not_eof(c);
      if (discarding)
        return c;
      const char ch = traits_type::to_char_type(c);
      if (attached)
        {
          out.put(ch);
          std::cout.put(ch);
          if (ch == '\n')
            out.flush();
        }
      else
        pending.push_back(ch);
      return c;
    }

  private:
    std::ofstream out;
    std::string   pending;
    bool          attached   = false;
    bool          discarding = false;
  };



  class LogStream : public std::ostream
  {
  public:
    LogStream()
      : std::ostream(&buffer)
    {
    }
    void
    attach(const std::string &file, const bool append = false)
    {
      buffer.attach(file, append);
    }
    /** Drop the log (an MPI rank other than 0). */
    void
    discard()
    {
      buffer.discard();
    }

  private:
    LogBuffer buffer;
  };
} // namespace fsi::app

#endif
