// dae::buildModel for running only (BuildOptions::keepForListings false): what only
// listings read is not kept, and what a run reads is what a build kept for listings gives.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <random>
#include <vector>

#include "ergon/dae/model_build.h"
#include "test_models.h"

namespace ergon::dae {
namespace {

// The flat bond graph and the causality report serve listings only (ergon check, the
// editor's strokes): a build for running only frees the one at once and does not make the
// other, while a build kept for listings has both (the mass-spring-damper's four bonds,
// each given a causality, between its five elements, the junction one of them).
TEST(ModelBuild, RunOnlyBuildKeepsNeitherBondGraphNorCausality) {
  const BuiltModel kept = test::buildInline(test::kMassSpringDamper);
  BuildOptions options;
  options.keepForListings = false;
  const BuiltModel runOnly = test::buildInline(test::kMassSpringDamper, options);

  EXPECT_EQ(kept.flat.graph.bonds.size(), 4U);
  EXPECT_EQ(kept.flat.graph.elements.size(), 5U);
  ASSERT_EQ(kept.causality.bonds.size(), 4U);
  for (const BondCausality& b : kept.causality.bonds)
    EXPECT_GE(b.effortInto, 0);

  EXPECT_TRUE(runOnly.flat.graph.bonds.empty());
  EXPECT_TRUE(runOnly.flat.graph.elements.empty());
  EXPECT_TRUE(runOnly.causality.bonds.empty());
}

// What a run evaluates is the same either way: the compiled residuals of the two builds
// agree bit for bit at random points (the build kept for listings is the oracle).
TEST(ModelBuild, RunOnlyBuildCompilesTheSameResiduals) {
  const BuiltModel kept = test::buildInline(test::kMassSpringDamper);
  BuildOptions options;
  options.keepForListings = false;
  const BuiltModel runOnly = test::buildInline(test::kMassSpringDamper, options);
  ASSERT_TRUE(kept.dae && runOnly.dae);
  const int n = kept.dae->size();
  ASSERT_EQ(runOnly.dae->size(), n);
  ASSERT_GT(n, 0);

  auto keptSpace = kept.dae->makeWorkspace();
  auto runSpace = runOnly.dae->makeWorkspace();
  std::mt19937 random(11);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> y(static_cast<size_t>(n)), yp(static_cast<size_t>(n));
    for (auto& v : y)
      v = value(random);
    for (auto& v : yp)
      v = value(random);
    const double t = 0.1 + trial;
    std::vector<double> a(static_cast<size_t>(n)), b(static_cast<size_t>(n));
    kept.dae->residual(*keptSpace, t, y.data(), yp.data(), a.data());
    runOnly.dae->residual(*runSpace, t, y.data(), yp.data(), b.data());
    for (int i = 0; i < n; ++i)
      EXPECT_EQ(a[static_cast<size_t>(i)], b[static_cast<size_t>(i)])
          << "residual " << i << " at trial " << trial;
  }
}

// Two tapes with the same instructions (operators, registers, constants' bits) and outputs.
void expectSameTape(const expr::Tape& a, const expr::Tape& b, const char* which) {
  SCOPED_TRACE(which);
  const std::vector<expr::Tape::Instruction> xs = a.instructions(), ys = b.instructions();
  ASSERT_EQ(xs.size(), ys.size());
  for (size_t k = 0; k < xs.size(); ++k) {
    const expr::Tape::Instruction& x = xs[k];
    const expr::Tape::Instruction& y = ys[k];
    ASSERT_TRUE(x.op == y.op && x.dst == y.dst && x.a == y.a && x.b == y.b && x.c == y.c &&
                std::memcmp(&x.value, &y.value, sizeof(double)) == 0)
        << "instruction " << k;
  }
  EXPECT_EQ(a.outputRegisters(), b.outputRegisters());
}

// A build for running only compiles its tapes from the arena where it can (no index
// reduction, no switches, no events) and from trees otherwise: for every example, the same
// tapes, pattern and starts as the build kept for listings, which compiles from trees.
TEST(ModelBuild, RunOnlyBuildCompilesTheSameTapes) {
  BuildOptions options;
  options.keepForListings = false;
  int smooth = 0;
  std::vector<std::filesystem::path> files;
  for (const char* dir : {ERGON_MODELS_DIR "/examples", ERGON_MODELS_DIR "/mechanics3d-examples"})
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".bgm") files.push_back(entry.path());
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const BuiltModel kept = buildModel(file.string());
    const BuiltModel runOnly = buildModel(file.string(), options);
    expectSameTape(runOnly.dae->residualTape(), kept.dae->residualTape(), "residual");
    expectSameTape(runOnly.dae->jacobianTape(), kept.dae->jacobianTape(), "jacobian");
    expectSameTape(runOnly.dae->relationTape(), kept.dae->relationTape(), "relations");
    EXPECT_EQ(runOnly.dae->jacobianPattern().rowIndex, kept.dae->jacobianPattern().rowIndex);
    EXPECT_EQ(runOnly.dae->differentialIds(), kept.dae->differentialIds());
    EXPECT_EQ(runOnly.dae->startValues(), kept.dae->startValues());
    EXPECT_EQ(runOnly.switching.times.size(), kept.switching.times.size());
    EXPECT_EQ(runOnly.switching.roots.size(), kept.switching.roots.size());
    if (!kept.indexReduced && kept.switching.roots.empty() && kept.switching.times.empty() &&
        kept.dae->relationCount() == 0)
      ++smooth;
  }
  EXPECT_GE(smooth, 1);  // the mass-spring-damper compiles from the arena
}

}  // namespace
}  // namespace ergon::dae
