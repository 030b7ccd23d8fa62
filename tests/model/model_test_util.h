#pragma once
// Helpers shared by the model tests: temporary directories, file writing and checks of
// error messages.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>

#include "ergon/base/error.h"
#include "temp_dir.h"

namespace ergon::model_test {

using ergon::test::TempDir;

/// Writes `text` to `path` (plain write, creating parent directories).
inline void writeText(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

/// Reads a whole file as bytes (empty when missing).
inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Runs `f`, expects an ergon::InputError whose message contains every one of `parts`;
/// returns the message (empty when the check failed) for further checks.
inline std::string expectInputError(const std::function<void()>& f,
                                    std::initializer_list<std::string> parts) {
  try {
    f();
  } catch (const InputError& e) {
    std::string message = e.what();
    for (const auto& part : parts)
      EXPECT_NE(message.find(part), std::string::npos)
          << "message lacks \"" << part << "\": " << message;
    return message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return {};
}

}  // namespace ergon::model_test
