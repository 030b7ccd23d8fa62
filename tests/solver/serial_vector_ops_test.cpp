// The optimised serial vector operations against SUNDIALS' own serial vector: every
// operation IDA uses, on random vectors and on the coefficients with special cases
// (0, 1, -1, a = b, a = -b), in place and not, must give bit-identical results.

#include "serial_vector_ops.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

namespace ergon::solver {
namespace {

constexpr sunindextype kLength = 1031;  // not a multiple of any vector width

// Two sets of vectors with the same contents: one with SUNDIALS' operations, one with
// the optimised ones.
class SerialVectorOpsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &context_), 0);
    std::mt19937_64 random(20261218);
    std::uniform_real_distribution<double> value(-3.0, 3.0);
    for (int k = 0; k < 4; ++k) {
      reference_[k] = N_VNew_Serial(kLength, context_);
      optimised_[k] = N_VNew_Serial(kLength, context_);
      useOptimisedSerialOperations(optimised_[k]);
      for (sunindextype i = 0; i < kLength; ++i) {
        // Some exact zeros (for the inverse test and the masked norm).
        double v = (i % 17 == 3) ? 0.0 : value(random);
        NV_Ith_S(reference_[k], i) = v;
        NV_Ith_S(optimised_[k], i) = v;
      }
    }
  }
  void TearDown() override {
    for (int k = 0; k < 4; ++k) {
      N_VDestroy(reference_[k]);
      N_VDestroy(optimised_[k]);
    }
    SUNContext_Free(&context_);
  }

  // Vector k of both sets holds the same bits.
  void expectSame(int k) const {
    EXPECT_EQ(std::memcmp(N_VGetArrayPointer(reference_[k]), N_VGetArrayPointer(optimised_[k]),
                          sizeof(double) * kLength),
              0)
        << "vector " << k;
  }

  // Both sets hold the same bits, every vector.
  void expectAllSame() const {
    for (int k = 0; k < 4; ++k)
      expectSame(k);
  }

  SUNContext context_ = nullptr;
  N_Vector reference_[4] = {};
  N_Vector optimised_[4] = {};
};

// The coefficients SUNDIALS treats specially, and ordinary ones.
const double kCoefficients[] = {1.0, -1.0, 0.0, 0.37, -2.5, 0.37};

TEST_F(SerialVectorOpsTest, LinearSumEveryCaseAndAliasing) {
  for (double a : kCoefficients) {
    for (double b : {1.0, -1.0, 0.0, 0.37, -0.37, 1.7}) {
      // z distinct, z = x, z = y.
      for (int target : {2, 0, 1}) {
        N_VLinearSum(a, reference_[0], b, reference_[1], reference_[target]);
        N_VLinearSum(a, optimised_[0], b, optimised_[1], optimised_[target]);
        expectAllSame();
        // Keep the values bounded for the next round.
        N_VScale(0.5, reference_[target], reference_[target]);
        N_VScale(0.5, optimised_[target], optimised_[target]);
      }
    }
  }
}

TEST_F(SerialVectorOpsTest, ElementwiseOperations) {
  for (double c : kCoefficients) {
    N_VScale(c, reference_[0], reference_[2]);
    N_VScale(c, optimised_[0], optimised_[2]);
    expectSame(2);
    N_VScale(c, reference_[3], reference_[3]);
    N_VScale(c, optimised_[3], optimised_[3]);
    expectSame(3);
    N_VAddConst(reference_[0], c, reference_[2]);
    N_VAddConst(optimised_[0], c, optimised_[2]);
    expectSame(2);
    N_VConst(c, reference_[3]);
    N_VConst(c, optimised_[3]);
    expectSame(3);
  }
  N_VProd(reference_[0], reference_[1], reference_[2]);
  N_VProd(optimised_[0], optimised_[1], optimised_[2]);
  expectSame(2);
  N_VDiv(reference_[0], reference_[1], reference_[2]);  // divisions by zero included
  N_VDiv(optimised_[0], optimised_[1], optimised_[2]);
  expectSame(2);
  N_VAbs(reference_[1], reference_[2]);
  N_VAbs(optimised_[1], optimised_[2]);
  expectSame(2);
  N_VInv(reference_[1], reference_[2]);
  N_VInv(optimised_[1], optimised_[2]);
  expectSame(2);
}

// Reductions compared as bits (EXPECT_EQ on doubles is exact).
TEST_F(SerialVectorOpsTest, Reductions) {
  N_VAbs(reference_[1], reference_[3]);  // positive weights
  N_VAbs(optimised_[1], optimised_[3]);
  EXPECT_EQ(N_VDotProd(reference_[0], reference_[1]), N_VDotProd(optimised_[0], optimised_[1]));
  EXPECT_EQ(N_VMaxNorm(reference_[0]), N_VMaxNorm(optimised_[0]));
  EXPECT_EQ(N_VMin(reference_[0]), N_VMin(optimised_[0]));
  EXPECT_EQ(N_VWrmsNorm(reference_[0], reference_[3]), N_VWrmsNorm(optimised_[0], optimised_[3]));
  EXPECT_EQ(N_VWSqrSumLocal(reference_[0], reference_[3]),
            N_VWSqrSumLocal(optimised_[0], optimised_[3]));
  EXPECT_EQ(N_VWrmsNormMask(reference_[0], reference_[3], reference_[2]),
            N_VWrmsNormMask(optimised_[0], optimised_[3], optimised_[2]));
  EXPECT_EQ(N_VWSqrSumMaskLocal(reference_[0], reference_[3], reference_[2]),
            N_VWSqrSumMaskLocal(optimised_[0], optimised_[3], optimised_[2]));
  EXPECT_GT(N_VWrmsNorm(optimised_[0], optimised_[3]), 0.0);
}

// IDA's work vectors are clones: they keep the optimised operations.
TEST_F(SerialVectorOpsTest, ClonesKeepTheOperations) {
  N_Vector clone = N_VClone(optimised_[0]);
  EXPECT_EQ(clone->ops->nvlinearsum, optimised_[0]->ops->nvlinearsum);
  EXPECT_NE(clone->ops->nvlinearsum, reference_[0]->ops->nvlinearsum);
  EXPECT_EQ(N_VGetVectorID(clone), SUNDIALS_NVEC_SERIAL);
  N_VDestroy(clone);
}

}  // namespace
}  // namespace ergon::solver
