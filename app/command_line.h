// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file command_line.h
 * @brief The fsi driver's command line:
 *
 *   fsi CASE.prm [--set "Section/Entry=value"]... [--output DIR]
 *   fsi --check-parameters CASE.prm [--set ...]
 *   fsi --print-parameters [prm|json|description]
 */
#ifndef FSI_APP_COMMAND_LINE_H
#define FSI_APP_COMMAND_LINE_H

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fsi::app
{
  /** What the command line asks for. */
  struct Arguments
  {
    std::string                                      case_file;
    bool                                             check_only  = false;
    bool                                             restart     = false; ///< --restart
    bool                                             print       = false;
    std::string                                      print_style = "prm";
    std::vector<std::pair<std::string, std::string>> overrides; ///< path, value
    std::vector<std::string>                         override_texts;
    std::string                                      output_dir;
  };

  /** The usage lines printed with --help and after a usage error. */
  extern const char *const usage;

  /** A command line that cannot be run (exit 2, with the usage). */
  class UsageError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /** The arguments of @p argv; --help prints the usage and exits 0. Throws
   * UsageError. */
  Arguments
  parse_arguments(int argc, char **argv);
} // namespace fsi::app

#endif
