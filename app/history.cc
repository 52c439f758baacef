// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file history.cc
 * @brief CSV and HDF5 writers of the time histories.
 */
#include "app/history.h"

#include <deal.II/base/hdf5.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <stdexcept>

namespace fsi::app
{
  HistoryColumns
  from_fluid(const std::vector<sph::HistoryColumn> &columns)
  {
    HistoryColumns c;
    c.reserve(columns.size());
    for (const auto &[name, unit, value] : columns)
      c.push_back({name, unit, value});
    return c;
  }



  History::History(const std::string &directory, const Saved *resume)
    : dir(directory)
  {
    const std::string file = directory + "/history.csv";
    if (resume)
      {
        std::error_code ec;
        const auto      size = std::filesystem::file_size(file, ec);
        if (ec || size < resume->csv_bytes)
          throw std::runtime_error("'" + file + "' is shorter than at the checkpoint (" +
                                   std::to_string(resume->csv_bytes) + " bytes)");
        std::filesystem::resize_file(file, resume->csv_bytes, ec);
        if (ec)
          throw std::runtime_error("cannot cut '" + file + "': " + ec.message());
        names     = resume->names;
        units     = resume->units;
        data      = resume->data;
        csv_bytes = resume->csv_bytes;
        csv.open(file, std::ios::app);
        csv << std::scientific << std::setprecision(10);
      }
    else
      csv.open(file);
    if (!csv)
      throw std::runtime_error("cannot write '" + file + "'");
  }



  History::History(NoFiles)
    : writes(false)
  {
  }



  History::Saved
  History::saved() const
  {
    return {names, units, data, csv_bytes};
  }



  History::~History()
  {
    // deal.II's HDF5 objects abort the program when they are released while
    // an exception propagates (their H5Sclose/H5Dclose might need MPI
    // synchronization): while unwinding, leave history.h5 as the last
    // write_hdf5() made it (Driver::write_last_state() writes it before a
    // solver failure is thrown).
    if (std::uncaught_exceptions() > 0 || !writes)
      return;
    try
      {
        write_hdf5();
      }
    catch (...)
      {
      }
  }



  void
  History::add_row(const Row &row)
  {
    if (names.empty())
      {
        for (const auto &column : row)
          {
            if (column.unit.empty())
              throw std::logic_error("History::add_row: column '" + column.name + "' has no unit");
            names.push_back(column.name);
            units.push_back(column.unit);
          }
        data.resize(names.size());
        if (writes)
          {
            for (unsigned int i = 0; i < names.size(); ++i)
              csv << (i ? "," : "") << names[i];
            csv << '\n' << std::scientific << std::setprecision(10);
          }
      }
    if (row.size() != names.size())
      throw std::logic_error("History::add_row: " + std::to_string(row.size()) + " values for " +
                             std::to_string(names.size()) + " columns");
    for (unsigned int i = 0; i < row.size(); ++i)
      if (row[i].name != names[i] || row[i].unit != units[i])
        throw std::logic_error("History::add_row: column " + std::to_string(i) + " is '" +
                               row[i].name + "' [" + row[i].unit + "], the header says '" +
                               names[i] + "' [" + units[i] + "]");
    for (unsigned int i = 0; i < row.size(); ++i)
      data[i].push_back(row[i].value);
    if (!writes)
      return;
    for (unsigned int i = 0; i < row.size(); ++i)
      csv << (i ? "," : "") << row[i].value;
    csv << '\n';
    csv.flush();
    csv_bytes = static_cast<std::uintmax_t>(csv.tellp());
  }



  void
  History::write_hdf5() const
  {
    if (!writes)
      return;
    const std::string file = dir + "/history.h5";
    const std::string tmp  = file + ".tmp";
    // deal.II's wrappers check H5Fcreate only with Assert (an abort in a
    // debug build, nothing in a release one): find an unwritable directory
    // first, as an exception.
    if (!std::ofstream(tmp))
      throw std::runtime_error("cannot write '" + file + "'");
    {
      dealii::HDF5::File h5(tmp, dealii::HDF5::File::FileAccessMode::create);
      for (unsigned int i = 0; i < names.size(); ++i)
        {
          auto set = h5.create_dataset<double>(names[i], {data[i].size()});
          // A zero-length dataset is valid HDF5 (h5py reads it as an empty
          // array); History never has one (the first row sets the columns),
          // but writing nothing into it needs no H5Dwrite.
          if (!data[i].empty())
            set.write(data[i]);
          set.set_attribute("unit", units[i]);
        }
    } // closes the file before the rename
    if (std::rename(tmp.c_str(), file.c_str()) != 0)
      throw std::runtime_error("cannot write '" + file + "'");
  }
} // namespace fsi::app
