// Comparison program: the RRP robot's forward model (models/robot-rrp/robot-forward.bgm: the
// joint efforts from three tables of t, cubic splines) done by MuJoCo with its fixed-step
// RK4 integrator (no Ergon library), to time and compare with `ergon run robot-forward.bgm`.
// The robot is robot_mjcf.h's; it starts as robot-forward.bgm does, at the home pose with the
// joint rates of Eq. 3 at t = 0. The efforts enter as generalised forces (qfrc_applied, positive
// in the positive joint directions, as `ergon run`'s tau1, tau2, F3), set from the tables at
// every RK4 stage (mjcb_control, at the stage's time). Writes the CSV t,theta1,theta2,d3 at the
// output times 0, 0.01, ... (the columns `ergon run` writes under those names).
// Usage: robot_mujoco_forward --efforts DIR --step H [--t-end T] [--out FILE.csv]
// DIR holds tau1.csv, tau2.csv and F3.csv ("t,value" with a header line); H [s] must divide
// the output step 0.01 s. One line of timings and step counts on stderr.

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

/// A table "x,y" per line after a header line, interpolated in x as robot-forward.bgm's tables
/// are ("interpolation": "cubic"): the not-a-knot cubic spline through the rows (a line for two
/// rows, the parabola for three), held constant outside. `curvature` holds the spline's second
/// derivatives at the rows, from prepare().
struct Table {
  std::vector<double> x, y, curvature;

  /// The second derivatives M_i: continuity of the first derivative at the inner rows,
  /// h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}) with d_i the
  /// slope of segment i, and not-a-knot at both ends (the third derivative continuous at x_1
  /// and x_{n-2}: M_0 and M_{n-1} eliminated into the first and last rows), by the Thomas
  /// algorithm.
  void prepare() {
    const std::size_t n = x.size();
    curvature.assign(n, 0.0);
    if (n < 3) return;
    std::vector<double> h(n - 1), d(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      h[i] = x[i + 1] - x[i];
      d[i] = (y[i + 1] - y[i]) / h[i];
    }
    if (n == 3) {  // the parabola: one constant second derivative
      const double m = 2.0 * (d[1] - d[0]) / (h[0] + h[1]);
      curvature.assign(n, m);
      return;
    }
    // Unknowns M_1 .. M_{n-2}: sub-diagonal a, diagonal b, super-diagonal c, right side r.
    const std::size_t m = n - 2;
    std::vector<double> a(m, 0.0), b(m), c(m, 0.0), r(m);
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t i = k + 1;
      a[k] = h[i - 1];
      b[k] = 2.0 * (h[i - 1] + h[i]);
      c[k] = h[i];
      r[k] = 6.0 * (d[i] - d[i - 1]);
    }
    // M_0 = ((h0 + h1) M_1 - h0 M_2) / h1 into the first row, and the mirror at the end.
    b[0] += h[0] * (h[0] + h[1]) / h[1];
    c[0] -= h[0] * h[0] / h[1];
    const double hl = h[n - 2], hp = h[n - 3];
    b[m - 1] += hl * (hp + hl) / hp;
    a[m - 1] -= hl * hl / hp;
    for (std::size_t k = 1; k < m; ++k) {
      const double w = a[k] / b[k - 1];
      b[k] -= w * c[k - 1];
      r[k] -= w * r[k - 1];
    }
    std::vector<double> inner(m);
    inner[m - 1] = r[m - 1] / b[m - 1];
    for (std::size_t k = m - 1; k-- > 0;)
      inner[k] = (r[k] - c[k] * inner[k + 1]) / b[k];
    for (std::size_t k = 0; k < m; ++k)
      curvature[k + 1] = inner[k];
    curvature[0] = ((h[0] + h[1]) * curvature[1] - h[0] * curvature[2]) / h[1];
    curvature[n - 1] = ((hp + hl) * curvature[n - 2] - hl * curvature[n - 3]) / hp;
  }

  double value(double at) const {
    if (at <= x.front()) return y.front();
    if (at >= x.back()) return y.back();
    const auto i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
    const double h = x[i] - x[i - 1], u = x[i] - at, v = at - x[i - 1];
    const double m0 = curvature[i - 1], m1 = curvature[i];
    return (m0 * u * u * u + m1 * v * v * v) / (6.0 * h) + (y[i - 1] / h - m0 * h / 6.0) * u +
           (y[i] / h - m1 * h / 6.0) * v;
  }
};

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
  table.prepare();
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

int run(const std::string& dir, double step, double tEnd, const std::string& outFile) {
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
  for (const char* name : {"tau1", "tau2", "F3"})
    efforts.push_back(readTable(dir + "/" + name + ".csv"));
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
               "robot_mujoco_forward: MuJoCo %s, RK4 h = %g s, %ld steps, %ld stages; load and "
               "tables %.2f ms, steps %.2f ms, CSV %.2f ms\n",
               mj_versionString(), step, steps, stages, ms(t0, t1), ms(t1, t2), ms(t2, t3));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Command line: --efforts DIR --step H [--t-end T] [--out FILE.csv].
  std::string dir, outFile;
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
    } else {
      ok = false;
    }
  }
  if (!ok || dir.empty() || !(step > 0.0) || !(tEnd > 0.0)) {
    std::fprintf(stderr,
                 "usage: robot_mujoco_forward --efforts DIR --step H [--t-end T] [--out FILE]\n");
    return 2;
  }
  try {
    return run(dir, step, tEnd, outFile);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robot_mujoco_forward: %s\n", e.what());
    return 1;
  }
}
