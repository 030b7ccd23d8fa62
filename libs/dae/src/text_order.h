#pragma once
// A cheap first key for sorting texts (element ids, bond ends) in their lexicographic order.

#include <cstdint>
#include <string>

namespace ergon::dae::detail {

/// The first eight bytes of `text` as a big-endian integer, zeros past its end: a < b
/// whenever orderPrefix(a) < orderPrefix(b) (a zero pads where a shorter text, which is the
/// smaller, ends), so only texts with equal prefixes need comparing in full.
inline std::uint64_t orderPrefix(const std::string& text) {
  std::uint64_t key = 0;
  for (size_t k = 0; k < 8; ++k)
    key = key << 8 | (k < text.size() ? static_cast<unsigned char>(text[k]) : 0U);
  return key;
}

}  // namespace ergon::dae::detail
