// ergon compare: differences between two runs' CSV files, per column and as paths in space.

#include <iostream>

#include "command_line.h"
#include "ergon/sweep/csv_compare.h"

namespace ergon::cli {

namespace {

// "a,b,c" as its names ("" gives none).
std::vector<std::string> splitNames(const std::string& text) {
  std::vector<std::string> names;
  if (text.empty()) return names;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    names.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return names;
    start = comma + 1;
  }
}

}  // namespace

int compareCommand(const CommandLine& cl) {
  const sim::ResultTable a = sweep::readCsvTable(cl.model);
  const sim::ResultTable b = sweep::readCsvTable(cl.second);
  const sweep::Comparison c =
      sweep::compareTables(a, b, splitNames(cl.columns), splitNames(cl.path));
  std::cout << (cl.json ? sweep::comparisonJson(c) : sweep::comparisonText(c));
  return 0;
}

}  // namespace ergon::cli
