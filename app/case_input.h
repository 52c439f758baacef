// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file case_input.h
 * @brief Reading a case: the .prm file with the command line's --set and
 *        --output applied, every input error located (file:line or the
 *        option), and the output directory checked before anything is written.
 */
#ifndef FSI_APP_CASE_INPUT_H
#define FSI_APP_CASE_INPUT_H

#include "app/command_line.h"
#include "app/input_errors.h"

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace fsi::app
{
  /** Parses @p args.case_file into @p prm (declared), then applies the
   * overrides and the output directory; records where each entry was set in
   * @p where. Throws LocatedInputError. */
  void
  read_case(const Arguments &args, dealii::ParameterHandler &prm, EntryLocations &where);

  /** Sets "A/B/Entry" = value, entering the subsections; an unknown entry or
   * a value off its pattern becomes a LocatedInputError naming @p text. */
  void
  apply_override(dealii::ParameterHandler &prm, const std::string &path, const std::string &value,
                 const std::string &text);

  /** Fails (LocatedInputError) if @p dir cannot be created or written,
   * without creating anything. */
  void
  check_output_directory(const std::string &dir, const EntryLocations &where);
} // namespace fsi::app

#endif
