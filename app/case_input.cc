// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file case_input.cc
 * @brief read_case, apply_override, check_output_directory.
 */
#include "app/case_input.h"

#include <deal.II/base/exceptions.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fsi::app
{
  namespace fs = std::filesystem;



  void
  read_case(const Arguments &args, dealii::ParameterHandler &prm, EntryLocations &where)
  {
    where.scan(args.case_file);
    if (!std::ifstream(args.case_file))
      throw LocatedInputError(args.case_file + ": cannot open the case file");
    try
      {
        prm.parse_input(args.case_file);
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info(info);
        throw LocatedInputError(format_parameter_handler_message(info.str(), args.case_file));
      }
    if (where.n_entries() == 0)
      throw LocatedInputError(args.case_file +
                              ": the case file sets no entry (fsi --print-parameters lists them)");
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
        where.set_override("Output/Directory", "--output '" + args.output_dir + "'");
      }
  }



  void
  apply_override(dealii::ParameterHandler &prm, const std::string &path, const std::string &value,
                 const std::string &text)
  {
    std::vector<std::string> parts;
    std::stringstream        ss(path);
    std::string              item;
    while (std::getline(ss, item, '/'))
      parts.push_back(one_line(item));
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
        const std::string msg = one_line(info.str());
        if (msg.find("pattern") != std::string::npos)
          throw LocatedInputError("--set '" + text + "': the value '" + value +
                                  "' does not match the allowed pattern of '" + path + "'");
        throw LocatedInputError("--set '" + text + "': there is no entry '" + path + "'");
      }
    for (; entered > 0; --entered)
      prm.leave_subsection();
  }



  void
  check_output_directory(const std::string &dir, const EntryLocations &where)
  {
    fs::path        p = fs::absolute(dir);
    std::error_code ec;
    if (fs::exists(p, ec))
      {
        if (!fs::is_directory(p, ec))
          throw LocatedInputError(where.where("Output/Directory") + "Output/Directory: '" + dir +
                                  "' exists and is not a directory");
        if (access(p.c_str(), W_OK | X_OK) != 0)
          throw LocatedInputError(where.where("Output/Directory") + "Output/Directory: '" + dir +
                                  "' is not writable");
        return;
      }
    fs::path parent = p.parent_path();
    while (!parent.empty() && !fs::exists(parent, ec))
      parent = parent.parent_path();
    // Permission bits say little for root: probe with a directory that is removed at once.
    const fs::path probe = parent / (".fsi_probe_" + std::to_string(getpid()));
    const bool     ok =
      !parent.empty() && fs::is_directory(parent, ec) && fs::create_directory(probe, ec) && !ec;
    if (ok)
      fs::remove(probe, ec);
    if (!ok)
      throw LocatedInputError(where.where("Output/Directory") +
                              "Output/Directory: cannot create '" + dir + "' ('" + parent.string() +
                              "' is not a writable directory)");
  }
} // namespace fsi::app
