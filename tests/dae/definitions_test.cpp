// Definitions of one file that use each other: an instance of #Cell whose inside holds an
// instance of #Mass, a sibling definition of the top, builds and runs (p' = F from rest, so
// the mass's velocity is F t / m); docs/file-format.md says which definitions a #Name sees.

#include <gtest/gtest.h>

#include "test_models.h"

namespace ergon::dae::test {
namespace {

const char* kSiblings = R"J(
  "parameters": [{"name": "F", "value": 2.0}],
  "definitions": {
    "Mass": {
      "parameters": [{"name": "m", "value": 4.0}],
      "elements": [{"id": "p", "kind": "port"}, {"id": "j", "kind": "1"},
                   {"id": "body", "kind": "I", "I": "m"}],
      "bonds": [{"from": "p", "to": "j"}, {"from": "j", "to": "body"}]
    },
    "Cell": {
      "elements": [{"id": "p", "kind": "port"}, {"id": "load", "kind": "component", "ref": "#Mass"}],
      "bonds": [{"from": "p", "to": "load.p"}]
    }
  },
  "elements": [{"id": "force", "kind": "Se", "e": "F"},
               {"id": "cell", "kind": "component", "ref": "#Cell"}],
  "bonds": [{"from": "force", "to": "cell.p"}],
  "outputs": [{"name": "v", "expr": "cell.load.body.f"}])J";

TEST(Definitions, ADefinitionUsesASiblingDefinitionOfTheSameFile) {
  BuiltModel model = buildInline(kSiblings);
  sim::SimulationResult r = runModel(model, 2.0, 0.5);
  expectCleanRun(r);
  const auto t = column(r.table, "t");
  const auto v = column(r.table, "v");
  ASSERT_EQ(t.size(), 5u);
  for (size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(v[i], 2.0 * t[i] / 4.0, 1e-9);
}

}  // namespace
}  // namespace ergon::dae::test
