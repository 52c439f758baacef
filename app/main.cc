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
#include "app/checkpoint.h"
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
  on_signal(int signal)
  {
    app::interrupt_requested = signal;
  }



  /** The newest checkpoint of @p dir that reads, if its parameters agree
   * with @p used where a restart may not change them (LocatedInputError
   * otherwise, or if there is none). Unreadable ones are passed over with a
   * warning on @p log. */
  app::CheckpointData
  checkpoint_to_resume(const std::string &dir, const std::string &used,
                       const app::EntryLocations &where, std::ostream &log)
  {
    const auto files = app::list_checkpoints(dir);
    if (files.empty())
      throw app::LocatedInputError("--restart: there is no checkpoint in '" + dir +
                                   "/checkpoints'");
    for (const auto &file : files)
      {
        app::CheckpointData data;
        try
          {
            data = app::read_checkpoint(file);
          }
        catch (const std::exception &e)
          {
            std::cerr << "fsi: warning: checkpoint '" << file << "' is not used: " << e.what()
                      << "\n";
            log << "warning: checkpoint '" << file << "' is not used: " << e.what() << "\n";
            continue;
          }
        const auto now  = app::flatten_parameters(used);
        const auto then = app::flatten_parameters(data.text("parameters"));
        auto       keys = now;
        keys.insert(then.begin(), then.end());
        for (const auto &entry : keys)
          {
            const std::string &path = entry.first;
            const auto         a = now.find(path), b = then.find(path);
            const std::string  value_now  = a == now.end() ? "(none)" : a->second;
            const std::string  value_then = b == then.end() ? "(none)" : b->second;
            if (value_now != value_then && !app::restart_may_change(path))
              throw app::LocatedInputError(
                where.where(path) + path + ": '" + value_now + "' differs from '" + value_then +
                "' of the checkpoint '" + file +
                "'; a restart may change only the end time and the Output entries");
          }
        log << "restart: checkpoint '" << file << "'\n";
        return data;
      }
    throw app::LocatedInputError("--restart: no checkpoint in '" + dir +
                                 "/checkpoints' can be read");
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

    std::ostringstream used;
    prm.print_parameters(used, dealii::ParameterHandler::PRM);
    app::CheckpointData resume;
    if (args.restart)
      resume = checkpoint_to_resume(parameters.output.directory, used.str(), where, log);

    fs::create_directories(parameters.output.directory);
    std::ofstream(parameters.output.directory + "/used_parameters.prm") << used.str();
    log.attach(parameters.output.directory + "/log.txt", args.restart);
    log << "case: " << args.case_file << "\n";

    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    try
      {
        const int status = driver->run(used.str(), args.restart ? &resume : nullptr);
        if (status != 0)
          {
            std::cerr << "fsi: interrupted by " << (status == 143 ? "SIGTERM" : "SIGINT")
                      << "; a checkpoint and the output so far are in '"
                      << parameters.output.directory << "'; resume with: fsi " << args.case_file;
            for (const auto &text : args.override_texts)
              std::cerr << " --set \"" << text << "\"";
            if (!args.output_dir.empty())
              std::cerr << " --output " << args.output_dir;
            std::cerr << " --restart\n";
          }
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
      const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
      if (n_ranks > 1)
        {
          // Every rank would run the whole case into the same files.
          if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
            std::cerr << "fsi: error: started on " << n_ranks
                      << " MPI ranks, but the driver does not run on several ranks yet (issue "
                         "18; the SPH solver does: ctest -L mpi): run one rank, with OpenMP "
                         "threads (OMP_NUM_THREADS)\n";
          return 2;
        }
      try
        {
          return run(argc, argv);
        }
      catch (const app::UsageError &e)
        {
          std::cerr << "fsi: error: " << e.what() << " (fsi --help for the usage)\n";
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
