#pragma once
// Running the ergon program from a test: a scratch directory, and the program run with
// arguments, its standard output, standard error and exit status captured.

#include <sys/wait.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "ergon/base/file_io.h"
#include "temp_dir.h"

namespace ergon::test {

/// What a program run gave: its exit status (-1 when it did not exit) and its output.
struct ProcessResult {
  int status = -1;
  std::string out, err;
};

/// `s` quoted for sh.
inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs build/bin/ergon with `args` (no standard input), capturing everything.
inline ProcessResult runErgon(const std::vector<std::string>& args) {
  TempDir dir;
  const std::string out = dir.file("stdout"), err = dir.file("stderr");
  std::string command = shellQuote(ERGON_BIN_DIR "/ergon");
  for (const auto& a : args)
    command += " " + shellQuote(a);
  command += " </dev/null >" + shellQuote(out) + " 2>" + shellQuote(err);
  const int raw = std::system(command.c_str());
  ProcessResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

}  // namespace ergon::test
