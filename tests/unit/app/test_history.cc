// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file test_history.cc
 * @brief app::History: history.h5 through deal.II's HDF5 wrappers holds each
 *        column's values at full precision and its unit; no rows, a changed
 *        unit and an unwritable directory.
 */
#include "app/history.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace fsi;
using app::History;

namespace
{
  /** A fresh empty directory under the test's working directory. */
  std::string
  fresh_directory(const std::string &name)
  {
    const std::filesystem::path dir = std::filesystem::current_path() / ("history_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
  }

  std::string
  first_line(const std::string &file)
  {
    std::ifstream in(file);
    std::string   line;
    std::getline(in, line);
    return line;
  }
} // namespace



TEST(History, Hdf5HoldsEachColumnWithItsUnitAndFullPrecision)
{
  const std::string dir = fresh_directory("columns");
  {
    History h(dir);
    h.add_row({{"time", "s", 0.}, {"E_K", "J/m", 1. / 3.}, {"n_particles", "1", 12.}});
    h.add_row({{"time", "s", 1e-3}, {"E_K", "J/m", 2. / 3.}, {"n_particles", "1", 12.}});
    h.write_hdf5();
  }
  EXPECT_EQ(first_line(dir + "/history.csv"), "time,E_K,n_particles");
  EXPECT_FALSE(std::filesystem::exists(dir + "/history.h5.tmp"));

  dealii::HDF5::File h5(dir + "/history.h5", dealii::HDF5::File::FileAccessMode::open);
  auto               e = h5.open_dataset("E_K");
  EXPECT_EQ(e.get_dimensions(), std::vector<hsize_t>{2});
  EXPECT_EQ(e.read<std::vector<double>>(), (std::vector<double>{1. / 3., 2. / 3.}));
  EXPECT_EQ(e.get_attribute<std::string>("unit"), "J/m");
  EXPECT_EQ(h5.open_dataset("time").get_attribute<std::string>("unit"), "s");
  EXPECT_EQ(h5.open_dataset("n_particles").get_attribute<std::string>("unit"), "1");
}



TEST(History, Hdf5BeforeTheFirstRowHasNoDataset)
{
  // A run that stops before its first row (the destructor writes history.h5).
  const std::string dir = fresh_directory("empty");
  {
    History h(dir);
  }
  ASSERT_TRUE(std::filesystem::exists(dir + "/history.h5"));
  // A valid HDF5 file whose root group has no member (the wrappers cannot
  // list a group's members: the C API counts them).
  const hid_t f = H5Fopen((dir + "/history.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5G_info_t info;
  EXPECT_GE(H5Gget_info(f, &info), 0);
  EXPECT_EQ(info.nlinks, 0u);
  H5Fclose(f);
}



TEST(History, DestructorWhileUnwindingLeavesTheLastHdf5)
{
  // deal.II's HDF5 objects abort when released during unwinding: the
  // destructor must not write then (a solver failure writes before it throws).
  const std::string dir = fresh_directory("unwinding");
  EXPECT_THROW(
    {
      History h(dir);
      h.add_row({{"time", "s", 0.}});
      h.write_hdf5();
      h.add_row({{"time", "s", 1.}});
      throw std::runtime_error("solver failure");
    },
    std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir + "/history.h5.tmp"));
  dealii::HDF5::File h5(dir + "/history.h5", dealii::HDF5::File::FileAccessMode::open);
  EXPECT_EQ(h5.open_dataset("time").read<std::vector<double>>(), std::vector<double>{0.});
}



TEST(History, ColumnsMustKeepTheirNamesAndUnits)
{
  const std::string dir = fresh_directory("units");
  History           h(dir);
  h.add_row({{"time", "s", 0.}, {"Fx", "N/m", 1.}});
  EXPECT_THROW(h.add_row({{"time", "s", 1.}, {"Fx", "N", 1.}}), std::logic_error);
  EXPECT_THROW(h.add_row({{"time", "s", 1.}, {"Fy", "N/m", 1.}}), std::logic_error);
  EXPECT_THROW(h.add_row({{"time", "s", 1.}}), std::logic_error);
  EXPECT_EQ(h.column_units(), (std::vector<std::string>{"s", "N/m"}));
}



TEST(History, ColumnWithoutUnitIsRefused)
{
  History h(fresh_directory("no_unit"));
  EXPECT_THROW(h.add_row({{"time", "", 0.}}), std::logic_error);
}



TEST(History, UnwritableDirectoryThrows)
{
  const std::string dir = fresh_directory("gone");
  History           h(dir);
  h.add_row({{"time", "s", 0.}});
  std::filesystem::remove_all(dir);
  EXPECT_THROW(h.write_hdf5(), std::runtime_error);
}



TEST(History, FluidColumnsKeepNameUnitAndValue)
{
  const std::vector<sph::HistoryColumn> fluid = {{"E_P", "J/m", -2.5}, {"v_max", "m/s", 0.75}};
  const HistoryColumns                  c     = app::from_fluid(fluid);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[1].name, "v_max");
  EXPECT_EQ(c[1].unit, "m/s");
  EXPECT_EQ(c[1].value, 0.75);
}
