#pragma once
// Private: a hash map with open addressing (linear probing) for the expression library's hot
// lookups (tape compilation): one flat array, no allocation per entry, no erase.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace ergon::expr::detail {

/// Maps Key to Value; Hash gives a well-mixed size_t for a key. Keys compare with ==.
template <class Key, class Value, class Hash>
class OpenHashMap {
 public:
  /// Room for `n` entries without growing.
  void reserve(size_t n) {
    size_t capacity = 16;
    while (!fits(n, capacity)) capacity *= 2;
    if (capacity > slots_.size()) rehash(capacity);
  }

  /// The value stored for `key`, or nullptr.
  const Value* find(const Key& key) const {
    if (slots_.empty()) return nullptr;
    for (size_t i = Hash()(key) & mask();; i = (i + 1) & mask()) {
      const Slot& s = slots_[i];
      if (!s.used) return nullptr;
      if (s.key == key) return &s.value;
    }
  }

  /// Stores `value` for `key` unless the key is present; returns the stored value.
  const Value& insert(const Key& key, const Value& value) {
    if (!fits(size_ + 1, slots_.size())) rehash(slots_.empty() ? 16 : 2 * slots_.size());
    for (size_t i = Hash()(key) & mask();; i = (i + 1) & mask()) {
      Slot& s = slots_[i];
      if (s.used) {
        if (s.key == key) return s.value;
        continue;
      }
      s.used = true;
      s.key = key;
      s.value = value;
      ++size_;
      return s.value;
    }
  }

  size_t size() const { return size_; }

 private:
  struct Slot {
    Key key{};
    Value value{};
    bool used = false;
  };

  size_t mask() const { return slots_.size() - 1; }
  // Whether `n` entries leave a table of `capacity` slots at most 70 % full.
  static bool fits(size_t n, size_t capacity) { return 10 * n <= 7 * capacity; }

  // Moves every entry into a table of `capacity` slots (a power of two).
  void rehash(size_t capacity) {
    std::vector<Slot> old(capacity);
    old.swap(slots_);
    size_ = 0;
    for (const Slot& s : old)
      if (s.used) insert(s.key, s.value);
  }

  std::vector<Slot> slots_;
  size_t size_ = 0;
};

/// A well-mixed hash of a 64-bit value (the finaliser of MurmurHash3).
inline size_t mixBits(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return static_cast<size_t>(h);
}

}  // namespace ergon::expr::detail
