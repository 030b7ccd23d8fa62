#pragma once
// Checks on error messages, shared by the tests of bad input.

#include <gtest/gtest.h>

#include <string>

#include "ergon/base/error.h"

namespace ergon::test {

/// The message of the ergon::InputError that `f` throws; fails the test when it throws none.
template <typename F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const ergon::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an ergon::InputError";
  return "";
}

/// Succeeds when `text` contains `part`.
inline ::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

}  // namespace ergon::test
