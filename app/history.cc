// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file history.cc
 * @brief CSV and HDF5 writers of the time histories.
 */
#include "app/history.h"

#include <hdf5.h>

#include <cstdio>
#include <iomanip>
#include <stdexcept>

namespace fsi::app
{
  History::History(const std::string &directory)
    : dir(directory)
    , csv(directory + "/history.csv")
  {
    if (!csv)
      throw std::runtime_error("cannot write '" + directory + "/history.csv'");
  }



  History::~History()
  {
    try
      {
        write_hdf5();
      }
    catch (...)
      {}
  }



  void
  History::add_row(const Row &row)
  {
    if (names.empty())
      {
        for (const auto &[name, value] : row)
          names.push_back(name);
        data.resize(names.size());
        for (unsigned int i = 0; i < names.size(); ++i)
          csv << (i ? "," : "") << names[i];
        csv << '\n' << std::scientific << std::setprecision(10);
      }
    if (row.size() != names.size())
      throw std::logic_error("History::add_row: " + std::to_string(row.size()) +
                             " values for " + std::to_string(names.size()) + " columns");
    for (unsigned int i = 0; i < row.size(); ++i)
      {
        if (row[i].first != names[i])
          throw std::logic_error("History::add_row: column " + std::to_string(i) + " is '" +
                                 row[i].first + "', the header says '" + names[i] + "'");
        csv << (i ? "," : "") << row[i].second;
        data[i].push_back(row[i].second);
      }
    csv << '\n';
    csv.flush();
  }



  void
  History::write_hdf5() const
  {
    const std::string file = dir + "/history.h5";
    const std::string tmp  = file + ".tmp";
    const hid_t       f    = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0)
      throw std::runtime_error("cannot write '" + file + "'");
    for (unsigned int i = 0; i < names.size(); ++i)
      {
        const hsize_t n     = data[i].size();
        const hid_t   space = H5Screate_simple(1, &n, nullptr);
        const hid_t   set   = H5Dcreate2(f, names[i].c_str(), H5T_NATIVE_DOUBLE, space,
                                       H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        if (n > 0)
          H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data[i].data());
        H5Dclose(set);
        H5Sclose(space);
      }
    H5Fclose(f);
    std::rename(tmp.c_str(), file.c_str());
  }
} // namespace fsi::app
