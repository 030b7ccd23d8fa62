// The private open-addressing map of the tape compiler against std::unordered_map.

#include "open_hash_map.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <unordered_map>

namespace ergon::expr::detail {
namespace {

struct Mixed {
  size_t operator()(std::uint64_t k) const { return mixBits(k); }
};

// Poor hashing on purpose: many keys share a slot, so probing chains get long.
struct Clustered {
  size_t operator()(std::uint64_t k) const { return static_cast<size_t>(k % 7); }
};

template <class Hash>
void compareWithStandardMap(size_t reserved) {
  OpenHashMap<std::uint64_t, int, Hash> map;
  if (reserved) map.reserve(reserved);
  std::unordered_map<std::uint64_t, int> reference;
  std::mt19937_64 random(42);
  for (int i = 0; i < 5000; ++i) {
    std::uint64_t key = random() % 3000;  // repeats on purpose
    int value = static_cast<int>(random() % 1000);
    const int& stored = map.insert(key, value);
    auto [it, fresh] = reference.emplace(key, value);
    ASSERT_EQ(stored, it->second) << key;
    static_cast<void>(fresh);
  }
  EXPECT_EQ(map.size(), reference.size());
  for (std::uint64_t key = 0; key < 3500; ++key) {
    const int* found = map.find(key);
    auto it = reference.find(key);
    ASSERT_EQ(found != nullptr, it != reference.end()) << key;
    if (found) {
      EXPECT_EQ(*found, it->second) << key;
    }
  }
}

TEST(OpenHashMap, AgreesWithTheStandardMap) {
  compareWithStandardMap<Mixed>(0);
  compareWithStandardMap<Mixed>(10000);
  compareWithStandardMap<Clustered>(0);
}

TEST(OpenHashMap, EmptyMapFindsNothing) {
  OpenHashMap<std::uint64_t, int, Mixed> map;
  EXPECT_EQ(map.find(1), nullptr);
  EXPECT_EQ(map.size(), 0u);
  map.insert(1, 5);
  EXPECT_EQ(map.insert(1, 7), 5);  // the first value stays
  ASSERT_NE(map.find(1), nullptr);
  EXPECT_EQ(*map.find(1), 5);
}

}  // namespace
}  // namespace ergon::expr::detail
