// Initialisation and results that do not depend on how a file is written: every model of
// models/examples, models/mechanics3d-examples and models/robot-rrp that runs, and models of
// the issue's cases held in the tests, is written again with its elements, bonds, signal links
// and connections (and those of every definition and library component it uses) in shuffled
// orders, and each permuted copy's outputs must be those of the file as written, bit for bit.
// (The flattening takes elements by id and bonds by their ends, libs/dae/src/flatten.cpp, so
// the unknowns, equations, the reduction's choices and the arithmetic do not depend on the
// file's order. Before, they did: the two tanks kept an algebraic unknown in one order and not
// in another, 366 against 297 steps, and the examples' outputs differed by up to 1e-7 of their
// peak, the tumbling body's by 1e-5.)

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/model/bgm_file.h"
#include "ergon/sim/simulation.h"
#include "event_models.h"
#include "model_run.h"
#include "network_models.h"
#include "reaction_network.h"
#include "temp_dir.h"

namespace ergon::sim {
namespace {

namespace fs = std::filesystem;

// Permutations per model.
constexpr unsigned kPermutations = 3;

// Shuffles the elements, bonds, signal links and connections of `component` and of its
// definitions (recursively), with `random`.
void permute(model::Component& component, std::mt19937& random) {
  std::shuffle(component.elements.begin(), component.elements.end(), random);
  std::shuffle(component.bonds.begin(), component.bonds.end(), random);
  std::shuffle(component.signals.begin(), component.signals.end(), random);
  std::shuffle(component.connections.begin(), component.connections.end(), random);
  for (auto& entry : component.definitions)
    permute(*entry.second, random);
}

// A copy of models/ under `root`: every .bgm file permuted with the generator seeded by
// `seed` (in the order of their paths, so a seed gives one copy), every other file (tables,
// scripts) copied as it is.
void writePermutedModels(const std::string& root, unsigned seed) {
  const fs::path models(ERGON_MODELS_DIR);
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(models))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::mt19937 random(seed);
  for (const fs::path& file : files) {
    const fs::path target = fs::path(root) / fs::relative(file, models);
    fs::create_directories(target.parent_path());
    if (file.extension() != ".bgm") {
      fs::copy_file(file, target);
      continue;
    }
    model::Component component = model::loadComponentFile(file.string());
    permute(component, random);
    std::ofstream(target) << model::serializeComponent(component);
  }
}

// The model at `file` run with its own settings (to `tEnd` [s] when it is positive), library
// components from `libraryDir` (empty: the default search).
SimulationResult runWithLibrary(const std::string& file, const std::string& libraryDir,
                                double tEnd) {
  dae::BuildOptions options;
  if (!libraryDir.empty()) options.libraryDirs = {libraryDir};
  const dae::BuiltModel model = dae::buildModel(file, options);
  RunRequest request = defaultRequest(model);
  if (tEnd > 0.0) request.solver.tEnd = tEnd;
  return simulate(model, request);
}

// Every output of `permuted` is that of `written`, bit for bit, in as many steps; where one
// differs, its largest difference and its peak are reported.
void expectAgreement(const SimulationResult& written, const SimulationResult& permuted,
                     const std::string& what) {
  ASSERT_EQ(permuted.run.status, written.run.status) << what << ": " << permuted.run.message;
  ASSERT_EQ(written.table.columns, permuted.table.columns) << what;
  ASSERT_EQ(written.table.rows.size(), permuted.table.rows.size()) << what;
  EXPECT_EQ(written.run.statistics.steps, permuted.run.statistics.steps) << what;
  for (size_t c = 0; c < written.table.columns.size(); ++c) {
    double peak = 0.0, difference = 0.0;
    bool identical = true;
    for (size_t i = 0; i < written.table.rows.size(); ++i) {
      const double a = written.table.rows[i][c], b = permuted.table.rows[i][c];
      identical = identical && std::memcmp(&a, &b, sizeof a) == 0;
      peak = std::max(peak, std::fabs(a));
      difference = std::max(difference, std::fabs(b - a));
    }
    EXPECT_TRUE(identical) << what << ": output " << written.table.columns[c] << " differs by "
                           << difference << " (peak " << peak << ")";
  }
}

// A run of the model as written and of kPermutations permuted copies: `write(dir, seed)`
// writes the copy of that seed (0: as written) under `dir` and returns its path; `library`
// gives the library directory for a copy under `dir` (empty: the default search).
void checkPermutations(const std::function<std::string(const test::TempDir&, unsigned)>& write,
                       const std::function<std::string(const test::TempDir&)>& library, double tEnd,
                       const std::string& what) {
  const test::TempDir original;
  const SimulationResult written = runWithLibrary(
      write(original, 0), library ? std::string(ERGON_MODELS_DIR) + "/library" : "", tEnd);
  ASSERT_EQ(written.run.status, solver::RunStatus::Finished) << what << ": " << written.run.message;
  ASSERT_GT(written.table.rows.size(), 1u) << what;
  for (unsigned seed = 1; seed <= kPermutations; ++seed) {
    const test::TempDir dir;
    const std::string file = write(dir, seed);
    const SimulationResult permuted = runWithLibrary(file, library ? library(dir) : "", tEnd);
    expectAgreement(written, permuted, what + " (permutation " + std::to_string(seed) + ")");
  }
}

// The models/ files of the test, relative to models/; robot-forward.bgm over the 1.5 s in which
// its unstable motion follows Eq. 3 (tests/robot/forward_dynamics_test.cpp: after that its
// prismatic joint flies out, to d3 = 1300 m at 20 s, a motion no accuracy is asked of).
const char* const kModelFiles[] = {
    "examples/algebraic-loop.bgm",
    "examples/cartesian-pendulum.bgm",
    "examples/dc-motor.bgm",
    "examples/hierarchical-chain.bgm",
    "examples/mass-spring-damper.bgm",
    "examples/pendulum.bgm",
    "examples/rigid-inertias.bgm",
    "examples/series-rlc.bgm",
    "examples/signal-blocks.bgm",
    "examples/two-tanks.bgm",
    "mechanics3d-examples/arm-force.bgm",
    "mechanics3d-examples/arm-torque.bgm",
    "mechanics3d-examples/cylindrical-drop.bgm",
    "mechanics3d-examples/double-pendulum.bgm",
    "mechanics3d-examples/four-bar-free.bgm",
    "mechanics3d-examples/four-bar.bgm",
    "mechanics3d-examples/hinge-loop.bgm",
    "mechanics3d-examples/sensed-arm.bgm",
    "mechanics3d-examples/slider-crank.bgm",
    "mechanics3d-examples/spherical-loop.bgm",
    "mechanics3d-examples/spherical-pendulum.bgm",
    "mechanics3d-examples/thrown-box.bgm",
    "mechanics3d-examples/tumbling-body.bgm",
    "mechanics3d-examples/universal-pendulum.bgm",
    "robot-rrp/robot.bgm",
    "robot-rrp/robot-forward.bgm",
};

// A test name from a model's file or name ("four-bar" -> "four_bar").
std::string testName(std::string name) {
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

class PermutedModelFile : public ::testing::TestWithParam<const char*> {};

// Each model file, as written and in kPermutations shuffled orders (models/ copied whole, so
// that the library components it uses are permuted too).
TEST_P(PermutedModelFile, RunsAsWritten) {
  const std::string relative = GetParam();
  const double tEnd = relative == "robot-rrp/robot-forward.bgm" ? 1.5 : 0.0;
  checkPermutations(
      [&](const test::TempDir& dir, unsigned seed) {
        if (seed == 0) return test::modelPath(relative);
        writePermutedModels(dir.path(), seed);
        return dir.file(relative);
      },
      [](const test::TempDir& dir) { return dir.file("library"); }, tEnd, relative);
}

INSTANTIATE_TEST_SUITE_P(Models, PermutedModelFile, ::testing::ValuesIn(kModelFiles),
                         [](const ::testing::TestParamInfo<const char*>& model) {
                           return testName(fs::path(model.param).stem().string());
                         });

// Models of the issue's cases, held here: a force step whose jump lands in an algebraic
// effort (two masses on one 1-junction, index 2), a bouncing ball (a model event that
// reinitialises a momentum, its height through a gain and an integrator) and a nonlinear
// resistor network without states.
const char* const kHeldHere[] = {
    R"m({"format": "ergon-bgm", "version": 1, "name": "two-masses",
  "parameters": [{"name": "F0", "value": 3.0}, {"name": "t0", "value": 5.0}],
  "elements": [
    {"id": "dist", "kind": "Se", "e": "if(t >= t0, F0, 0)", "position": [0.0, 0.0]},
    {"id": "v", "kind": "1", "position": [1.0, 0.0]},
    {"id": "mass1", "kind": "I", "I": 1.0, "position": [2.0, 0.0]},
    {"id": "mass2", "kind": "I", "I": 3.0, "position": [2.0, 1.0]},
    {"id": "spring", "kind": "C", "C": 0.0625, "position": [3.0, 0.0]},
    {"id": "damper", "kind": "R", "R": 2.0, "position": [4.0, 0.0]}],
  "bonds": [{"from": "dist", "to": "v"}, {"from": "v", "to": "mass1"},
            {"from": "v", "to": "mass2"}, {"from": "v", "to": "spring"},
            {"from": "v", "to": "damper"}],
  "outputs": [{"name": "x", "expr": "spring.q"}, {"name": "e1", "expr": "mass1.e"}],
  "run": {"t_end": 10.0, "step": 0.01, "rtol": 1e-08, "atol": 1e-10}})m",
    R"m({"format": "ergon-bgm", "version": 1, "name": "bouncing-ball",
  "parameters": [{"name": "m", "value": 0.5}, {"name": "g", "value": 9.81},
                 {"name": "e_r", "value": 0.8}],
  "elements": [
    {"id": "gravity", "kind": "Se", "e": "-m*g", "position": [0.0, 0.0]},
    {"id": "ball", "kind": "I", "I": "m", "position": [1.0, 0.0]},
    {"id": "speed", "kind": "gain", "k": 1.0, "position": [2.0, 0.0]},
    {"id": "height", "kind": "integrator", "x0": 1.0, "position": [3.0, 0.0]}],
  "bonds": [{"from": "gravity", "to": "ball"}],
  "signals": [{"from": "ball.f", "to": "speed"}, {"from": "speed", "to": "height"}],
  "outputs": [{"name": "x", "expr": "height"}, {"name": "v", "expr": "ball.f"}],
  "events": [{"when": "height < 0", "reinit": [{"state": "ball.p", "value": "-e_r*ball.p"}]}],
  "run": {"t_end": 3.0, "step": 0.01, "rtol": 1e-09, "atol": 1e-11}})m",
    R"m({"format": "ergon-bgm", "version": 1, "name": "network",
  "elements": [
    {"id": "src", "kind": "Sf", "f": "2*sin(t)", "position": [0.0, 0.0]},
    {"id": "j", "kind": "0", "position": [1.0, 0.0]},
    {"id": "r1", "kind": "R", "R": 2.0, "position": [2.0, 0.0]},
    {"id": "r2", "kind": "R", "e": "f^3 + f", "position": [3.0, 0.0]},
    {"id": "r3", "kind": "R", "R": 5.0, "position": [4.0, 0.0]}],
  "bonds": [{"from": "src", "to": "j"}, {"from": "j", "to": "r1"}, {"from": "j", "to": "r2"},
            {"from": "j", "to": "r3"}],
  "outputs": [{"name": "u", "expr": "j.e"}, {"name": "i2", "expr": "r2.f"}],
  "run": {"t_end": 2.0, "step": 0.1}})m",
};

// Every held model: those above, and those of the other tests of the issue's cases (the
// loop through a TF and the C || R behind a flow source whose algebraic unknowns jump at a
// time event, the thermostat with hysteresis, a pulse shorter than IDA's step into a
// mass-spring-damper, the reaction network at K_B = 2.0001).
std::vector<std::string> heldModels() {
  std::vector<std::string> models(std::begin(kHeldHere), std::end(kHeldHere));
  models.push_back(test_models::tfLoop());
  models.push_back(test_models::parallelRc());
  models.push_back(test_models::thermostat());
  models.push_back(test_models::massSpringDamper(
      "5*pulse(1.1, 0.2)", R"({"t_end": 3.0, "step": 0.5, "rtol": 1e-08, "atol": 1e-10})"));
  models.push_back(test_models::reactionNetwork());
  return models;
}

class PermutedHeldModel : public ::testing::TestWithParam<std::string> {};

// Each held model, as written and in kPermutations shuffled orders.
TEST_P(PermutedHeldModel, RunsAsWritten) {
  const model::Component written = model::parseComponent(GetParam(), "held.bgm");
  checkPermutations(
      [&](const test::TempDir& dir, unsigned seed) {
        model::Component component = written;
        std::mt19937 random(seed);
        if (seed > 0) permute(component, random);
        const std::string file = dir.file("held.bgm");
        std::ofstream(file) << model::serializeComponent(component);
        return file;
      },
      {}, 0.0, written.name);
}

INSTANTIATE_TEST_SUITE_P(Issue17, PermutedHeldModel, ::testing::ValuesIn(heldModels()),
                         [](const ::testing::TestParamInfo<std::string>& model) {
                           return testName(model::parseComponent(model.param, "held.bgm").name);
                         });

}  // namespace
}  // namespace ergon::sim
