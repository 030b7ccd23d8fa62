// Comparison program: the RRP robot's forward model (models/robot-rrp/robot-forward.bgm: the
// joint efforts from three tables of t) done by MuJoCo with its fixed-step
// RK4 integrator (no Ergon library), to time and compare with `ergon run robot-forward.bgm`.
// The robot is robot_mjcf.h's; it starts as robot-forward.bgm does, at the home pose with the
// joint rates of Eq. 3 at t = 0. The efforts enter as generalised forces (qfrc_applied, positive
// in the positive joint directions, as `ergon run`'s tau1, tau2, F3), set from the tables at
// every RK4 stage (mjcb_control, at the stage's time). Writes the CSV t,theta1,theta2,d3 at the
// output times 0, 0.01, ... (the columns `ergon run` writes under those names).
// Usage: robot_mujoco_forward --efforts DIR --step H [--t-end T] [--out FILE.csv]
//                             [--interpolation linear|cubic]
// DIR holds tau1.csv, tau2.csv and F3.csv ("t,value" with a header line); H [s] must divide
// the output step 0.01 s. The tables are interpolated as the model's table blocks do
// (docs/file-format.md, "Table interpolation"): piecewise linearly (the default) or by the
// not-a-knot cubic spline through the rows, computed here on its own. One line of timings and
// step counts on stderr.

#include <mujoco/mujoco.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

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

constexpr double kOutputStep = 0.01;  // [s]

/// A table "x,y" per line after a header line, interpolated in x (piecewise linearly, or by
/// the not-a-knot cubic spline when `m` holds its second derivatives at the rows), held
/// constant outside.
struct Table {
  std::vector<double> x, y;
  std::vector<double> m;  // the spline's second derivatives at the rows; empty: linear

  double value(double at) const {
    if (at <= x.front()) return y.front();
    if (at >= x.back()) return y.back();
    const auto i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
    if (m.empty()) {
      const double w = (at - x[i - 1]) / (x[i] - x[i - 1]);
      return y[i - 1] + w * (y[i] - y[i - 1]);
    }
    // The cubic of segment [x_k, x_k+1] from its end values and second derivatives.
    const std::size_t k = i - 1;
    const double h = x[i] - x[k], u = at - x[k];
    const double slope = (y[i] - y[k]) / h - h * (2.0 * m[k] + m[i]) / 6.0;
    return y[k] + u * (slope + u * (m[k] / 2.0 + u * (m[i] - m[k]) / (6.0 * h)));
  }
};

/// The second derivatives of the not-a-knot cubic spline through the table's rows (at least
/// four): the continuity of slope and curvature at the inner rows, and of the third
/// derivative at the second and the last but one row, eliminated into a tridiagonal system
/// for the inner rows' second derivatives (Thomas algorithm).
std::vector<double> notAKnotSecondDerivatives(const Table& t) {
  const std::size_t n = t.x.size() - 1;  // segments
  if (n < 3) throw std::runtime_error("a cubic table needs at least four rows here");
  std::vector<double> h(n), d(n);
  for (std::size_t k = 0; k < n; ++k) {
    h[k] = t.x[k + 1] - t.x[k];
    d[k] = (t.y[k + 1] - t.y[k]) / h[k];
  }
  // Rows i = 1 .. n-1: a_i M_i-1 + b_i M_i + c_i M_i+1 = r_i, with M_0 and M_n eliminated
  // by M_0 = (1 + h0/h1) M_1 - (h0/h1) M_2 and its mirror image at the right end.
  std::vector<double> a(n + 1, 0.0), b(n + 1, 0.0), c(n + 1, 0.0), r(n + 1, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    a[i] = h[i - 1];
    b[i] = 2.0 * (h[i - 1] + h[i]);
    c[i] = h[i];
    r[i] = 6.0 * (d[i] - d[i - 1]);
  }
  b[1] += h[0] * (1.0 + h[0] / h[1]);
  c[1] -= h[0] * h[0] / h[1];
  a[1] = 0.0;
  b[n - 1] += h[n - 1] * (1.0 + h[n - 1] / h[n - 2]);
  a[n - 1] -= h[n - 1] * h[n - 1] / h[n - 2];
  c[n - 1] = 0.0;
  for (std::size_t i = 2; i < n; ++i) {  // forward elimination
    const double w = a[i] / b[i - 1];
    b[i] -= w * c[i - 1];
    r[i] -= w * r[i - 1];
  }
  std::vector<double> m(n + 1, 0.0);
  m[n - 1] = r[n - 1] / b[n - 1];
  for (std::size_t i = n - 1; i-- > 1;)  // back substitution
    m[i] = (r[i] - c[i] * m[i + 1]) / b[i];
  m[0] = (1.0 + h[0] / h[1]) * m[1] - h[0] / h[1] * m[2];
  m[n] = (1.0 + h[n - 1] / h[n - 2]) * m[n - 1] - h[n - 1] / h[n - 2] * m[n - 2];
  return m;
}

/// Reads a table file; throws naming the file and line when a line is not two numbers or the
/// abscissae do not increase.
Table readTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Table table;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (number == 1) continue;  // the header
    const std::size_t comma = line.find(',');
    double x = 0.0, y = 0.0;
    const char* end = line.data() + line.size();
    const bool ok =
        comma != std::string::npos &&
        std::from_chars(line.data(), line.data() + comma, x).ptr == line.data() + comma &&
        std::from_chars(line.data() + comma + 1, end, y).ptr == end;
    if (!ok || (!table.x.empty() && !(x > table.x.back())))
      throw std::runtime_error(path + ":" + std::to_string(number) +
                               ": expected \"x,y\", x rising");
    table.x.push_back(x);
    table.y.push_back(y);
  }
  if (table.x.empty()) throw std::runtime_error(path + ": no rows");
  return table;
}

// The effort tables, read by the control callback (MuJoCo's callbacks take no user data).
std::vector<Table> efforts;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)
long stages = 0;             // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)

/// mjcb_control: the efforts at the time of the stage MuJoCo evaluates.
void applyEfforts(const mjModel* /*m*/, mjData* d) {
  for (int j = 0; j < 3; ++j)
    d->qfrc_applied[j] = efforts[static_cast<std::size_t>(j)].value(d->time);
  ++stages;
}

int run(const std::string& dir, double step, double tEnd, bool cubic, const std::string& outFile) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const long perOutput = std::lround(kOutputStep / step);
  if (perOutput < 1 || std::fabs(static_cast<double>(perOutput) * step - kOutputStep) > 1e-15)
    throw std::runtime_error("--step must divide the output step 0.01 s");

  // The model, its data and the tables.
  Link links[3];
  referenceLinks(links);
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(loadMjcf(robotMjcf(links)), mj_deleteModel);
  checkModel(m.get(), links);
  m->opt.integrator = mjINT_RK4;
  m->opt.timestep = step;
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  if (!d) throw std::runtime_error("mj_makeData failed");
  for (const char* name : {"tau1", "tau2", "F3"}) {
    efforts.push_back(readTable(dir + "/" + name + ".csv"));
    if (cubic) efforts.back().m = notAKnotSecondDerivatives(efforts.back());
  }
  mjcb_control = applyEfforts;
  // The start of robot-forward.bgm: home pose, the joint rates of Eq. 3 at t = 0.
  for (int j = 0; j < 3; ++j) {
    d->qpos[j] = 0.0;
    d->qvel[j] = kAmplitude[j] * kOmega;
  }
  const auto t1 = Clock::now();

  // RK4 steps of `step` from 0 to tEnd, a row at every output time.
  std::string csv = "t,theta1,theta2,d3\n";
  char buffer[40];
  auto put = [&](double v, char after) {
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    csv.append(buffer, result.ptr);
    csv += after;
  };
  const long outputs = std::lround(tEnd / kOutputStep);
  long steps = 0;
  for (long k = 0; k <= outputs; ++k) {
    if (k > 0)
      for (long s = 0; s < perOutput; ++s, ++steps)
        mj_step(m.get(), d.get());
    d->time = static_cast<double>(k) * kOutputStep;  // no drift of the summed steps
    put(d->time, ',');
    for (int j = 0; j < 3; ++j)
      put(d->qpos[j], j < 2 ? ',' : '\n');
  }
  const auto t2 = Clock::now();
  ergon::bench::writeReferenceCsv(csv, outFile);
  const auto t3 = Clock::now();
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  std::fprintf(stderr,
               "robot_mujoco_forward: MuJoCo %s, RK4 h = %g s, %s tables, %ld steps, %ld stages; "
               "load and tables %.2f ms, steps %.2f ms, CSV %.2f ms\n",
               mj_versionString(), step, cubic ? "cubic" : "linear", steps, stages, ms(t0, t1),
               ms(t1, t2), ms(t2, t3));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Command line: --efforts DIR --step H [--t-end T] [--out FILE.csv]
  // [--interpolation linear|cubic].
  std::string dir, outFile, interpolation = "linear";
  double step = 0.0, tEnd = 1.5;
  bool ok = true;
  for (int i = 1; i < argc && ok; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      ok = false;
    } else if (a == "--efforts") {
      dir = argv[++i];
    } else if (a == "--step") {
      step = std::strtod(argv[++i], nullptr);
    } else if (a == "--t-end") {
      tEnd = std::strtod(argv[++i], nullptr);
    } else if (a == "--out") {
      outFile = argv[++i];
    } else if (a == "--interpolation") {
      interpolation = argv[++i];
    } else {
      ok = false;
    }
  }
  if (!ok || dir.empty() || !(step > 0.0) || !(tEnd > 0.0) ||
      (interpolation != "linear" && interpolation != "cubic")) {
    std::fprintf(stderr,
                 "usage: robot_mujoco_forward --efforts DIR --step H [--t-end T] [--out FILE]\n"
                 "                            [--interpolation linear|cubic]\n");
    return 2;
  }
  try {
    return run(dir, step, tEnd, interpolation == "cubic", outFile);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robot_mujoco_forward: %s\n", e.what());
    return 1;
  }
}
