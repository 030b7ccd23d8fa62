#pragma once
// Models of the event tests (model_events_test.cpp) that the permutation test
// (permuted_models_test.cpp) runs too: a mass-spring-damper under a given force (a pulse, a
// step) and a thermostat with hysteresis.

#include <string>

namespace ergon::sim::test_models {

// A mass-spring-damper driven by the force `force`, outputs x and v, run settings `run`.
inline std::string massSpringDamper(const std::string& force, const std::string& run) {
  return R"({"format": "ergon-bgm", "version": 1, "name": "msd",
  "parameters": [{"name": "m", "value": 1.0}, {"name": "k", "value": 4.0},
                 {"name": "b", "value": 0.4}],
  "elements": [
    {"id": "force", "kind": "Se", "e": ")" +
         force + R"(", "position": [0.0, 0.0]},
    {"id": "v", "kind": "1", "position": [1.0, 0.0]},
    {"id": "mass", "kind": "I", "I": "m", "position": [2.0, 0.0]},
    {"id": "spring", "kind": "C", "C": "1/k", "position": [3.0, 0.0]},
    {"id": "damper", "kind": "R", "R": "b", "position": [4.0, 0.0]}],
  "bonds": [{"from": "force", "to": "v"}, {"from": "v", "to": "mass"},
            {"from": "v", "to": "spring"}, {"from": "v", "to": "damper"}],
  "outputs": [{"name": "x", "expr": "spring.q"}, {"name": "v", "expr": "mass.f"}],
  "run": )" +
         run + "}";
}

// A thermostat with hysteresis: the room T' = (Ta + PR h - T)/tau [K/s] (Ta 10, PR 15,
// tau 100 s) from 18, the heater h (an integrator with no rate: a memory that only events
// change) off when the room passes Thi = 21 and on when it falls below Tlo = 19. Outputs T, h.
inline std::string thermostat() {
  return R"m({
  "format": "ergon-bgm", "version": 1, "name": "thermostat",
  "parameters": [{"name": "Ta", "value": 10.0}, {"name": "PR", "value": 15.0},
                 {"name": "tau", "value": 100.0}, {"name": "Tlo", "value": 19.0},
                 {"name": "Thi", "value": 21.0}],
  "elements": [
    {"id": "rate", "kind": "expr", "expr": "(Ta + PR*h - T)/tau", "inputs": ["T", "h"],
     "position": [0.0, 0.0]},
    {"id": "room", "kind": "integrator", "x0": 18.0, "position": [1.0, 0.0]},
    {"id": "none", "kind": "gain", "k": 0.0, "position": [2.0, 0.0]},
    {"id": "heater", "kind": "integrator", "x0": 1.0, "position": [3.0, 0.0]}],
  "signals": [{"from": "rate", "to": "room"}, {"from": "room", "to": "rate.T"},
              {"from": "heater", "to": "rate.h"}, {"from": "room", "to": "none"},
              {"from": "none", "to": "heater"}],
  "outputs": [{"name": "T", "expr": "room"}, {"name": "h", "expr": "heater"}],
  "events": [{"when": "room > Thi", "reinit": [{"state": "heater", "value": "0"}]},
             {"when": "room < Tlo", "reinit": [{"state": "heater", "value": "1"}]}],
  "run": {"t_end": 400.0, "step": 0.5, "rtol": 1e-09, "atol": 1e-11}})m";
}

}  // namespace ergon::sim::test_models
