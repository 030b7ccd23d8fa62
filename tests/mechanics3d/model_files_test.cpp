// Every model file of models/mechanics3d-examples is in canonical form (parse then serialize
// reproduces it byte for byte, as `ergon format --check` requires) and builds.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "ergon/base/file_io.h"
#include "ergon/dae/model_build.h"
#include "ergon/model/bgm_file.h"

namespace ergon::mechanics3d_test {
namespace {

const std::string kDir = std::string(ERGON_MODELS_DIR) + "/mechanics3d-examples";

// The .bgm files of the directory, sorted so failures name them in a stable order.
std::vector<std::string> modelFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kDir))
    if (entry.is_regular_file() && entry.path().extension() == ".bgm") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Mechanics3dModelFiles, AreCanonical) {
  const auto files = modelFiles();
  // At least the two models of this directory.
  for (const char* name : {"double-pendulum.bgm", "tumbling-body.bgm"})
    EXPECT_NE(std::find(files.begin(), files.end(), kDir + "/" + name), files.end()) << name << " missing";
  for (const auto& path : files) {
    SCOPED_TRACE(path);
    const std::string text = readFile(path);
    std::string again;
    ASSERT_NO_THROW(again = model::serializeComponent(model::parseComponent(text, path)));
    EXPECT_EQ(again, text);
  }
  std::cout << "[measured] " << files.size() << " mechanics3d example files are canonical\n";
}

TEST(Mechanics3dModelFiles, Build) {
  // Each file loads, flattens and compiles (references to the library resolve).
  for (const auto& path : modelFiles()) {
    SCOPED_TRACE(path);
    dae::BuiltModel model;
    ASSERT_NO_THROW(model = dae::buildModel(path));
    EXPECT_GT(model.dae->size(), 0);
    EXPECT_FALSE(model.outputNames.empty());
  }
}

}  // namespace
}  // namespace ergon::mechanics3d_test
