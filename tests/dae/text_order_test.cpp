// The sort key of text_order.h against the standard comparison of strings, over random short
// texts from a small alphabet (so that equal prefixes, prefixes of each other and NUL bytes
// are common) and the texts of element ids.

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "text_order.h"

namespace ergon::dae::detail {
namespace {

TEST(TextOrder, PrefixOrderAgreesWithStringOrder) {
  std::mt19937 rng(3);
  const char alphabet[] = {'\0', 'a', 'b', 'z', '1', '9', '.', '\xff'};
  std::uniform_int_distribution<int> length(0, 12), letter(0, 7);
  std::vector<std::string> texts = {"",   "mass1", "mass10", "mass2", "damper9999", "damper10000",
                                    "v1", "v1-z1", "z1"};
  for (int i = 0; i < 400; ++i) {
    std::string t;
    for (int k = length(rng); k > 0; --k)
      t += alphabet[letter(rng)];
    texts.push_back(t);
  }
  int decided = 0;
  for (const auto& a : texts)
    for (const auto& b : texts) {
      const auto pa = orderPrefix(a), pb = orderPrefix(b);
      if (pa < pb) {
        EXPECT_LT(a, b);
        ++decided;
      }
      if (a == b) {
        EXPECT_EQ(pa, pb);
      }
      if (a < b) {
        EXPECT_LE(pa, pb);
      }
    }
  EXPECT_GT(decided, 50000);  // the key decides most pairs alone
}

}  // namespace
}  // namespace ergon::dae::detail
