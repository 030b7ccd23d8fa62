// Comparison program: the RRP robot's whole job done by MuJoCo (no Ergon library), to time
// against `ergon run models/robot-rrp/robot.bgm` as a process. Builds the robot of the
// reference page (shared/design/reference-robot.md) as an MJCF text written here, checks
// that MuJoCo kept its masses and inertias, then at the 2001 output times t = 0, 0.01, ...,
// 20 s sets the joints along Eq. 3, calls mj_inverse and writes the CSV
// t,theta1,theta2,d3,tau1,tau2,F3,px,py,pz (the columns `ergon run` writes under those names).
// Usage: robot_mujoco_benchmark [--out FILE.csv] [--xml FILE.xml]
// --xml also writes the MJCF text. One line of timings on stderr.
// The robot's MJCF and its checks are robot_mjcf.h's.

#include <mujoco/mujoco.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "reference_csv.h"
#include "robot_mjcf.h"

namespace {

using ergon::bench::checkModel;
using ergon::bench::kAmplitude;
using ergon::bench::kOmega;
using ergon::bench::Link;
using ergon::bench::loadMjcf;
using ergon::bench::referenceLinks;
using ergon::bench::robotMjcf;

// The samples of Eq. 3: 2001 over 20 s.
constexpr int kSamples = 2001;
constexpr double kStep = 0.01;  // [s]

int run(const std::string& outFile, const std::string& xmlFile) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();

  // The model and its data.
  Link links[3];
  referenceLinks(links);
  const std::string xml = robotMjcf(links);
  if (!xmlFile.empty()) {
    std::FILE* f = std::fopen(xmlFile.c_str(), "wb");
    if (!f || std::fwrite(xml.data(), 1, xml.size(), f) != xml.size() || std::fclose(f) != 0)
      throw std::runtime_error("cannot write " + xmlFile);
  }
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(loadMjcf(xml), mj_deleteModel);
  checkModel(m.get(), links);
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  if (!d) throw std::runtime_error("mj_makeData failed");
  const int tip = mj_name2id(m.get(), mjOBJ_SITE, "tip");
  const auto t1 = Clock::now();

  // Inverse dynamics along Eq. 3 at each output time; the efforts are positive in the
  // positive joint directions (tau1, tau2 [N m], F3 [N]), the tip in the base frame [m].
  std::string csv = "t,theta1,theta2,d3,tau1,tau2,F3,px,py,pz\n";
  csv.reserve(static_cast<std::size_t>(kSamples) * 200);
  char buffer[40];
  auto put = [&](double v, char after) {
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    csv.append(buffer, result.ptr);
    csv += after;
  };
  for (int k = 0; k < kSamples; ++k) {
    const double t = k * kStep;  // [s]
    const double s = std::sin(kOmega * t), c = std::cos(kOmega * t);
    for (int j = 0; j < 3; ++j) {
      d->qpos[j] = kAmplitude[j] * s;
      d->qvel[j] = kAmplitude[j] * kOmega * c;
      d->qacc[j] = -kAmplitude[j] * kOmega * kOmega * s;
    }
    mj_inverse(m.get(), d.get());
    put(t, ',');
    for (int j = 0; j < 3; ++j)
      put(d->qpos[j], ',');
    for (int j = 0; j < 3; ++j)
      put(d->qfrc_inverse[j], ',');
    for (int j = 0; j < 3; ++j)
      put(d->site_xpos[3 * tip + j], j < 2 ? ',' : '\n');
  }
  const auto t2 = Clock::now();

  // The CSV, to the file or standard output.
  ergon::bench::writeReferenceCsv(csv, outFile);
  const auto t3 = Clock::now();
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  std::fprintf(
      stderr,
      "robot_mujoco_benchmark: MuJoCo %s, %d samples; load and check %.2f ms, %d x mj_inverse "
      "%.3f ms, CSV %.2f ms\n",
      mj_versionString(), kSamples, ms(t0, t1), kSamples, ms(t1, t2), ms(t2, t3));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Command line: [--out FILE.csv] [--xml FILE.xml].
  std::string outFile, xmlFile;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      outFile = argv[++i];
    } else if (a == "--xml" && i + 1 < argc) {
      xmlFile = argv[++i];
    } else {
      std::fprintf(stderr, "usage: robot_mujoco_benchmark [--out FILE.csv] [--xml FILE.xml]\n");
      return 2;
    }
  }
  try {
    return run(outFile, xmlFile);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robot_mujoco_benchmark: %s\n", e.what());
    return 1;
  }
}
