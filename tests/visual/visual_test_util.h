#pragma once
// Helpers shared by the ergon-visual tests: the program as a child process, scratch
// directories, the paper's equations, PNG images read back.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "ergon/base/display.h"
#include "ergon/ipc/child_process.h"
#include "reference_robot.h"

namespace ergon::visual::test {

/// The repository's top directory (the mesh root of the robot script).
inline std::string repositoryDir() {
  return std::filesystem::canonical(ERGON_VISUAL_REPO_DIR).string();
}
/// The RRP robot's visual script.
inline std::string robotScript() {
  return repositoryDir() + "/models/robot-rrp/robot.visual";
}

/// The columns of a CSV file that ergon run wrote, by name (the header row, then numbers; an
/// empty cell is NaN).
inline std::map<std::string, std::vector<double>> csvColumns(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');)
    names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (size_t c = 0; c < names.size() && std::getline(row, cell, ','); ++c)
      columns[names[c]].push_back(cell.empty() ? std::nan("") : std::stod(cell));
  }
  return columns;
}

/// A directory in the temporary directory unique to this process and `name`, removed at the end.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("ergon-visual-" + std::to_string(::getpid()) + "-" + name)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// A robot script of primitives (the RRP robot's joints, a box base and a rod) named NAME,
/// written as DIR/NAME.visual, so that its window's name "ergon-visual: NAME" is the caller's
/// alone (a window of an earlier test may still be closing); returns the file.
inline std::string writePrimitiveScript(const ScratchDir& dir, const std::string& name) {
  const std::string file = dir.file(name + ".visual");
  std::ofstream(file) << "robot " << name << "\n"
                      << "joint 1 revolute name theta1 axis 0 0 1 point 0 0 0\n"
                         "joint 2 revolute name theta2 axis 1 0 0 point 0 0 0.093\n"
                         "joint 3 prismatic name d3 axis 0 1 0 point 0 0 0.138\n"
                         "part base box 0.2 0.2 0.05 link 0\n"
                         "part rod cylinder 0.01 0.4 link 3 position 0 0.2 0.138 axes 1 0 0 0 0 1\n"
                         "tip 0 0.2 0.138\n";
  return file;
}

/// ergon-visual running with `args`, its stdout and stderr going to `outputFile`; killed
/// (SIGKILL) and reaped at the end unless it exited (an ipc::ChildProcess).
class Visualizer {
 public:
  Visualizer(const std::vector<std::string>& args, const std::string& outputFile)
      : outputFile_(outputFile), process_(withProgram(args), outputFile) {}

  /// Kills the program (SIGKILL) and reaps it.
  void kill() { process_.kill(); }
  /// Waits up to `timeoutMs` for the program to exit: its exit status, 128 + signal, or -1.
  int wait(int timeoutMs = 30000) { return process_.wait(std::chrono::milliseconds(timeoutMs)); }
  /// What it wrote so far (stdout and stderr).
  std::string output() const {
    std::ifstream in(outputFile_);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

 private:
  static std::vector<std::string> withProgram(const std::vector<std::string>& args) {
    std::vector<std::string> all{ERGON_VISUAL_EXE};
    all.insert(all.end(), args.begin(), args.end());
    return all;
  }
  std::string outputFile_;
  ipc::ChildProcess process_;
};

/// How often `text` occurs in `in`.
inline int occurrences(const std::string& in, const std::string& text) {
  int n = 0;
  for (std::size_t at = in.find(text); at != std::string::npos; at = in.find(text, at + 1))
    ++n;
  return n;
}

/// Waits up to `timeoutMs` until the visualizer's output holds `text` `count` times.
inline bool waitForOutput(const Visualizer& vis, const std::string& text, int count = 1,
                          int timeoutMs = 5000) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
  while (std::chrono::steady_clock::now() < end) {
    if (occurrences(vis.output(), text) >= count) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// Runs ergon-visual to its end: {exit status, output}.
inline std::pair<int, std::string> runVisualizer(const std::vector<std::string>& args,
                                                 const std::string& outputFile,
                                                 int timeoutMs = 60000) {
  Visualizer v(args, outputFile);
  const int status = v.wait(timeoutMs);
  return {status, v.output()};
}

/// Runs `command` (the program, then its arguments) to its end, its output into `outputFile`:
/// {exit status, output}.
inline std::pair<int, std::string> runProgram(const std::vector<std::string>& command,
                                              const std::string& outputFile,
                                              int timeoutMs = 120000) {
  ipc::ChildProcess child(command, outputFile);
  const int status = child.wait(std::chrono::milliseconds(timeoutMs));
  std::ifstream log(outputFile);
  return {status,
          std::string(std::istreambuf_iterator<char>(log), std::istreambuf_iterator<char>())};
}

/// What ergon-visual --power printed at the snapshot at `t` (as it prints the time): "power at
/// t = T s: E1 P1 W, E2 P2 W, ... (colour bar -S .. S W)" read as {P1, P2, ..., S} [W] for the
/// efforts `names`; empty when the line or a name is not there.
inline std::vector<double> printedPower(const std::string& output, const std::string& t,
                                        const std::vector<std::string>& names) {
  const std::string head = "power at t = " + t + " s: ";
  const size_t at = output.find(head);
  if (at == std::string::npos) return {};
  const std::string line = output.substr(at, output.find('\n', at) - at);
  std::vector<double> values;
  for (const std::string& name : names) {
    const size_t p = line.find(" " + name + " ");
    if (p == std::string::npos) return {};
    values.push_back(std::strtod(line.c_str() + p + name.size() + 2, nullptr));
  }
  const size_t bar = line.find(" .. ");
  if (bar == std::string::npos) return {};
  values.push_back(std::strtod(line.c_str() + bar + 4, nullptr));
  return values;
}

using ergon::test::kL1;
using ergon::test::kL2;
using ergon::test::kL3;
using ergon::test::kPi;
using ergon::test::tipEq2;
using ergon::test::trajectoryEq3;

}  // namespace ergon::visual::test
