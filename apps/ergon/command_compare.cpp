// ergon compare: differences between two runs' CSV files, per column and as paths in space.

#include <iostream>

#include "command_line.h"
#include "ergon/sweep/csv_compare.h"

namespace ergon::cli {

namespace {

// "a,b,c" as its names ("" gives none).
std::vector<std::string> names(const std::string& text) {
  return text.empty() ? std::vector<std::string>{} : sweep::splitCsvLine(text);
}

}  // namespace

int compareCommand(const CommandLine& cl) {
  const sim::ResultTable a = sweep::readCsvTable(cl.model);
  const sim::ResultTable b = sweep::readCsvTable(cl.second);
  const sweep::Comparison c = sweep::compareTables(a, b, names(cl.columns), names(cl.path));
  std::cout << (cl.json ? sweep::comparisonJson(c) : sweep::comparisonText(c));
  return 0;
}

}  // namespace ergon::cli
