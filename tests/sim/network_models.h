#pragma once
// The electrical networks of issue 17 whose algebraic unknowns jump at a time event, shared by
// their tests against closed forms (algebraic_loop_events_test.cpp) and the permutation test
// (permuted_models_test.cpp). Voltages [V] are efforts, currents [A] flows, times [s].

#include <string>

namespace ergon::sim::test_models {

// Se(E) -> 1{R1} -> TF n -> 0{R2, 2 R2 from t1} (the node) -> 1{R3, C}.
inline std::string tfLoop() {
  return R"m({"format": "ergon-bgm", "version": 1, "name": "tf-loop",
  "parameters": [{"name": "E0", "value": 2.0}, {"name": "E1", "value": 10.0},
                 {"name": "t1", "value": 0.4}, {"name": "R1", "value": 1000.0},
                 {"name": "R2", "value": 2000.0}, {"name": "R3", "value": 500.0},
                 {"name": "n", "value": 2.5}, {"name": "C", "value": 0.001}],
  "elements": [
    {"id": "source", "kind": "Se", "e": "E0 + (E1 - E0)*step(t1)", "position": [0.0, 0.0]},
    {"id": "s", "kind": "1", "position": [1.0, 0.0]},
    {"id": "r1", "kind": "R", "R": "R1", "position": [1.0, 1.0]},
    {"id": "tf", "kind": "TF", "m": "n", "position": [2.0, 0.0]},
    {"id": "node", "kind": "0", "position": [3.0, 0.0]},
    {"id": "r2", "kind": "R", "R": "R2*(1 + step(t1))", "position": [3.0, 1.0]},
    {"id": "m", "kind": "1", "position": [4.0, 0.0]},
    {"id": "r3", "kind": "R", "R": "R3", "position": [4.0, 1.0]},
    {"id": "capacitor", "kind": "C", "C": "C", "position": [5.0, 0.0]}],
  "bonds": [{"from": "source", "to": "s"}, {"from": "s", "to": "r1"},
            {"from": "s", "to": "tf.p1"}, {"from": "tf.p2", "to": "node"},
            {"from": "node", "to": "r2"}, {"from": "node", "to": "m"},
            {"from": "m", "to": "r3"}, {"from": "m", "to": "capacitor"}],
  "outputs": [{"name": "v_C", "expr": "capacitor.e"}, {"name": "v_node", "expr": "node.e"},
              {"name": "i_source", "expr": "r1.f"}, {"name": "i_shunt", "expr": "r2.f"}],
  "run": {"t_end": 2.0, "step": 0.01}})m";
}

// Sf(f) -> 0{C, R}, started at rest at the steady state of f0 (q0 = C R f0: every value 1 or
// 0), the flow stepping to f1 at t1.
inline std::string parallelRc() {
  return R"m({"format": "ergon-bgm", "version": 1, "name": "parallel-rc",
  "parameters": [{"name": "f0", "value": 1.0}, {"name": "f1", "value": 3.0},
                 {"name": "t1", "value": 0.4}, {"name": "R", "value": 1.0},
                 {"name": "C", "value": 0.5}],
  "elements": [
    {"id": "source", "kind": "Sf", "f": "f0 + (f1 - f0)*step(t1)", "position": [0.0, 0.0]},
    {"id": "j", "kind": "0", "position": [1.0, 0.0]},
    {"id": "capacitor", "kind": "C", "C": "C", "q0": "C*R*f0", "position": [2.0, 0.0]},
    {"id": "resistor", "kind": "R", "R": "R", "position": [1.0, 1.0]}],
  "bonds": [{"from": "source", "to": "j"}, {"from": "j", "to": "capacitor"},
            {"from": "j", "to": "resistor"}],
  "outputs": [{"name": "v", "expr": "j.e"}, {"name": "i_C", "expr": "capacitor.f"},
              {"name": "i_R", "expr": "resistor.f"}],
  "run": {"t_end": 2.0, "step": 0.01}})m";
}

}  // namespace ergon::sim::test_models
