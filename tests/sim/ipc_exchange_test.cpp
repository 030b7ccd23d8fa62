// IPC blocks in a run: what is sent at each output time, what comes back held as outputs,
// peers that refuse or fail mid-run, outputs left out without a peer, returns refused in
// the equations. The peer here is a fake in the test; tests/visual couples ergon-visual.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ergon/base/error.h"
#include "test_models.h"

namespace ergon::sim {
namespace {

using dae::test::buildInline;
using dae::test::columnIndex;

// x' = -x from 1; the ipc block sends x and t, and receives their sum ("s") and product.
const char* kModel = R"(
  "name": "ipc-demo",
  "elements": [
    {"id": "x", "kind": "integrator", "x0": 1},
    {"id": "minus", "kind": "gain", "k": -1},
    {"id": "clock", "kind": "expr", "expr": "t"},
    {"id": "peer", "kind": "ipc", "inputs": ["a", "b"], "returns": ["s", "prod"]}
  ],
  "signals": [
    {"from": "x", "to": "minus"}, {"from": "minus", "to": "x"},
    {"from": "x", "to": "peer.a"}, {"from": "clock", "to": "peer.b"}
  ],
  "outputs": [
    {"name": "x", "expr": "x"},
    {"name": "s", "expr": "peer.s"},
    {"name": "twice", "expr": "2*peer.prod"}
  ],
  "run": {"t_end": 1, "step": 0.1, "rtol": 1e-9, "atol": 1e-12}
)";

// A peer computing from what it gets; it can refuse to start or fail at one exchange.
class FakePeer : public Exchange {
 public:
  int failAt = -1;            ///< exchange number (0-based) that fails; -1: none
  int delayMicroseconds = 0;  ///< how long each exchange takes
  bool refuse = false;
  int calls = 0;
  int ended = 0;
  std::vector<std::string> inputNames, returnNames;
  std::vector<std::pair<double, std::vector<double>>> seen;

  bool begin(const dae::IpcBlock& block, std::string& error) override {
    inputNames = block.inputNames;
    returnNames = block.returnNames;
    if (refuse) error = "refused for the test";
    return !refuse;
  }
  bool exchange(double t, const std::vector<double>& sent, std::vector<double>& received,
                std::string& error) override {
    if (calls++ == failAt) {
      error = "the peer went away";
      return false;
    }
    if (delayMicroseconds > 0)
      std::this_thread::sleep_for(std::chrono::microseconds(delayMicroseconds));
    seen.emplace_back(t, sent);
    received = {sent[0] + sent[1], sent[0] * sent[1]};
    return true;
  }
  void end() override { ++ended; }
};

// Runs `model` with `peer` as the peer of its ipc block "peer".
SimulationResult runWith(const dae::BuiltModel& model, const std::shared_ptr<FakePeer>& peer) {
  RunRequest request = defaultRequest(model);
  request.exchanges["peer"] = peer;
  return simulate(model, request);
}

// Joins a run's notes for matching.
std::string notesOf(const SimulationResult& r) {
  std::string all;
  for (const auto& n : r.notes)
    all += n + "\n";
  return all;
}

TEST(IpcExchange, SendsTheInputsAtEachOutputTimeAndHoldsTheReturns) {
  dae::BuiltModel model = buildInline(kModel);
  ASSERT_EQ(model.ipcBlocks.size(), 1u);
  auto peer = std::make_shared<FakePeer>();
  SimulationResult r = runWith(model, peer);
  ASSERT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  EXPECT_EQ(peer->inputNames, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(peer->returnNames, (std::vector<std::string>{"s", "prod"}));
  ASSERT_EQ(r.table.rows.size(), 11u);
  ASSERT_EQ(peer->seen.size(), 11u);
  EXPECT_EQ(peer->ended, 1);
  const int x = columnIndex(r.table, "x"), s = columnIndex(r.table, "s"),
            twice = columnIndex(r.table, "twice");
  ASSERT_GE(twice, 0);
  for (size_t k = 0; k < r.table.rows.size(); ++k) {
    const auto& row = r.table.rows[k];
    const double t = row[0];
    // Sent: x(t) = exp(-t) and t, at the sample's time.
    EXPECT_DOUBLE_EQ(peer->seen[k].first, t);
    EXPECT_NEAR(peer->seen[k].second[0], std::exp(-t), 1e-8);
    EXPECT_DOUBLE_EQ(peer->seen[k].second[1], t);
    // Received at the same sample: the peer's answer to this sample's values.
    EXPECT_DOUBLE_EQ(row[static_cast<size_t>(s)], row[static_cast<size_t>(x)] + t);
    EXPECT_DOUBLE_EQ(row[static_cast<size_t>(twice)], 2 * row[static_cast<size_t>(x)] * t);
  }
}

TEST(IpcExchange, APeerSlowerThanTheRunHoldsItButEverySampleGetsItsOwnAnswer) {
  // 5001 samples and a peer that takes 20 us or more per exchange: the integration runs ahead until
  // thousands of samples wait for answers, then waits for the peer; no answer may land on
  // another sample's row.
  std::string text = kModel;
  text.replace(text.find(R"("step": 0.1)"), 11, R"("step": 2e-4)");
  dae::BuiltModel model = buildInline(text);
  auto peer = std::make_shared<FakePeer>();
  peer->delayMicroseconds = 20;
  SimulationResult r = runWith(model, peer);
  ASSERT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  ASSERT_EQ(r.table.rows.size(), 5001u);
  ASSERT_EQ(peer->seen.size(), 5001u);
  const size_t x = static_cast<size_t>(columnIndex(r.table, "x"));
  const size_t s = static_cast<size_t>(columnIndex(r.table, "s"));
  for (size_t k = 0; k < r.table.rows.size(); ++k) {
    const auto& row = r.table.rows[k];
    ASSERT_DOUBLE_EQ(peer->seen[k].first, row[0]) << "sample " << k;
    ASSERT_DOUBLE_EQ(row[s], row[x] + row[0]) << "sample " << k;
  }
}

TEST(IpcExchange, APeerThatFailsMidRunLeavesItsColumnsEmptyAndTheRunGoesOn) {
  dae::BuiltModel model = buildInline(kModel);
  auto peer = std::make_shared<FakePeer>();
  peer->failAt = 4;
  SimulationResult r = runWith(model, peer);
  ASSERT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  ASSERT_EQ(r.table.rows.size(), 11u);
  EXPECT_EQ(peer->calls, 5);  // no exchange after the failure
  EXPECT_EQ(peer->ended, 1);
  const size_t s = static_cast<size_t>(columnIndex(r.table, "s"));
  const size_t x = static_cast<size_t>(columnIndex(r.table, "x"));
  for (size_t k = 0; k < r.table.rows.size(); ++k) {
    EXPECT_EQ(std::isnan(r.table.rows[k][s]), k >= 4) << "sample " << k;
    EXPECT_NEAR(r.table.rows[k][x], std::exp(-r.table.rows[k][0]), 1e-8);
  }
  EXPECT_NE(notesOf(r).find("ipc block 'peer' at t = 0.4 s: the peer went away; the run goes on"),
            std::string::npos)
      << notesOf(r);
  // Empty fields in the CSV from then on.
  const std::string csv = toCsv(r.table);
  EXPECT_NE(csv.find("\n0.4,"), std::string::npos);
  EXPECT_NE(csv.find(",,\n"), std::string::npos) << csv;
}

TEST(IpcExchange, APeerThatRefusesToStartIsNotUsed) {
  dae::BuiltModel model = buildInline(kModel);
  auto peer = std::make_shared<FakePeer>();
  peer->refuse = true;
  SimulationResult r = runWith(model, peer);
  ASSERT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  EXPECT_EQ(peer->calls, 0);
  // The declared outputs stay, empty.
  ASSERT_EQ(r.table.columns, (std::vector<std::string>{"t", "x", "s", "twice"}));
  ASSERT_FALSE(r.table.rows.empty());
  for (const auto& row : r.table.rows) {
    EXPECT_TRUE(std::isnan(row[2]));
    EXPECT_TRUE(std::isnan(row[3]));
  }
  EXPECT_NE(notesOf(r).find("ipc block 'peer': refused for the test"), std::string::npos)
      << notesOf(r);
}

TEST(IpcExchange, OutputsOfAnUnconnectedBlockAreLeftOutWithANote) {
  dae::BuiltModel model = buildInline(kModel);
  SimulationResult r = simulate(model, defaultRequest(model));
  ASSERT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  EXPECT_EQ(r.table.columns, (std::vector<std::string>{"t", "x"}));
  EXPECT_NE(notesOf(r).find("outputs s, twice need ipc block 'peer' connected"), std::string::npos)
      << notesOf(r);
}

TEST(IpcExchange, ReturnsInTheEquationsAreRefusedNamingTheElement) {
  std::string model = kModel;
  // Feed a return into the integrator's input: the dynamics would see a held value.
  model.replace(model.find(R"({"from": "minus", "to": "x"})"), 28,
                R"({"from": "peer.s", "to": "x"})");
  // Built for listings (trees) and only to run (from the arena): the same refusal.
  for (bool keepForListings : {true, false}) {
    dae::BuildOptions options;
    options.keepForListings = keepForListings;
    try {
      buildInline(model, options);
      FAIL() << "expected an InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("uses values returned by an ipc block"),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("element x"), std::string::npos) << e.what();
    }
  }
}

TEST(IpcExchange, BadBlocksAreRefusedNamingTheElement) {
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {R"("returns": ["s", "prod"])", R"("returns": [])", "needs \"returns\""},
      {R"("returns": ["s", "prod"])", R"("returns": ["s", "s"])", "names \"s\" twice"},
      {R"("returns": ["s", "prod"])", R"("returns": ["s", "1x"])", "must be an array of names"},
      {R"("inputs": ["a", "b"], )", "", "needs \"inputs\""},
      {R"("expr": "2*peer.prod")", R"("expr": "2*peer.nothing")",
       "returns s, prod, not \"nothing\""},
  };
  for (const auto& c : cases) {
    std::string model = kModel;
    model.replace(model.find(c.from), c.from.size(), c.to);
    try {
      buildInline(model);
      ADD_FAILURE() << "expected an InputError for " << c.to;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("peer"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ergon::sim
