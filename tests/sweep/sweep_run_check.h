#pragma once
// A sweep's run files against ergon run: each run's file is byte for byte what `ergon run
// MODEL --set NAME=VALUE ...` writes for the values in the summary.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "ergon/base/file_io.h"
#include "ergon/sweep/csv_compare.h"
#include "ergon_process.h"
#include "model_run.h"

namespace ergon::test {

/// Checks every run of the sweep in DIR against ergon run MODEL --set NAME=VALUE ... (values
/// from the summary, in their exact text), with `extra` run options: the same file, and ergon
/// run's status 0 exactly where the summary says "ok" (a failed run writes the samples it has).
/// Returns how many runs the summary has.
inline int expectRunsAsErgonRun(const std::string& model, const std::string& dir,
                                const std::vector<std::string>& extra) {
  std::stringstream summary(readFile(dir + "/summary.csv"));
  std::string header;
  std::getline(summary, header);
  const std::vector<std::string> names = sweep::splitCsvLine(header);
  const size_t statusAt = std::find(names.begin(), names.end(), "status") - names.begin();
  TempDir scratch;
  int runs = 0;
  for (std::string line; std::getline(summary, line); ++runs) {
    const std::vector<std::string> f = sweep::splitCsvLine(line);
    std::vector<std::string> args = {"run", model, "-q", "-o", scratch.file("one.csv")};
    for (size_t k = 1; k < statusAt; ++k) {
      args.push_back("--set");
      args.push_back(names[k] + "=" + f[k]);
    }
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = runErgon(args);
    EXPECT_EQ(r.status == 0, f[statusAt] == "ok") << line << "\n" << r.err;
    char file[32];
    std::snprintf(file, sizeof file, "/runs/run-%06d.csv", std::stoi(f[0]));
    EXPECT_EQ(readFile(dir + file), readFile(scratch.file("one.csv"))) << line;
  }
  EXPECT_GT(runs, 0);
  return runs;
}

}  // namespace ergon::test
