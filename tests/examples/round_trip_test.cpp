// Every .bgm file under models/ is in canonical form: parse then serialize reproduces it
// byte for byte.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "ergon/base/file_io.h"
#include "ergon/model/bgm_file.h"

namespace ergon::examples_test {
namespace {

TEST(ModelFiles, EveryBgmRoundTripsByteForByte) {
  // Collect the files first, sorted, so failures name them in a stable order.
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(ERGON_MODELS_DIR))
    if (entry.is_regular_file() && entry.path().extension() == ".bgm") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  // models/examples has the mass-spring-damper and the eight examples of this directory,
  // models/library at least the mass-spring cell.
  EXPECT_GE(files.size(), 10u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const std::string text = readFile(path.string());
    std::string again;
    ASSERT_NO_THROW(again = model::serializeComponent(model::parseComponent(text, path.string())));
    EXPECT_EQ(again, text);
  }
  std::cout << "[measured] " << files.size() << " .bgm files round-trip\n";
}

}  // namespace
}  // namespace ergon::examples_test
