// Reference program: the chain of N mass-spring-damper cells of chain_model.cpp, written by
// hand against SUNDIALS IDA + KLU (no Ergon library), to measure what Ergon's generated
// system costs against the best a programmer would write for the same ODE.
// Usage: chain_ida_reference N [--out FILE.csv]
//        chain_ida_reference N --check-jacobian   (the analytic Jacobian against differences)
//
// Equations, read off the chain's bond graph (cell i = 1..N: mass_i on the 1-junction v_i,
// the 0-junction z_i, the 1-junction s_i carrying spring_i and damper_i; z_i feeds v_{i+1},
// the last cell's spring and damper hold mass N to the wall):
//   w_i = p_i / m                 velocity of mass i [m/s], w_{N+1} = 0
//   f_i = w_i - w_{i+1}           relative velocity across spring_i and damper_i [m/s]
//   e_i = k q_i + b f_i           force of the spring-damper pair i [N], e_0 = F0
//   q_i' = f_i,  p_i' = e_{i-1} - e_i
// Unknowns y = [q_1, p_1, q_2, p_2, ...] (2N, all differential), residual F = y' - rhs(y),
// the Jacobian dF/dy + cj dF/dy' written analytically in compressed sparse columns.
// Settings as the chain model's: rtol 1e-6, atol 1e-8, 0..10 s, output every 0.01 s.
// Writes the CSV `ergon run` writes (t,x1,v_last; shortest round-trip numbers) and one line
// of statistics on stderr.

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference_csv.h"

namespace {

// Parameters of chain_model.cpp and its run settings.
constexpr double kMass = 1.0;         // [kg] m
constexpr double kStiffness = 100.0;  // [N/m] k (spring C = 1/k)
constexpr double kDamping = 0.5;      // [N*s/m] b
constexpr double kForce = 1.0;        // [N] F0 on the first mass
constexpr double kRtol = 1e-6;
constexpr double kAtol = 1e-8;  // scalar, in the units of each unknown
constexpr double kTEnd = 10.0;  // [s]
constexpr double kStep = 0.01;  // [s] output step
constexpr int kSamples = 1001;  // t = 0, 0.01, ..., 10

/// Number of cells, handed to the callbacks.
struct Chain {
  sunindextype cells = 0;
};

// A failed SUNDIALS call ends the program with the function's name and return code.
void check(int flag, const char* function) {
  if (flag < 0)
    throw std::runtime_error(std::string(function) + " failed with code " + std::to_string(flag));
}
template <typename T>
T* checkCreated(T* object, const char* function) {
  if (!object) throw std::runtime_error(std::string(function) + " returned no object");
  return object;
}

// Owners of the SUNDIALS objects.
struct ContextDeleter {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix a) const { SUNMatDestroy(a); }
};
struct SolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct IdaDeleter {
  void operator()(void* ida) const { IDAFree(&ida); }
};
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using SolverPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverDeleter>;
using IdaPtr = std::unique_ptr<void, IdaDeleter>;

/// Right-hand side rhs(y) of the chain into out (both of size 2N, [q_1, p_1, ...]).
void chainRhs(sunindextype cells, const double* y, double* out) {
  double eLeft = kForce;  // [N] e_{i-1}
  for (sunindextype i = 0; i < cells; ++i) {
    const double w = y[2 * i + 1] / kMass;                            // [m/s]
    const double wNext = i + 1 < cells ? y[2 * i + 3] / kMass : 0.0;  // [m/s], wall after N
    const double f = w - wNext;                                       // [m/s]
    const double e = kStiffness * y[2 * i] + kDamping * f;            // [N]
    out[2 * i] = f;
    out[2 * i + 1] = eLeft - e;
    eLeft = e;
  }
}

/// IDA residual F(t, y, y') = y' - rhs(y).
int residual(double /*t*/, N_Vector y, N_Vector yp, N_Vector r, void* data) {
  const sunindextype cells = static_cast<Chain*>(data)->cells;
  const double* yv = N_VGetArrayPointer(y);
  const double* ypv = N_VGetArrayPointer(yp);
  double* rv = N_VGetArrayPointer(r);
  chainRhs(cells, yv, rv);
  for (sunindextype j = 0; j < 2 * cells; ++j)
    rv[j] = ypv[j] - rv[j];
  return 0;
}

/// Non-zeros of dF/dy + cj dF/dy': per cell 3 in the q column and 5 in the p column, less
/// the couplings past either end of the chain.
sunindextype jacobianNonZeros(sunindextype cells) {
  return 8 * cells - 4;
}

/// IDA Jacobian dF/dy + cj dF/dy' in CSC, column by column, rows ascending. Rows and
/// columns of cell i: q_i = 2i, p_i = 2i + 1 (0-based). Column q_i: F_qi (cj), F_pi (k),
/// F_p(i+1) (-k). Column p_i: F_q(i-1) (1/m), F_p(i-1) (-b/m), F_qi (-1/m),
/// F_pi (cj + b/m, plus b/m from e_{i-1} except in the first cell), F_p(i+1) (-b/m).
int jacobian(double /*t*/, double cj, N_Vector /*y*/, N_Vector /*yp*/, N_Vector /*r*/, SUNMatrix a,
             void* data, N_Vector /*tmp1*/, N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
  const sunindextype cells = static_cast<Chain*>(data)->cells;
  sunindextype* start = SM_INDEXPTRS_S(a);
  sunindextype* row = SM_INDEXVALS_S(a);
  double* value = SM_DATA_S(a);
  const double bm = kDamping / kMass;  // [1/s]
  sunindextype nz = 0;
  auto put = [&](sunindextype r, double v) {
    row[nz] = r;
    value[nz] = v;
    ++nz;
  };
  for (sunindextype i = 0; i < cells; ++i) {
    const sunindextype q = 2 * i, p = 2 * i + 1;
    const bool last = i + 1 == cells;
    // Column q_i.
    start[q] = nz;
    put(q, cj);
    put(p, kStiffness);
    if (!last) put(p + 2, -kStiffness);
    // Column p_i.
    start[p] = nz;
    if (i > 0) {
      put(q - 2, 1.0 / kMass);
      put(q - 1, -bm);
    }
    put(q, -1.0 / kMass);
    put(p, cj + (i > 0 ? 2.0 : 1.0) * bm);
    if (!last) put(p + 2, -bm);
  }
  start[2 * cells] = nz;
  return 0;
}

/// One CSV row: shortest text that reads back exactly, as `ergon run` writes.
void appendRow(std::string& out, const double* values, int count) {
  char buffer[40];
  for (int i = 0; i < count; ++i) {
    if (i) out += ',';
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, values[i]);
    out.append(buffer, result.ptr);
  }
  out += '\n';
}

/// Compares the analytic Jacobian with central differences of the residual at a seeded
/// random state and cj (the residual is linear, so both agree to rounding), and checks the
/// CSC structure (non-zero count, rows ascending). Throws on a difference. For small N.
void checkJacobian(sunindextype cells) {
  const sunindextype n = 2 * cells;
  Chain chain{cells};
  SUNContext rawContext = nullptr;
  check(SUNContext_Create(nullptr, &rawContext), "SUNContext_Create");
  ContextPtr context(rawContext);
  VectorPtr y(checkCreated(N_VNew_Serial(n, context.get()), "N_VNew_Serial"));
  VectorPtr yp(checkCreated(N_VNew_Serial(n, context.get()), "N_VNew_Serial"));
  VectorPtr rPlus(checkCreated(N_VNew_Serial(n, context.get()), "N_VNew_Serial"));
  VectorPtr rMinus(checkCreated(N_VNew_Serial(n, context.get()), "N_VNew_Serial"));
  double* yv = N_VGetArrayPointer(y.get());
  double* ypv = N_VGetArrayPointer(yp.get());
  std::mt19937 random(20261218);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (sunindextype j = 0; j < n; ++j) {
    yv[j] = uniform(random);
    ypv[j] = uniform(random);
  }
  const double cj = 37.5;  // [1/s]

  // The analytic matrix, its structure, and a dense copy (column-major).
  MatrixPtr a(checkCreated(SUNSparseMatrix(n, n, jacobianNonZeros(cells), CSC_MAT, context.get()),
                           "SUNSparseMatrix"));
  check(jacobian(0.0, cj, y.get(), yp.get(), nullptr, a.get(), &chain, nullptr, nullptr, nullptr),
        "jacobian");
  const sunindextype* start = SM_INDEXPTRS_S(a.get());
  const sunindextype* row = SM_INDEXVALS_S(a.get());
  if (start[n] != jacobianNonZeros(cells)) throw std::runtime_error("wrong number of non-zeros");
  std::vector<double> dense(static_cast<std::size_t>(n * n), 0.0);
  for (sunindextype j = 0; j < n; ++j)
    for (sunindextype k = start[j]; k < start[j + 1]; ++k) {
      if (k > start[j] && row[k] <= row[k - 1]) throw std::runtime_error("rows not ascending");
      dense[static_cast<std::size_t>(row[k] + j * n)] = SM_DATA_S(a.get())[k];
    }

  // Column j of dF/dy + cj dF/dy' from F(y + h e_j, y' + cj h e_j) and F(y - h e_j, ...).
  const double h = 1e-3;
  const double* plus = N_VGetArrayPointer(rPlus.get());
  const double* minus = N_VGetArrayPointer(rMinus.get());
  double worst = 0.0;
  for (sunindextype j = 0; j < n; ++j) {
    const double y0 = yv[j], yp0 = ypv[j];
    yv[j] = y0 + h;
    ypv[j] = yp0 + cj * h;
    residual(0.0, y.get(), yp.get(), rPlus.get(), &chain);
    yv[j] = y0 - h;
    ypv[j] = yp0 - cj * h;
    residual(0.0, y.get(), yp.get(), rMinus.get(), &chain);
    yv[j] = y0;
    ypv[j] = yp0;
    for (sunindextype i = 0; i < n; ++i) {
      const double analytic = dense[static_cast<std::size_t>(i + j * n)];
      const double difference = (plus[i] - minus[i]) / (2 * h);
      const double error = std::abs(difference - analytic) / (1.0 + std::abs(analytic));
      worst = std::max(worst, error);
      if (error > 1e-9)
        throw std::runtime_error("Jacobian entry (" + std::to_string(i) + ", " + std::to_string(j) +
                                 "): " + std::to_string(analytic) + ", differences give " +
                                 std::to_string(difference));
    }
  }
  std::fprintf(stderr,
               "chain_ida_reference: N = %ld: Jacobian (%ld non-zeros) matches central "
               "differences within %.1e\n",
               static_cast<long>(cells), static_cast<long>(start[n]), worst);
}

int run(sunindextype cells, const std::string& outFile) {
  using Clock = std::chrono::steady_clock;
  const sunindextype n = 2 * cells;
  Chain chain{cells};
  const auto t0 = Clock::now();

  // Context, vectors and the consistent start: at rest, y' = rhs(0) (p_1' = F0).
  SUNContext rawContext = nullptr;
  check(SUNContext_Create(nullptr, &rawContext), "SUNContext_Create");
  ContextPtr context(rawContext);
  VectorPtr y(checkCreated(N_VNew_Serial(n, context.get()), "N_VNew_Serial"));
  VectorPtr yp(checkCreated(N_VNew_Serial(n, context.get()), "N_VNew_Serial"));
  N_VConst(0.0, y.get());
  chainRhs(cells, N_VGetArrayPointer(y.get()), N_VGetArrayPointer(yp.get()));

  // IDA with scalar tolerances, KLU on the analytic CSC Jacobian; IDA defaults otherwise.
  IdaPtr ida(checkCreated(IDACreate(context.get()), "IDACreate"));
  check(IDAInit(ida.get(), residual, 0.0, y.get(), yp.get()), "IDAInit");
  check(IDASetUserData(ida.get(), &chain), "IDASetUserData");
  check(IDASStolerances(ida.get(), kRtol, kAtol), "IDASStolerances");
  MatrixPtr matrix(checkCreated(
      SUNSparseMatrix(n, n, jacobianNonZeros(cells), CSC_MAT, context.get()), "SUNSparseMatrix"));
  SolverPtr solver(
      checkCreated(SUNLinSol_KLU(y.get(), matrix.get(), context.get()), "SUNLinSol_KLU"));
  check(IDASetLinearSolver(ida.get(), solver.get(), matrix.get()), "IDASetLinearSolver");
  check(IDASetJacFn(ida.get(), jacobian), "IDASetJacFn");

  // The samples: x1 = q_1 [m], v_last = p_N / m [m/s], at t = k * 0.01 s.
  std::string csv = "t,x1,v_last\n";
  csv.reserve(static_cast<std::size_t>(kSamples) * 64);
  auto sample = [&](double t) {
    const double* yv = N_VGetArrayPointer(y.get());
    const double row[3] = {t, yv[0], yv[n - 1] / kMass};
    appendRow(csv, row, 3);
  };
  sample(0.0);
  for (int k = 1; k < kSamples; ++k) {
    const double tOut = k == kSamples - 1 ? kTEnd : k * kStep;  // [s]
    double reached = tOut;                                      // [s]
    check(IDASolve(ida.get(), tOut, &reached, y.get(), yp.get(), IDA_NORMAL), "IDASolve");
    sample(tOut);
  }
  const double solveSeconds = std::chrono::duration<double>(Clock::now() - t0).count();  // [s]

  // Statistics, then the CSV (to the file or standard output).
  long steps = 0, residuals = 0, linearResiduals = 0, jacobians = 0, errorTests = 0;
  check(IDAGetNumSteps(ida.get(), &steps), "IDAGetNumSteps");
  check(IDAGetNumResEvals(ida.get(), &residuals), "IDAGetNumResEvals");
  check(IDAGetNumLinResEvals(ida.get(), &linearResiduals), "IDAGetNumLinResEvals");
  check(IDAGetNumJacEvals(ida.get(), &jacobians), "IDAGetNumJacEvals");
  check(IDAGetNumErrTestFails(ida.get(), &errorTests), "IDAGetNumErrTestFails");
  std::fprintf(stderr,
               "chain_ida_reference: N = %ld, unknowns %ld, steps %ld, residual evaluations %ld, "
               "Jacobian evaluations %ld, error-test failures %ld, solve %.4f s\n",
               static_cast<long>(cells), static_cast<long>(n), steps, residuals + linearResiduals,
               jacobians, errorTests, solveSeconds);
  ergon::bench::writeReferenceCsv(csv, outFile);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Command line: N [--out FILE.csv | --check-jacobian].
  long cells = 0;
  std::string outFile;
  bool jacobianCheck = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      outFile = argv[++i];
    } else if (a == "--check-jacobian") {
      jacobianCheck = true;
    } else if (cells == 0 && !a.empty() && a.find_first_not_of("0123456789") == std::string::npos) {
      cells = std::atol(a.c_str());
    } else {
      cells = 0;
      break;
    }
  }
  if (cells < 1 || (jacobianCheck && (!outFile.empty() || cells > 200))) {
    std::fprintf(stderr,
                 "usage: chain_ida_reference N [--out FILE.csv]   (N >= 1 cells)\n"
                 "       chain_ida_reference N --check-jacobian   (1 <= N <= 200)\n");
    return 2;
  }
  try {
    if (jacobianCheck) {
      checkJacobian(static_cast<sunindextype>(cells));
      return 0;
    }
    return run(static_cast<sunindextype>(cells), outFile);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chain_ida_reference: %s\n", e.what());
    return 1;
  }
}
