// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file command_line.cc
 * @brief parse_arguments: the fsi driver's command line.
 */
#include "app/command_line.h"

#include "app/input_errors.h"

#include <cstdlib>
#include <iostream>

namespace fsi::app
{
  const char *const usage =
    "usage: fsi CASE.prm [--set \"Section/Subsection/Entry=value\"]... [--output DIR] [--restart]\n"
    "       fsi --check-parameters CASE.prm [--set ...]\n"
    "       fsi --print-parameters [prm|json|description]\n";



  Arguments
  parse_arguments(int argc, char **argv)
  {
    Arguments a;
    for (int i = 1; i < argc; ++i)
      {
        const std::string arg  = argv[i];
        const auto        need = [&](const std::string &what) -> std::string {
          if (i + 1 >= argc)
            throw UsageError(arg + " needs " + what);
          return argv[++i];
        };
        if (arg == "--help" || arg == "-h")
          {
            std::cout << usage;
            std::exit(0);
          }
        else if (arg == "--check-parameters")
          a.check_only = true;
        else if (arg == "--restart")
          a.restart = true;
        else if (arg == "--print-parameters")
          {
            a.print = true;
            if (i + 1 < argc && argv[i + 1][0] != '-')
              a.print_style = argv[++i];
          }
        else if (arg == "--set")
          {
            const std::string s  = need("\"Section/Entry=value\"");
            const auto        eq = s.find('=');
            if (eq == std::string::npos || eq == 0)
              throw UsageError("--set '" + s + "': expected \"Section/Subsection/Entry=value\"");
            a.overrides.emplace_back(one_line(s.substr(0, eq)), one_line(s.substr(eq + 1)));
            a.override_texts.push_back(s);
          }
        else if (arg == "--output")
          a.output_dir = need("a directory");
        else if (!arg.empty() && arg[0] == '-')
          throw UsageError("unknown option '" + arg + "'");
        else if (a.case_file.empty())
          a.case_file = arg;
        else
          throw UsageError("more than one case file given ('" + a.case_file + "', '" + arg + "')");
      }
    if (!a.print && a.case_file.empty())
      throw UsageError("no case file given");
    return a;
  }
} // namespace fsi::app
