// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file main.cc
 * @brief The fsi driver: the run of a case (app/command_line.h for its
 *        arguments, app/case_input.h for reading it) and the only top-level
 *        try/catch.
 *
 * Input errors: one line "fsi: error: FILE:LINE: ..." on stderr, exit 2, and
 * the output directory is neither created nor touched. Runtime failures: exit 1.
 */
#include "app/case_input.h"
#include "app/command_line.h"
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

namespace
{
  using namespace fsi;
  namespace fs = std::filesystem;

  extern "C" void
  on_signal(int)
  {
    app::interrupt_requested = true;
  }



  int
  run(int argc, char **argv)
  {
    const app::Arguments args = app::parse_arguments(argc, argv);

    dealii::ParameterHandler prm;
    app::RunParameters::declare_parameters(prm);
    if (args.print)
      {
        const auto style = args.print_style == "json" ? dealii::ParameterHandler::JSON
                           : args.print_style == "description"
                             ? dealii::ParameterHandler::Description
                             : dealii::ParameterHandler::PRM;
        if (args.print_style != "prm" && args.print_style != "json" &&
            args.print_style != "description")
          throw app::UsageError("--print-parameters takes prm, json or description");
        prm.print_parameters(std::cout, style);
        return 0;
      }

    app::EntryLocations where;
    app::read_case(args, prm, where);

    app::RunParameters           parameters;
    std::unique_ptr<app::Driver> driver;
    app::LogStream               log; // buffered until the output directory exists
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
    app::check_output_directory(parameters.output.directory, where);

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
    catch (const app::StepFailure &e)
      {
        log << "error: " << e.what() << "\n";
        std::cerr << "fsi: error: " << e.what() << "; the output so far is in '"
                  << parameters.output.directory << "'\n";
        return 3;
      }
    catch (const app::RunFailure &e)
      {
        log << "error: " << e.what() << "\n";
        std::cerr << "fsi: error: " << e.what() << "\n";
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
      catch (const app::UsageError &e)
        {
          std::cerr << "fsi: error: " << e.what() << "\n" << app::usage;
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
