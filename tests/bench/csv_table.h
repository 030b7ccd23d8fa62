#pragma once
// A numeric CSV file as `ergon run` writes it (a header of names, then rows of numbers), read
// whole, for the benchmarks' comparison programs.

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ergon::bench {

/// Columns by name, values row by row (an empty field reads as NaN).
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  /// Index of the column `name`, or -1.
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    return -1;
  }
};

/// Reads `path`; throws std::runtime_error naming the file and line on anything malformed.
inline CsvTable readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  CsvTable table;
  std::string line;
  // Header.
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty file");
  {
    std::stringstream header(line);
    std::string name;
    while (std::getline(header, name, ','))
      table.columns.push_back(name);
  }
  // Rows: as many fields as names, each a number or empty.
  for (int lineNumber = 2; std::getline(in, line); ++lineNumber) {
    std::vector<double> row;
    std::size_t begin = 0;
    while (begin <= line.size()) {
      std::size_t end = line.find(',', begin);
      if (end == std::string::npos) end = line.size();
      const std::string field = line.substr(begin, end - begin);
      char* stop = nullptr;
      const double v =
          field.empty() ? std::strtod("nan", nullptr) : std::strtod(field.c_str(), &stop);
      if (!field.empty() && *stop != '\0')
        throw std::runtime_error(path + ":" + std::to_string(lineNumber) +
                                 ": not a number: " + field);
      row.push_back(v);
      begin = end + 1;
    }
    if (row.size() != table.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(lineNumber) + ": " +
                               std::to_string(row.size()) + " fields, the header has " +
                               std::to_string(table.columns.size()));
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace ergon::bench
