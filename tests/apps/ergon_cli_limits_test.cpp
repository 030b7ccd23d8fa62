// Hostile model files through the ergon program: long chains of parameters build, parameters
// that are not finite are refused by check and run alike naming the parameter and its
// expression, and errors about huge or deeply nested input are one short line on stderr.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ergon/base/file_io.h"
#include "ergon_process.h"

namespace {

using ergon::test::TempDir;
using Result = ergon::test::ProcessResult;

// Runs ergon with `args`, capturing stdout, stderr and the exit status.
Result ergon(const std::vector<std::string>& args) {
  return ergon::test::runErgon(args);
}

// Writes `text` to `path`.
void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// An error: exit status 2 (bad input, not a crash), nothing on stdout, one short line on
// stderr containing `what`.
void expectOneShortLine(const Result& r, const std::string& what) {
  EXPECT_EQ(r.status, 2) << r.err.substr(0, 300);
  EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 300);
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err.substr(0, 300);
  EXPECT_LT(r.err.size(), 500u) << r.err.substr(0, 300);
  EXPECT_TRUE(contains(r.err, what)) << "expected \"" << what << "\" in: " << r.err.substr(0, 500);
}

// A model: an effort source set to `e` driving a resistor, with the given parameters.
std::string model(const std::string& parameters, const std::string& e) {
  return R"({"format": "ergon-bgm", "version": 1, "parameters": [)" + parameters +
         R"(], "elements": [{"id": "s", "kind": "Se", "e": )" + e +
         R"(}, {"id": "r", "kind": "R", "R": 1}], "bonds": [{"from": "s", "to": "r"}]})";
}

// 100000 parameters each defined by the next one in the file (the crash of the issue was at
// 3500): ergon check evaluates them all.
TEST(ErgonCliLimits, LongParameterChainChecks) {
  TempDir dir;
  const int n = 100000;
  std::string ps;
  for (int k = 0; k < n; ++k)
    ps += (k ? ", " : "") + std::string(R"({"name": "p)") + std::to_string(k) + R"(", "value": )" +
          (k + 1 < n ? "\"p" + std::to_string(k + 1) + " + 1\"" : std::string("1")) + "}";
  const std::string file = dir.file("chain.bgm");
  writeText(file, model(ps, "\"p0\""));
  const Result r = ergon({"check", file});
  EXPECT_EQ(r.status, 0) << r.err.substr(0, 300);
  EXPECT_TRUE(contains(r.out, "OK")) << r.out;
}

// The four values of the issue: check and run refuse each, naming the file, the parameter and
// its expression (before, check passed and the run failed naming an equation).
TEST(ErgonCliLimits, NonFiniteParametersAreRefused) {
  TempDir dir;
  const std::string file = dir.file("nonfinite.bgm");
  for (const std::string value : {"0/0", "1/0", "1e308*10", "sqrt(-1)"}) {
    writeText(file, model(R"({"name": "k", "value": ")" + value + R"("})", "\"k\""));
    const std::string what = file + ": parameter \"k\" = \"" + value + "\" is not finite";
    expectOneShortLine(ergon({"check", file}), what);
    expectOneShortLine(ergon({"run", file, "--t-end", "0.1"}), what);
  }
}

// A 500 KB expression nested too deeply: the message quotes about 200 characters of it.
TEST(ErgonCliLimits, NestingErrorOfAHugeExpressionIsOneShortLine) {
  TempDir dir;
  const std::string file = dir.file("huge.bgm");
  std::string text(500000, ' ');
  text += std::string(1000, '(') + "1" + std::string(1000, ')');
  writeText(file, model(R"({"name": "k", "value": ")" + text + R"("})", "\"k\""));
  expectOneShortLine(ergon({"check", file}), "at character " + std::to_string(500000 + 200 + 1) +
                                                 ": expression nested too deeply");
}

// JSON nested 100000 deep: one line naming the line and column.
TEST(ErgonCliLimits, DeeplyNestedJsonIsOneShortLine) {
  TempDir dir;
  const std::string file = dir.file("deep.bgm");
  std::string nested;
  for (int k = 0; k < 100000; ++k)
    nested += "{\"definitions\": {\"D\": ";
  nested += "{}";
  for (int k = 0; k < 100000; ++k)
    nested += "}}";
  writeText(file, R"({"format": "ergon-bgm", "version": 1, "definitions": {"D": )" + nested + "}}");
  expectOneShortLine(ergon({"check", file}), file + ":1:");
  expectOneShortLine(ergon({"check", file}), "JSON objects and arrays nested more than 256 deep");
}

}  // namespace
