// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file main.cc
 * @brief The fsi driver: the run of a case (app/command_line.h for its
 *        arguments, app/case_input.h for reading it) and the only top-level
 *        try/catch.
 *
 * Input errors: one line "fsi: error: FILE:LINE: ..." on stderr, exit 2, and
 * the output directory is neither created nor touched. Runtime failures: exit 1.
 *
 * Under mpirun (a fluid or coupled case; doc/theory/parallel.md): every rank reads the
 * case and runs the loop; only rank 0 prints and writes the run's files, so
 * an input error is one line, printed once, and every rank exits 2. A
 * failure that the ranks share (a particle that blew up or crossed a wall)
 * stops them together, with the last state written (exit 3); any other
 * failure on one rank stops the MPI job (MPI_Abort) with a line naming the
 * rank.
 */
#include "app/case_input.h"
#include "app/checkpoint.h"
#include "app/command_line.h"
#include "app/driver.h"
#include "app/input_errors.h"
#include "app/log_stream.h"
#include "app/mpi_communicator.h"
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



  /** The MPI ranks of the run. */
  struct Ranks
  {
    unsigned int rank = 0, size = 1;
    /** stderr of this rank (ranks > 0 have std::cerr silenced). */
    std::streambuf *stderr_buffer = nullptr;

    /** A failure that this rank alone may have: a line naming the rank, then
     * the MPI job stops (the other ranks would wait in the next collective). */
    [[noreturn]] void
    abort_job(const std::string &what, const int status) const
    {
      std::ostream err(stderr_buffer);
      err << "fsi: error: rank " << rank << " of " << size << ": " << what
          << "; the MPI job is stopped\n";
      err.flush();
      MPI_Abort(MPI_COMM_WORLD, status);
      std::abort();
    }
  };



  /** std::cout and std::cerr write nothing while it lives (if @p silence). */
  class Silenced
  {
  public:
    explicit Silenced(const bool silence)
    {
      if (!silence)
        return;
      out = std::cout.rdbuf(&sink);
      err = std::cerr.rdbuf(&sink);
    }
    ~Silenced()
    {
      if (out != nullptr)
        {
          std::cout.rdbuf(out);
          std::cerr.rdbuf(err);
        }
    }
    Silenced(const Silenced &) = delete;
    Silenced &
    operator=(const Silenced &) = delete;

  private:
    /** Takes every character and keeps none. */
    struct Sink : std::streambuf
    {
      int_type
      overflow(const int_type c) override
      {
        return traits_type::not_eof(c);
      }
    } sink;
    std::streambuf *out = nullptr, *err = nullptr;
  };



  /** On several ranks: what the run cannot do there, as input errors. */
  void
  check_runs_on_ranks(const app::RunParameters &parameters, const app::EntryLocations &where,
                      const unsigned int n_ranks)
  {
    if (n_ranks == 1 || parameters.simulation.has_fluid() ||
        parameters.structure.linear_solver.distributed())
      return;
    throw app::LocatedInputError(
      where.where("Structure/Linear solver/Type") +
      "Structure/Linear solver/Type: a structure-only case runs on " + std::to_string(n_ranks) +
      " MPI ranks with a distributed solid (Amesos or CG-AMG), not with 'band Cholesky' (the "
      "whole solid on each rank)");
  }



  /** The newest checkpoint of @p dir that reads, if its parameters agree
   * with @p used where a restart may not change them (LocatedInputError
   * otherwise, or if there is none). Unreadable ones are passed over with a
   * warning on @p log. */
  app::CheckpointData
  checkpoint_to_resume(const std::string &dir, const std::string &used,
                       const app::EntryLocations &where, const unsigned int n_ranks,
                       std::ostream &log)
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
        // A distributed solid's vectors are in the dof numbering of its ranks.
        const auto solid_ranks = data.arrays.find("solid/distributed_ranks");
        if (solid_ranks != data.arrays.end() && solid_ranks->second.at(0) != double(n_ranks))
          throw app::LocatedInputError(
            "--restart: the checkpoint '" + file + "' holds a solid distributed over " +
            std::to_string(int(solid_ranks->second.at(0))) + " MPI ranks (Structure/Linear " +
            "solver), numbered for them: restart on " +
            std::to_string(int(solid_ranks->second.at(0))) + " ranks, not " +
            std::to_string(n_ranks));
        log << "restart: checkpoint '" << file << "'\n";
        return data;
      }
    throw app::LocatedInputError("--restart: no checkpoint in '" + dir +
                                 "/checkpoints' can be read");
  }



  int
  run(int argc, char **argv, const Ranks &ranks)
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

    app::RunParameters                    parameters;
    std::unique_ptr<app::MpiCommunicator> communicator;
    std::unique_ptr<app::Driver>          driver;
    app::LogStream                        log; // buffered until the output directory exists
    try
      {
        const std::string input_dir = fs::path(args.case_file).parent_path().string();
        parameters.parse_parameters(prm, input_dir);
        check_runs_on_ranks(parameters, where, ranks.size);
        if (ranks.size > 1)
          communicator = std::make_unique<app::MpiCommunicator>(MPI_COMM_WORLD);
        driver = std::make_unique<app::Driver>(parameters, log, communicator.get());
      }
    catch (const fsi::InputError &e)
      {
        throw app::LocatedInputError(where.where(e.path()) + e.path() + ": " + e.what());
      }
    // Rank 0's verdict on the output directory holds for every rank.
    std::string directory_error;
    if (ranks.rank == 0)
      {
        try
          {
            app::check_output_directory(parameters.output.directory, where);
          }
        catch (const app::LocatedInputError &e)
          {
            directory_error = e.what();
          }
      }
    if (ranks.size > 1)
      {
        int ok = directory_error.empty() ? 1 : 0;
        MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
        if (!ok && ranks.rank > 0)
          return 2; // rank 0 says why
      }
    if (!directory_error.empty())
      throw app::LocatedInputError(directory_error);

    if (args.check_only)
      {
        std::cout << "fsi: " << args.case_file << ": parameters OK\n";
        return 0;
      }

    std::ostringstream used;
    prm.print_parameters(used, dealii::ParameterHandler::PRM);
    app::CheckpointData resume;
    if (args.restart)
      resume =
        checkpoint_to_resume(parameters.output.directory, used.str(), where, ranks.size, log);

    if (ranks.rank == 0)
      {
        fs::create_directories(parameters.output.directory);
        std::ofstream(parameters.output.directory + "/used_parameters.prm") << used.str();
        log.attach(parameters.output.directory + "/log.txt", args.restart);
        log << "case: " << args.case_file << "\n";
      }
    else
      log.discard();
    if (ranks.size > 1)
      MPI_Barrier(MPI_COMM_WORLD); // the directory exists for every rank's pieces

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
        if (ranks.size > 1)
          ranks.abort_job(e.what(), 1);
        log << "error: " << e.what() << "\n";
        std::cerr << "fsi: error: " << e.what() << "\n";
        return 1;
      }
    catch (const std::exception &e)
      {
        if (ranks.size > 1)
          ranks.abort_job(e.what(), 1);
        throw;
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
      Ranks ranks;
      ranks.rank          = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
      ranks.size          = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
      ranks.stderr_buffer = std::cerr.rdbuf();
      // Rank 0 prints; the others' messages are the same or theirs alone
      // (Ranks::abort_job).
      const Silenced silenced(ranks.rank > 0);
      try
        {
          return run(argc, argv, ranks);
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
