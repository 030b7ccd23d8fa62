// The ergon command-line program: help, check, equations and run on the example model,
// option handling, and one-line error messages with a nonzero exit status.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ergon/base/file_io.h"
#include "ergon/geometry/mass_properties.h"
#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_reader.h"
#include "ergon/geometry/stl_writer.h"
#include "ergon_process.h"

namespace {

const std::string kMsd = ERGON_MODELS_DIR "/examples/mass-spring-damper.bgm";

using ergon::test::TempDir;
using Result = ergon::test::ProcessResult;

// Runs ergon with `args`, capturing stdout, stderr and the exit status.
Result ergon(const std::vector<std::string>& args) {
  return ergon::test::runErgon(args);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

std::vector<double> numbers(const std::string& line) {
  std::vector<double> out;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');)
    out.push_back(std::strtod(cell.c_str(), nullptr));
  return out;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Analytic step response of m x'' + b x' + k x = F0 from rest (underdamped).
double msdPosition(double t, double m, double k, double b, double F0) {
  double wn = std::sqrt(k / m), zeta = b / (2.0 * std::sqrt(k * m));
  double wd = wn * std::sqrt(1.0 - zeta * zeta);
  return F0 / k *
         (1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t)));
}

// An error: nonzero status, nothing on stdout, exactly one line on stderr containing `what`.
void expectOneLineError(const Result& r, const std::string& what) {
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_TRUE(contains(r.err, what)) << "expected \"" << what << "\" in: " << r.err;
  EXPECT_EQ(r.err.rfind("ergon: ", 0), 0u) << r.err;
}

// Help texts: the overview lists the commands, run --help the run options.
TEST(ErgonCli, HelpTexts) {
  Result r = ergon({"--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(contains(r.out, "usage: ergon COMMAND")) << r.out;
  for (const char* command : {"run MODEL.bgm", "equations MODEL.bgm", "check MODEL.bgm"})
    EXPECT_TRUE(contains(r.out, command)) << command;
  EXPECT_TRUE(r.err.empty()) << r.err;

  Result run = ergon({"run", "--help"});
  EXPECT_EQ(run.status, 0);
  EXPECT_TRUE(contains(run.out, "usage: ergon run MODEL.bgm")) << run.out;
  for (const char* option : {"--t-end", "--step", "--rtol", "--set", "--out", "--all"})
    EXPECT_TRUE(contains(run.out, option)) << option;

  Result none = ergon({});
  EXPECT_EQ(none.status, 0);
  EXPECT_EQ(none.out, r.out);
}

// check: counts before and after reduction (10 -> 2 for the mass-spring-damper) and the index.
TEST(ErgonCli, CheckPrintsCountsAndIndex) {
  Result r = ergon({"check", kMsd});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, ": OK")) << r.out;
  EXPECT_TRUE(contains(r.out, "elements: 5 (5 bond-graph nodes, 4 bonds)")) << r.out;
  EXPECT_TRUE(contains(r.out, "before reduction: 10 equations, 10 unknowns")) << r.out;
  EXPECT_TRUE(
      contains(r.out, "after reduction:  2 equations, 2 unknowns (2 differential, 0 algebraic)"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "structural index: 1")) << r.out;
  EXPECT_TRUE(contains(r.out, "all storage elements in integral causality")) << r.out;
}

// equations: the unknowns by hierarchical name with their kind, and the eliminated ones.
TEST(ErgonCli, EquationsListsNamedUnknowns) {
  Result r = ergon({"equations", kMsd});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "Unknowns (2):")) << r.out;
  EXPECT_TRUE(contains(r.out, "mass.p  differential")) << r.out;
  EXPECT_TRUE(contains(r.out, "spring.q  differential")) << r.out;
  EXPECT_TRUE(contains(r.out, "Equations (2)")) << r.out;
  EXPECT_TRUE(contains(r.out, "Eliminated by reduction (8):")) << r.out;
  EXPECT_TRUE(contains(r.out, "  damper.e = ")) << r.out;
  EXPECT_TRUE(contains(r.out, "  k = 4")) << r.out;
}

// run --out: the declared outputs every 0.01 s from 0 to 20 s, the position as analytic.
TEST(ErgonCli, RunWritesTheCsvFile) {
  TempDir dir;
  std::string out = dir.file("msd.csv");
  Result r = ergon({"run", kMsd, "--out", out});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  auto rows = lines(ergon::readFile(out));
  ASSERT_EQ(rows.size(), 2002u);
  EXPECT_EQ(rows[0], "t,x,velocity,energy");
  double worst = 0.0;
  for (size_t i = 1; i < rows.size(); ++i) {
    auto v = numbers(rows[i]);
    ASSERT_EQ(v.size(), 4u);
    worst = std::max(worst, std::fabs(v[1] - msdPosition(v[0], 1.0, 4.0, 0.4, 2.0)));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(numbers(rows.back())[0], 20.0);
}

// --set k=9 changes the result to the step response with k = 9.
TEST(ErgonCli, SetChangesTheResult) {
  Result base = ergon({"run", kMsd, "--quiet"});
  Result r = ergon({"run", kMsd, "--set", "k=9", "--quiet"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out, base.out);
  auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 2002u);
  for (size_t i = 1; i < rows.size(); i += 100) {
    auto v = numbers(rows[i]);
    EXPECT_NEAR(v[1], msdPosition(v[0], 1.0, 9.0, 0.4, 2.0), 1e-6) << v[0];
  }
}

// --t-end 1 --step 0.1: 11 samples, t = 0, 0.1, ..., 1.
TEST(ErgonCli, TimeSpanAndStepOptions) {
  Result r = ergon({"run", kMsd, "--t-end", "1", "--step", "0.1"});
  EXPECT_EQ(r.status, 0) << r.err;
  auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 12u);
  for (size_t i = 1; i < rows.size(); ++i)
    EXPECT_NEAR(numbers(rows[i])[0], 0.1 * static_cast<double>(i - 1), 1e-12);
  EXPECT_EQ(numbers(rows.back())[0], 1.0);
  // Without --quiet a summary line goes to stderr.
  EXPECT_TRUE(contains(r.err, "11 samples")) << r.err;
}

// --all: every variable of the full system, by name.
TEST(ErgonCli, AllWritesEveryVariable) {
  Result r = ergon({"run", kMsd, "--all", "--t-end", "1", "--quiet"});
  EXPECT_EQ(r.status, 0) << r.err;
  auto rows = lines(r.out);
  ASSERT_FALSE(rows.empty());
  std::vector<std::string> header;
  std::istringstream in(rows[0]);
  for (std::string cell; std::getline(in, cell, ',');)
    header.push_back(cell);
  std::sort(header.begin() + 1, header.end());
  EXPECT_EQ(header,
            (std::vector<std::string>{"t", "damper.e", "damper.f", "force.e", "force.f", "mass.e",
                                      "mass.f", "mass.p", "spring.e", "spring.f", "spring.q"}));
  EXPECT_EQ(rows.size(), 102u);
}

// Errors: one line naming the problem, nonzero status.
TEST(ErgonCli, MissingFile) {
  expectOneLineError(ergon({"run", "/nonexistent/model.bgm"}), "/nonexistent/model.bgm");
}

TEST(ErgonCli, UnknownCommand) {
  expectOneLineError(ergon({"frobnicate", kMsd}), "unknown command \"frobnicate\"");
}

TEST(ErgonCli, UnknownOption) {
  expectOneLineError(ergon({"run", kMsd, "--bogus"}), "\"--bogus\"");
}

TEST(ErgonCli, BadNumberForRtol) {
  Result r = ergon({"run", kMsd, "--rtol", "abc"});
  expectOneLineError(r, "--rtol");
  EXPECT_TRUE(contains(r.err, "\"abc\" is not a number")) << r.err;
}

TEST(ErgonCli, OptionWithoutValue) {
  expectOneLineError(ergon({"run", kMsd, "--t-end"}), "--t-end needs a value");
}

TEST(ErgonCli, SetOfUnknownParameter) {
  expectOneLineError(ergon({"run", kMsd, "--set", "zz=1"}), "zz");
}

TEST(ErgonCli, CommandWithoutModel) {
  expectOneLineError(ergon({"check"}), "needs a model file");
}

// The visualizer options: only with --visual (the power view's rates and range only with
// --visual-power), snapshot file and times together, and a model without an ipc block (with
// a script) refuses --visual.
TEST(ErgonCli, VisualOptionsAreChecked) {
  expectOneLineError(ergon({"run", kMsd, "--offscreen"}), "go with --visual");
  expectOneLineError(ergon({"run", kMsd, "--visual", "--snapshot", "a.png"}), "go together");
  expectOneLineError(ergon({"run", kMsd, "--visual-power", "tau1"}),
                     "--visual-power goes with --visual");
  expectOneLineError(ergon({"run", kMsd, "--visual", "--visual-power-rates", "w1"}),
                     "go with --visual-power");
  expectOneLineError(ergon({"run", kMsd, "--visual", "--visual-power-range", "2"}),
                     "go with --visual-power");
  expectOneLineError(ergon({"check", kMsd, "--visual"}), "\"--visual\"");
  expectOneLineError(ergon({"run", kMsd, "--visual"}),
                     "--visual needs an ipc block with a \"script\"");
}

TEST(ErgonCli, InvalidSolverOption) {
  expectOneLineError(ergon({"run", kMsd, "--step", "0"}), "outputStep = 0: must be positive");
}

TEST(ErgonCli, UnwritableOutputFile) {
  expectOneLineError(ergon({"run", kMsd, "--out", "/nonexistent/dir/x.csv"}),
                     "/nonexistent/dir/x.csv");
}

TEST(ErgonCli, MalformedModelFile) {
  TempDir dir;
  std::string bad = dir.file("bad.bgm");
  std::ofstream(bad)
      << "{\"format\": \"ergon-bgm\", \"version\": 1, \"elements\": [ {\"id\": \"x\"\n";
  expectOneLineError(ergon({"check", bad}), bad);
  std::string typo = dir.file("typo.bgm");
  std::ofstream(typo) << "{\"format\": \"ergon-bgm\", \"version\": 1,\n \"elements\": [\n"
                         "  {\"id\": \"spring\", \"kind\": \"C\", \"K\": 1.0}]}\n";
  Result r = ergon({"check", typo});
  expectOneLineError(r, typo + ":3");
  EXPECT_TRUE(contains(r.err, "unknown field \"K\"")) << r.err;
}

// A run that fails at t = 1 (sqrt of a negative number) writes the samples before the
// failure and exits with 1, saying so on stderr.
TEST(ErgonCli, FailingRunWritesSamplesAndExitsOne) {
  TempDir dir;
  std::string model = dir.file("fails.bgm");
  std::ofstream(model) << R"J({"format": "ergon-bgm", "version": 1,
    "elements": [{"id": "push", "kind": "Se", "e": "sqrt(1 - t)"}, {"id": "v", "kind": "1"},
                 {"id": "mass", "kind": "I", "I": 1.0}],
    "bonds": [{"from": "push", "to": "v"}, {"from": "v", "to": "mass"}],
    "outputs": [{"name": "p", "expr": "mass.p"}],
    "run": {"t_end": 2.0, "step": 0.01}})J";
  std::string out = dir.file("fails.csv");
  Result r = ergon({"run", model, "--out", out});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "simulation failed")) << r.err;
  auto rows = lines(ergon::readFile(out));
  ASSERT_GE(rows.size(), 96u);
  ASSERT_LE(rows.size(), 102u);
  EXPECT_EQ(rows[0], "t,p");
  EXPECT_TRUE(contains(r.err, "(" + std::to_string(rows.size() - 1) + " samples written)"))
      << r.err;
  for (size_t i = 1; i < rows.size(); ++i) {
    auto v = numbers(rows[i]);
    EXPECT_LE(v[0], 1.0 + 1e-12);
    EXPECT_NEAR(v[1], 2.0 / 3.0 * (1.0 - std::pow(1.0 - v[0], 1.5)), 1e-5) << v[0];
  }
}

}  // namespace

namespace {

// massprops through the real binary: a box of 0.1 x 0.2 x 0.3 m at 1000 kg/m^3 written as
// binary STL; mass 6 kg, Izz = m (a^2 + b^2) / 12 = 0.025 kg m^2.
TEST(ErgonCli, MassPropsOfABox) {
  TempDir dir;
  std::string path = dir.file("box.stl");
  ergon::geometry::writeBinaryStl(ergon::geometry::makeBox(0.1, 0.2, 0.3), path);
  Result r = ergon({"massprops", path, "--density", "1000"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "6")) << r.out;
  EXPECT_TRUE(contains(r.out, "0.025")) << r.out;
  Result bad = ergon({"massprops", dir.file("missing.stl")});
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(lines(bad.err).size(), 1u) << bad.err;
  EXPECT_TRUE(contains(bad.err, "missing.stl")) << bad.err;
}

}  // namespace

namespace {

// ergon parts writes the robot's STL parts; their mass properties at rho = 2710 kg/m^3 match
// the reference page within 0.5 %, and the committed files in stl/robot-rrp are what the
// command writes (the parts are reproducible).
TEST(ErgonCli, PartsMatchTheReferenceSolids) {
  TempDir dir;
  Result r = ergon({"parts", dir.file("parts")});
  ASSERT_EQ(r.status, 0) << r.err;
  struct Reference {
    const char* file;
    double mass;        // [kg]
    double com[3];      // [m], DH frame of the link
    double inertia[3];  // [kg m^2] Ixx, Iyy, Izz about the COM
  };
  const double l1 = 0.093, l2 = 0.045;
  const Reference refs[] = {
      {"link1.stl", 0.31671, {0, -l1 / 2, 0}, {2.5994e-4, 6.3342e-5, 2.5994e-4}},
      {"link2.stl", 0.182925, {-l2 / 2, 0, 0}, {2.74387e-5, 9.94655e-5, 9.94655e-5}},
      {"link3.stl", 0.163463, {0, 0, -0.150}, {1.22859e-3, 1.22859e-3, 5.23083e-6}},
  };
  for (const auto& ref : refs) {
    auto mesh = ergon::geometry::readStl(dir.file(std::string("parts/") + ref.file));
    auto props = ergon::geometry::computeMassProperties(mesh, 2710.0, ref.file);
    EXPECT_NEAR(props.mass, ref.mass, 5e-3 * ref.mass) << ref.file;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(props.centreOfMass[k], ref.com[k], 5e-3 * 0.3) << ref.file << " com " << k;
      EXPECT_NEAR(props.inertia(k, k), ref.inertia[k], 5e-3 * ref.inertia[k])
          << ref.file << " I" << k;
    }
  }
  for (const char* file : {"base.stl", "link1.stl", "link2.stl", "link3.stl", "tip.stl"})
    EXPECT_EQ(ergon::readFile(dir.file(std::string("parts/") + file)),
              ergon::readFile(std::string(ERGON_MODELS_DIR) + "/../stl/robot-rrp/" + file))
        << file << " differs from the committed part: run `ergon parts` and commit";
}

}  // namespace
