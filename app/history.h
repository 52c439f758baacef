// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file history.h
 * @brief Time histories: history.csv (one header row) and history.h5 (one dataset per column).
 */
#ifndef FSI_APP_HISTORY_H
#define FSI_APP_HISTORY_H

#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace fsi::app
{
  class History
  {
  public:
    /** A row: (column name, value), in the order of the columns. */
    using Row = std::vector<std::pair<std::string, double>>;

    /** Opens DIR/history.csv (the header is the first row's names). */
    explicit History(const std::string &directory);
    ~History();

    /** Appends one row and flushes the CSV. The first row sets the columns
     * (and writes the header); every later row must have the same names in
     * the same order. */
    void add_row(const Row &row);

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

#endif
