#pragma once
// A reaction network as bond-graph tools for biochemistry write it (issue 17's ported case that
// failed in IDACalcIC at K_B = 2.0001 and ran for its neighbours): A + B <-> C, each species a
// C element with the chemical potential mu = RT log(K q) of its amount q (Ce), the reaction an
// R on the 1-junction that takes the forward affinity mu_A + mu_B in and gives mu_C out, its
// flux by mass action in Marcelin-de Donder form, v = kappa (exp(A_f/RT) - exp(A_r/RT)) with
// A_f = e + mu_C (e, the R's effort, is A_f - A_r) and A_r = mu_C linked in as a signal.
// Amounts [mol], potentials in units of RT (RT = 1), flux [mol/s]; K [1/mol], kappa [mol/s].
// Shared by its test against the closed form (reaction_network_test.cpp) and the permutation
// test (permuted_models_test.cpp).

#include <cmath>
#include <string>

namespace ergon::sim::test_models {

/// The model's parameters (the file's values; K_B is varied by the tests).
struct ReactionParameters {
  double kA = 1.0, kB = 2.0001, kC = 3.0;  // [1/mol]
  double kappa = 0.5;                      // [mol/s]
  double a0 = 1.0, b0 = 0.5, c0 = 0.1;     // start amounts [mol]
};

inline std::string reactionNetwork() {
  return R"m({"format": "ergon-bgm", "version": 1, "name": "reaction-network",
  "parameters": [{"name": "RT", "value": 1.0}, {"name": "K_A", "value": 1.0},
                 {"name": "K_B", "value": 2.0001}, {"name": "K_C", "value": 3.0},
                 {"name": "kappa", "value": 0.5}, {"name": "a0", "value": 1.0},
                 {"name": "b0", "value": 0.5}, {"name": "c0", "value": 0.1}],
  "elements": [
    {"id": "ceA", "kind": "C", "e": "RT*log(K_A*q)", "q0": "a0", "position": [0.0, 0.0]},
    {"id": "ceB", "kind": "C", "e": "RT*log(K_B*q)", "q0": "b0", "position": [0.0, 1.0]},
    {"id": "rx", "kind": "1", "position": [1.0, 0.0]},
    {"id": "re", "kind": "R", "f": "kappa*(exp((e + mu_r)/RT) - exp(mu_r/RT))",
     "inputs": ["mu_r"], "position": [1.0, 1.0]},
    {"id": "ceC", "kind": "C", "e": "RT*log(K_C*q)", "q0": "c0", "position": [2.0, 0.0]}],
  "bonds": [{"from": "ceA", "to": "rx"}, {"from": "ceB", "to": "rx"},
            {"from": "rx", "to": "ceC"}, {"from": "rx", "to": "re"}],
  "signals": [{"from": "ceC.e", "to": "re.mu_r"}],
  "outputs": [{"name": "a", "expr": "ceA.q"}, {"name": "b", "expr": "ceB.q"},
              {"name": "c", "expr": "ceC.q"}, {"name": "v", "expr": "re.f"}]})m";
}

/// The closed form. With the extent x (a = a0 - x, b = b0 - x, c = c0 + x), mass action gives
/// x' = kappa (K_A K_B a b - K_C c) = alpha (x - x1)(x - x2), alpha = kappa K_A K_B, x1 < x2 the
/// roots of the quadratic (real: its discriminant is a sum of positive terms here); from x = 0,
/// (x - x1)/(x - x2) = (x1/x2) exp(-alpha (x2 - x1) t), so x tends to the equilibrium x1.
struct ReactionSolution {
  ReactionParameters p;
  double alpha() const { return p.kappa * p.kA * p.kB; }
  // x^2 - s x + q = 0: the sum and product of the roots.
  double sum() const { return p.a0 + p.b0 + p.kC / (p.kA * p.kB); }
  double product() const { return p.a0 * p.b0 - p.kC * p.c0 / (p.kA * p.kB); }
  double x2() const { return 0.5 * (sum() + std::sqrt(sum() * sum() - 4.0 * product())); }
  double x1() const { return product() / x2(); }  // no cancellation
  double extent(double t) const {
    const double q = x1() / x2() * std::exp(-alpha() * (x2() - x1()) * t);
    return (x1() - q * x2()) / (1.0 - q);
  }
  double a(double t) const { return p.a0 - extent(t); }
  double b(double t) const { return p.b0 - extent(t); }
  double c(double t) const { return p.c0 + extent(t); }
  double flux(double t) const { return p.kappa * (p.kA * p.kB * a(t) * b(t) - p.kC * c(t)); }
};

}  // namespace ergon::sim::test_models
