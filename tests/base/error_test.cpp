// ERGON_ASSERT: a failed condition throws InternalError naming the condition, the values of
// a comparison's two sides, and the place in the source; a condition that holds throws nothing.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ergon/base/error.h"

namespace ergon {
namespace {

// The message of the InternalError `f` throws ("" when it throws nothing).
template <class F>
std::string failureOf(F&& f) {
  try {
    f();
  } catch (const InternalError& e) {
    return e.what();
  }
  return {};
}

TEST(ErgonAssert, AFailedComparisonNamesBothValues) {
  const int i = 7;
  const int n = 3;
  const std::string m = failureOf([&] { ERGON_ASSERT(i < n); });
  EXPECT_EQ(m.rfind("internal error: i < n (7 < 3) at ", 0), 0u) << m;
  EXPECT_NE(m.find("error_test.cpp:"), std::string::npos) << m;
}

TEST(ErgonAssert, MixedSignednessAndFloatingValuesArePrinted) {
  const std::vector<int> v(2);
  const std::string m = failureOf([&] { ERGON_ASSERT(v.size() == 3); });
  EXPECT_NE(m.find("v.size() == 3 (2 == 3)"), std::string::npos) << m;
  const double x = 0.1;
  EXPECT_NE(failureOf([&] { ERGON_ASSERT(x > 0.5); }).find("(0.10000000000000001 > 0.5)"),
            std::string::npos);
}

TEST(ErgonAssert, PointersEnumsAndCompoundConditions) {
  const int* p = nullptr;
  EXPECT_NE(failureOf([&] { ERGON_ASSERT(p != nullptr); }).find("p != nullptr ("),
            std::string::npos);
  enum class Kind { A, B };
  const Kind k = Kind::B;
  EXPECT_NE(failureOf([&] { ERGON_ASSERT(k == Kind::A); }).find("(1 == 0)"), std::string::npos);
  const bool a = true, b = false;
  // A compound condition names itself only.
  const std::string m = failureOf([&] { ERGON_ASSERT(a && b); });
  EXPECT_EQ(m.rfind("internal error: a && b at ", 0), 0u) << m;
  EXPECT_NE(failureOf([&] { ERGON_ASSERT(b); }).find("b (false)"), std::string::npos);
}

TEST(ErgonAssert, AConditionThatHoldsThrowsNothing) {
  const int i = 2, n = 3;
  EXPECT_EQ(failureOf([&] { ERGON_ASSERT(i < n && n > 0); }), "");
  EXPECT_EQ(failureOf([&] { ERGON_ASSERT(i + 1 == n); }), "");
}

}  // namespace
}  // namespace ergon
