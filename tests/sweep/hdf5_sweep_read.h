#pragma once
// Reading a sweep's HDF5 file back with the HDF5 C API, and checking it against the files of
// the same sweep written as CSV (ergon sweep without --hdf5).

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "ergon/base/file_io.h"
#include "ergon/sweep/csv_compare.h"

namespace ergon::test {

/// The variable-length UTF-8 string type the sweep writes.
inline hid_t newStringType() {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

/// A dataset's 1-D string attribute.
inline std::vector<std::string> readStringAttribute(hid_t object, const char* name) {
  const hid_t attribute = H5Aopen(object, name, H5P_DEFAULT);
  EXPECT_GE(attribute, 0) << name;
  if (attribute < 0) return {};
  const hid_t space = H5Aget_space(attribute);
  const auto n = static_cast<size_t>(H5Sget_simple_extent_npoints(space));
  const hid_t type = newStringType();
  std::vector<char*> pointers(n, nullptr);
  EXPECT_GE(H5Aread(attribute, type, pointers.data()), 0);
  std::vector<std::string> texts;
  for (char* p : pointers)
    texts.emplace_back(p ? p : "(none)");
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, pointers.data());
  H5Tclose(type);
  H5Sclose(space);
  H5Aclose(attribute);
  return texts;
}

/// One field of /summary, every record: numbers as doubles.
inline std::vector<double> readSummaryNumbers(hid_t file, const std::string& field) {
  const hid_t data = H5Dopen2(file, "summary", H5P_DEFAULT);
  const hid_t space = H5Dget_space(data);
  const auto n = static_cast<size_t>(H5Sget_simple_extent_npoints(space));
  const hid_t type = H5Tcreate(H5T_COMPOUND, sizeof(double));
  H5Tinsert(type, field.c_str(), 0, H5T_NATIVE_DOUBLE);
  std::vector<double> values(n);
  EXPECT_GE(H5Dread(data, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0) << field;
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(data);
  return values;
}

/// One text field of /summary, every record.
inline std::vector<std::string> readSummaryTexts(hid_t file, const std::string& field) {
  const hid_t data = H5Dopen2(file, "summary", H5P_DEFAULT);
  const hid_t space = H5Dget_space(data);
  const auto n = static_cast<size_t>(H5Sget_simple_extent_npoints(space));
  const hid_t text = newStringType();
  const hid_t type = H5Tcreate(H5T_COMPOUND, sizeof(char*));
  H5Tinsert(type, field.c_str(), 0, text);
  std::vector<char*> pointers(n, nullptr);
  EXPECT_GE(H5Dread(data, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), 0) << field;
  std::vector<std::string> texts;
  for (char* p : pointers)
    texts.emplace_back(p ? p : "(none)");
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, pointers.data());
  H5Tclose(type);
  H5Tclose(text);
  H5Sclose(space);
  H5Dclose(data);
  return texts;
}

/// Two numbers equal, NaN (an empty CSV field) equal to NaN.
inline bool sameNumber(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

/// `h5` (a sweep's sweep.h5) holds what `csvDir` (the same sweep as CSV files) holds: each
/// run's dataset has its CSV's columns and values, /summary every field of summary.csv.
inline void expectHdf5AsCsv(const std::string& h5, const std::string& csvDir) {
  const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0) << h5;
  std::stringstream summary(readFile(csvDir + "/summary.csv"));
  std::string header;
  std::getline(summary, header);
  const std::vector<std::string> names = sweep::splitCsvLine(header);
  std::vector<std::string> lines;
  for (std::string line; std::getline(summary, line);)
    lines.push_back(line);
  ASSERT_FALSE(lines.empty());

  // Every run: its dataset equals its CSV file, or neither is there.
  for (size_t r = 0; r < lines.size(); ++r) {
    char run[64];
    std::snprintf(run, sizeof run, "runs/run-%06zu", r + 1);
    const std::string csv = csvDir + "/" + run + ".csv";
    const bool hasCsv = std::filesystem::exists(csv);
    EXPECT_EQ(H5Lexists(file, run, H5P_DEFAULT) > 0, hasCsv) << run;
    if (!hasCsv) continue;
    const sim::ResultTable table = sweep::readCsvTable(csv);
    const hid_t data = H5Dopen2(file, run, H5P_DEFAULT);
    ASSERT_GE(data, 0) << run;
    EXPECT_EQ(readStringAttribute(data, "columns"), table.columns) << run;
    const hid_t space = H5Dget_space(data);
    hsize_t dims[2] = {0, 0};
    ASSERT_EQ(H5Sget_simple_extent_ndims(space), 2) << run;
    H5Sget_simple_extent_dims(space, dims, nullptr);
    ASSERT_EQ(dims[0], table.rows.size()) << run;
    ASSERT_EQ(dims[1], table.columns.size()) << run;
    std::vector<double> values(dims[0] * dims[1]);
    if (!values.empty()) {
      ASSERT_GE(H5Dread(data, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
    }
    size_t differ = 0;
    for (size_t i = 0; i < dims[0]; ++i)
      for (size_t j = 0; j < dims[1]; ++j)
        if (!sameNumber(values[i * dims[1] + j], table.rows[i][j])) ++differ;
    EXPECT_EQ(differ, 0u) << run;
    H5Sclose(space);
    H5Dclose(data);
  }

  // The summary: every field but the message as in summary.csv (the message may be quoted
  // there: the line must hold it).
  for (size_t k = 0; k + 1 < names.size(); ++k) {
    const bool text = names[k] == "status";
    const std::vector<double> numbers =
        text ? std::vector<double>{} : readSummaryNumbers(file, names[k]);
    const std::vector<std::string> texts =
        text ? readSummaryTexts(file, names[k]) : std::vector<std::string>{};
    ASSERT_EQ(text ? texts.size() : numbers.size(), lines.size()) << names[k];
    for (size_t r = 0; r < lines.size(); ++r) {
      const std::string field = sweep::splitCsvLine(lines[r])[k];
      if (text) {
        EXPECT_EQ(texts[r], field) << names[k] << " of run " << r + 1;
      } else {
        const double expected =
            field.empty() ? (names[k] == "steps" ? -1.0 : std::nan("")) : std::stod(field);
        EXPECT_TRUE(sameNumber(numbers[r], expected))
            << names[k] << " of run " << r + 1 << ": " << numbers[r] << " vs " << field;
      }
    }
  }
  ASSERT_EQ(names.back(), "message");
  const std::vector<std::string> messages = readSummaryTexts(file, "message");
  for (size_t r = 0; r < lines.size(); ++r)
    EXPECT_NE(lines[r].find(messages[r]), std::string::npos) << lines[r];
  H5Fclose(file);
}

}  // namespace ergon::test
