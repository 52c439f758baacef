// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file main.cc
 * @brief The fsi driver: argument handling and the only top-level try/catch.
 *
 *   fsi CASE.prm [--set "Section/Entry=value"]... [--output DIR]
 *   fsi --check-parameters CASE.prm [--set ...]
 *   fsi --print-parameters [prm|json|description]
 *
 * Input errors: one line "fsi: error: FILE:LINE: ..." on stderr, exit 2, and
 * the output directory is neither created nor touched. Runtime failures: exit 1.
 */
#include "app/driver.h"
#include "app/input_errors.h"
#include "app/log_stream.h"
#include "app/run_parameters.h"
#include "fluid/errors.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace
{
  using namespace fsi;
  namespace fs = std::filesystem;

  struct Arguments
  {
    std::string                                      case_file;
    bool                                             check_only = false;
    bool                                             print      = false;
    std::string                                      print_style = "prm";
    std::vector<std::pair<std::string, std::string>> overrides;   ///< path, value
    std::vector<std::string>                         override_texts;
    std::string                                      output_dir;
  };

  constexpr const char *usage =
    "usage: fsi CASE.prm [--set \"Section/Subsection/Entry=value\"]... [--output DIR]\n"
    "       fsi --check-parameters CASE.prm [--set ...]\n"
    "       fsi --print-parameters [prm|json|description]\n";

  class UsageError : public std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };



  Arguments
  parse_arguments(int argc, char **argv)
  {
    Arguments a;
    for (int i = 1; i < argc; ++i)
      {
        const std::string arg = argv[i];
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
            a.overrides.emplace_back(app::one_line(s.substr(0, eq)), app::one_line(s.substr(eq + 1)));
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



  /** Sets "A/B/Entry" = value, entering the subsections; pattern errors become LocatedInputError. */
  void
  apply_override(dealii::ParameterHandler &prm, const std::string &path, const std::string &value,
                 const std::string &text)
  {
    std::vector<std::string> parts;
    std::stringstream        ss(path);
    std::string              item;
    while (std::getline(ss, item, '/'))
      parts.push_back(app::one_line(item));
    unsigned int entered = 0;
    try
      {
        for (unsigned int k = 0; k + 1 < parts.size(); ++k)
          {
            prm.enter_subsection(parts[k]);
            ++entered;
          }
        // ParameterHandler creates unknown subsections on entry; check the entry exists.
        prm.get(parts.back());
        prm.set(parts.back(), value);
      }
    catch (const dealii::ExceptionBase &e)
      {
        for (; entered > 0; --entered)
          prm.leave_subsection();
        std::ostringstream info;
        e.print_info(info);
        const std::string msg = app::one_line(info.str());
        if (msg.find("pattern") != std::string::npos)
          throw app::LocatedInputError("--set '" + text + "': the value '" + value +
                                "' does not match the allowed pattern of '" + path + "'");
        throw app::LocatedInputError("--set '" + text + "': there is no entry '" + path + "'");
      }
    for (; entered > 0; --entered)
      prm.leave_subsection();
  }



  /** Fails if @p dir cannot be created or written, without creating anything. */
  void
  check_output_directory(const std::string &dir, const app::EntryLocations &where)
  {
    fs::path p = fs::absolute(dir);
    std::error_code ec;
    if (fs::exists(p, ec))
      {
        if (!fs::is_directory(p, ec))
          throw app::LocatedInputError(where.where("Output/Directory") + "Output/Directory: '" + dir +
                                "' exists and is not a directory");
        if (access(p.c_str(), W_OK | X_OK) != 0)
          throw app::LocatedInputError(where.where("Output/Directory") + "Output/Directory: '" + dir +
                                "' is not writable");
        return;
      }
    fs::path parent = p.parent_path();
    while (!parent.empty() && !fs::exists(parent, ec))
      parent = parent.parent_path();
    // Permission bits say little for root: probe with a directory that is removed at once.
    const fs::path probe = parent / (".fsi_probe_" + std::to_string(getpid()));
    const bool     ok    = !parent.empty() && fs::is_directory(parent, ec) &&
                    fs::create_directory(probe, ec) && !ec;
    if (ok)
      fs::remove(probe, ec);
    if (!ok)
      throw app::LocatedInputError(where.where("Output/Directory") + "Output/Directory: cannot create '" +
                            dir + "' ('" + parent.string() + "' is not a writable directory)");
  }



  extern "C" void
  on_signal(int)
  {
    app::interrupt_requested = true;
  }



  int
  run(int argc, char **argv)
  {
    const Arguments args = parse_arguments(argc, argv);

    dealii::ParameterHandler prm;
    app::RunParameters::declare_parameters(prm);
    if (args.print)
      {
        const auto style = args.print_style == "json"        ? dealii::ParameterHandler::JSON :
                           args.print_style == "description" ? dealii::ParameterHandler::Description :
                                                               dealii::ParameterHandler::PRM;
        if (args.print_style != "prm" && args.print_style != "json" &&
            args.print_style != "description")
          throw UsageError("--print-parameters takes prm, json or description");
        prm.print_parameters(std::cout, style);
        return 0;
      }

    app::EntryLocations where;
    where.scan(args.case_file);
    if (!std::ifstream(args.case_file))
      throw app::LocatedInputError(args.case_file + ": cannot open the case file");
    try
      {
        prm.parse_input(args.case_file);
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info(info);
        throw app::LocatedInputError(app::format_parameter_handler_message(info.str(), args.case_file));
      }
    for (unsigned int k = 0; k < args.overrides.size(); ++k)
      {
        apply_override(prm, args.overrides[k].first, args.overrides[k].second,
                       args.override_texts[k]);
        where.set_override(args.overrides[k].first, args.override_texts[k]);
      }
    if (!args.output_dir.empty())
      {
        prm.enter_subsection("Output");
        prm.set("Directory", args.output_dir);
        prm.leave_subsection();
        where.set_override("Output/Directory", "--output " + args.output_dir);
      }

    app::RunParameters parameters;
    std::unique_ptr<app::Driver> driver;
    app::LogStream     log;   // buffered until the output directory exists
    try
      {
        const std::string input_dir = fs::path(args.case_file).parent_path().string();
        parameters.parse_parameters(prm, input_dir);
        driver = std::make_unique<app::Driver>(parameters, log);
      }
    catch (const fsi::InputError &e)
      {
        throw app::LocatedInputError(where.where(e.path()) + e.path() + ": " + e.what());
      }
    check_output_directory(parameters.output.directory, where);

    if (args.check_only)
      {
        std::cout << "fsi: " << args.case_file << ": parameters OK\n";
        return 0;
      }

    fs::create_directories(parameters.output.directory);
    {
      std::ofstream used(parameters.output.directory + "/used_parameters.prm");
      prm.print_parameters(used, dealii::ParameterHandler::PRM);
    }
    log.attach(parameters.output.directory + "/log.txt");
    log << "case: " << args.case_file << "\n";

    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    try
      {
        const int status = driver->run();
        if (status == 130)
          std::cerr << "fsi: interrupted; the output written so far is in '"
                    << parameters.output.directory << "'\n";
        return status;
      }
    catch (const app::RunFailure &e)
      {
        log << "error: " << e.what() << "\n";
        std::cerr << "fsi: error: " << e.what() << "; the last converged state is in '"
                  << parameters.output.directory << "'\n";
        return 1;
      }
  }
} // namespace



int
main(int argc, char **argv)
{
  try
    {
      dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
      dealii::deal_II_exceptions::disable_abort_on_exception();
      try
        {
          return run(argc, argv);
        }
      catch (const UsageError &e)
        {
          std::cerr << "fsi: error: " << e.what() << "\n" << usage;
          return 2;
        }
      catch (const app::LocatedInputError &e)
        {
          std::cerr << "fsi: error: " << e.what() << "\n";
          return 2;
        }
      catch (const dealii::ExceptionBase &e)
        {
          std::ostringstream info;
          e.print_info(info);
          std::cerr << "fsi: error: " << app::one_line(info.str()) << "\n";
          return 1;
        }
      catch (const std::exception &e)
        {
          std::cerr << "fsi: error: " << e.what() << "\n";
          return 1;
        }
    }
  catch (...)
    {
      std::cerr << "fsi: error: unexpected failure\n";
      return 1;
    }
}
