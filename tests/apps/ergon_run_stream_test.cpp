// ergon run streams its samples: a run of 5 million samples in a process limited to 1.5 GB of
// address space writes the whole file (the rows go to the file as they are made; nothing of
// them stays in memory), and the output file keeps its old bytes until the run has ended.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "ergon/base/file_io.h"

namespace {

namespace fs = std::filesystem;

const std::string kErgon = ERGON_BIN_DIR "/ergon";

// x' = 1 from 0: x = t at every sample.
const char* kRamp = R"({"format": "ergon-bgm", "version": 1, "name": "ramp",
 "elements": [{"id": "one", "kind": "expr", "expr": "1"}, {"id": "x", "kind": "integrator", "x0": 0}],
 "signals": [{"from": "one", "to": "x"}],
 "outputs": [{"name": "x", "expr": "x"}]})";

// A scratch directory, removed at the end.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("ergon-stream-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

// Runs `command` under sh; its exit status (-1 when it did not exit).
int shell(const std::string& command) {
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST(ErgonRunStream, FiveMillionSamplesInALimitedAddressSpace) {
  Scratch scratch;
  const fs::path model = scratch.dir / "ramp.bgm";
  const fs::path csv = scratch.dir / "ramp.csv";
  ergon::writeFileAtomically(model.string(), kRamp);
  // 1.5 GB of address space: the old program, which kept every sample, needed about 130 MB
  // per million samples and would have run out; the streaming one needs a few MB in all.
  const std::string command = "ulimit -v 1500000 && '" + kErgon + "' run '" + model.string() +
                              "' --t-end 5 --step 1e-6 -q -o '" + csv.string() + "'";
  ASSERT_EQ(shell(command), 0) << command;

  // Every row is there, in order, with x = t (to the integrator's rounding).
  std::ifstream in(csv);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "t,x");
  long rows = 0;
  std::string last;
  while (std::getline(in, line)) {
    if (rows % 1000000 == 0) {
      const double t = std::strtod(line.c_str(), nullptr);
      EXPECT_NEAR(t, static_cast<double>(rows) * 1e-6, 1e-12) << line;
      EXPECT_NEAR(std::strtod(line.c_str() + line.find(',') + 1, nullptr), t, 1e-9) << line;
    }
    last = line;
    ++rows;
  }
  EXPECT_EQ(rows, 5000001);
  EXPECT_EQ(last, "5,5");
}

// The output file is replaced only when the run has ended: a run that cannot start (an
// invalid step) leaves the old file as it was, and no temporary beside it.
TEST(ErgonRunStream, TheOldFileStaysUntilTheRunHasEnded) {
  Scratch scratch;
  const fs::path model = scratch.dir / "ramp.bgm";
  const fs::path csv = scratch.dir / "out.csv";
  ergon::writeFileAtomically(model.string(), kRamp);
  ergon::writeFileAtomically(csv.string(), "old\n");
  EXPECT_NE(shell("'" + kErgon + "' run '" + model.string() + "' --step -1 -q -o '" + csv.string() +
                  "' 2>/dev/null"),
            0);
  EXPECT_EQ(ergon::readFile(csv.string()), "old\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(scratch.dir))
    ++entries;
  EXPECT_EQ(entries, 2) << "a temporary was left beside the file";
  // A run that ends replaces it.
  ASSERT_EQ(shell("'" + kErgon + "' run '" + model.string() + "' --t-end 1 --step 0.5 -q -o '" +
                  csv.string() + "'"),
            0);
  const std::string text = ergon::readFile(csv.string());
  EXPECT_EQ(text.rfind("t,x\n0,0\n0.5,0.5\n1,", 0), 0u) << text;
  EXPECT_NEAR(std::strtod(text.c_str() + text.rfind(',') + 1, nullptr), 1.0, 1e-12) << text;
}

}  // namespace
