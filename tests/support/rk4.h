#pragma once
// Classical fixed-step RK4, the tests' independent reference for equations of motion written
// by hand.

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

namespace ergon::test {

/// x' = f(t, x) by RK4, sampled at every `sampleStep` [s] (with `substeps` RK4 steps between
/// samples) from 0 to `tEnd` [s]; the first sample is x itself. With `stageInset` > 0 [s],
/// a step's first and last stages are evaluated that far inside the step, so that a switch of
/// f at a step's end (a pulse, a step input) is seen on its own side.
template <size_t N>
std::vector<std::array<double, N>> rk4(
    const std::function<std::array<double, N>(double, const std::array<double, N>&)>& f,
    std::array<double, N> x, double tEnd, double sampleStep, int substeps,
    double stageInset = 0.0) {
  std::vector<std::array<double, N>> samples{x};
  const auto n = static_cast<long>(std::llround(tEnd / sampleStep));
  const double h = sampleStep / substeps;  // [s]
  auto axpy = [](const std::array<double, N>& a, double s, const std::array<double, N>& b) {
    std::array<double, N> r{};
    for (size_t i = 0; i < N; ++i)
      r[i] = a[i] + s * b[i];
    return r;
  };
  for (long k = 0; k < n; ++k) {
    for (int j = 0; j < substeps; ++j) {
      const double t = k * sampleStep + j * h;
      const auto k1 = f(t + stageInset, x);
      const auto k2 = f(t + h / 2, axpy(x, h / 2, k1));
      const auto k3 = f(t + h / 2, axpy(x, h / 2, k2));
      const auto k4 = f(t + h - stageInset, axpy(x, h, k3));
      for (size_t i = 0; i < N; ++i)
        x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    samples.push_back(x);
  }
  return samples;
}

/// The same for an autonomous x' = f(x).
template <size_t N>
std::vector<std::array<double, N>> rk4(
    const std::function<std::array<double, N>(const std::array<double, N>&)>& f,
    std::array<double, N> x, double tEnd, double sampleStep, int substeps) {
  return rk4<N>([&f](double, const std::array<double, N>& y) { return f(y); }, x, tEnd, sampleStep,
                substeps);
}

}  // namespace ergon::test
