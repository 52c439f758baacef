// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file history.h
 * @brief Time histories: history.csv (one header row) and history.h5 (one dataset per column).
 */
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace fsi::app
{
  class History
  {
  public:
    /** Opens DIR/history.csv and writes the header; the first column is "time". */
    History(const std::string &directory, const std::vector<std::string> &columns);
    ~History();

    /** Appends one row (as many values as columns) and flushes the CSV. */
    void add_row(const std::vector<double> &values);

    /** Rewrites DIR/history.h5 with every row so far. */
    void write_hdf5() const;

    const std::vector<std::string> &columns() const { return names; }

  private:
    std::string                      dir;
    std::vector<std::string>         names;
    std::vector<std::vector<double>> data;   ///< data[column][row]
    std::ofstream                    csv;
  };
} // namespace fsi::app
