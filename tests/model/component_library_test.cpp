// Tests of libs/model/src/component_library.cpp: "#Name" definitions, relative paths,
// "library:" references through explicit directories and ERGON_LIBRARY_PATH, and caching.

#include "ergon/model/component_library.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>

#include "ergon/base/error.h"
#include "ergon/model/bgm_file.h"
#include "model_test_util.h"

namespace ergon::model {
namespace {

namespace fs = std::filesystem;
using model_test::expectInputError;
using model_test::TempDir;
using model_test::writeText;

// A small component file with the given name.
std::string componentText(const std::string& name) {
  return R"({"format": "ergon-bgm", "version": 1, "name": ")" + name +
         R"(", "elements": [{"id": "p", "kind": "port"}]})";
}

// Sets (or unsets) an environment variable for the lifetime of the guard, then restores it.
class EnvGuard {
 public:
  EnvGuard(const char* name, const std::optional<std::string>& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      ::setenv(name, value->c_str(), 1);
    else
      ::unsetenv(name);
  }
  ~EnvGuard() {
    if (old_)
      ::setenv(name_.c_str(), old_->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  EnvGuard(const EnvGuard&) = delete;
  EnvGuard& operator=(const EnvGuard&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

// ---------------------------------------------------------------------------------------
// "#Name": definitions of the referring document
// ---------------------------------------------------------------------------------------

// "#Name" gives the referring document's own definition object, in the referring file.
TEST(ComponentLibrary, HashNameResolvesToTheLocalDefinition) {
  Component top = parseComponent(R"({"format": "ergon-bgm", "version": 1,
    "definitions": {"Cell": {"name": "cell", "elements": [{"id": "p", "kind": "port"}]}}})",
                                 "/m/top.bgm");
  ComponentLibrary library({"/nonexistent"});
  auto resolved = library.resolve("#Cell", top, "/m/top.bgm");
  EXPECT_EQ(resolved.component.get(), top.definitions.at("Cell").get());
  EXPECT_EQ(resolved.file, "/m/top.bgm");
  EXPECT_EQ(resolved.component->name, "cell");
}

// A definition sees its siblings and the definitions of every component it is defined in, the
// nearest first: #Pair (a sibling of Cell) is found from inside Cell, and Cell's own #Pair
// hides the top's from inside Cell's definitions. Without the file's top made known, only a
// component's own definitions are seen.
TEST(ComponentLibrary, HashNameSeesTheDefinitionsOfEnclosingComponents) {
  Component top = parseComponent(R"({"format": "ergon-bgm", "version": 1, "definitions": {
      "Pair": {"name": "top-pair"},
      "Cell": {"name": "cell", "definitions": {
        "Inner": {"name": "inner"},
        "Deep": {"name": "deep", "definitions": {"Leaf": {"name": "leaf"}}}}},
      "Other": {"name": "other", "definitions": {"Pair": {"name": "other-pair"}}}}})",
                                 "/m/top.bgm");
  ComponentLibrary library({"/nonexistent"});
  library.addDocument("/m/top.bgm", top);
  const Component& cell = *top.definitions.at("Cell");
  const Component& deep = *cell.definitions.at("Deep");
  const Component& leaf = *deep.definitions.at("Leaf");
  EXPECT_EQ(library.resolve("#Pair", cell, "/m/top.bgm").component->name, "top-pair");
  EXPECT_EQ(library.resolve("#Inner", leaf, "/m/top.bgm").component->name, "inner");
  EXPECT_EQ(library.resolve("#Other", leaf, "/m/top.bgm").component->name, "other");
  const Component& other = *top.definitions.at("Other");
  EXPECT_EQ(library.resolve("#Pair", other, "/m/top.bgm").component->name, "other-pair");
  // A definition of another branch is not seen.
  expectInputError([&] { library.resolve("#Leaf", cell, "/m/top.bgm"); },
                   {"/m/top.bgm", "no definition \"Leaf\""});
  ComponentLibrary unaware({"/nonexistent"});
  expectInputError([&] { unaware.resolve("#Pair", cell, "/m/top.bgm"); },
                   {"no definition \"Pair\""});
}

// The definitions of a file the library loads itself (a referenced file, not the model the
// build started from) see each other too: #Pair from inside that file's Cell, through a
// relative reference and through a symbolic link to the file.
TEST(ComponentLibrary, DefinitionsOfAReferencedFileSeeEachOther) {
  TempDir dir;
  writeText(dir.file("lib/cells.bgm"), R"({"format": "ergon-bgm", "version": 1, "name": "cells",
    "definitions": {"Pair": {"name": "pair"}, "Cell": {"name": "cell"}}})");
  fs::create_symlink(dir.file("lib/cells.bgm"), dir.file("lib/link.bgm"));
  Component top;
  for (const char* ref : {"lib/cells.bgm", "lib/link.bgm"}) {
    ComponentLibrary library({dir.file("nolib")});
    const auto cells = library.resolve(ref, top, dir.file("top.bgm"));
    const auto cell = library.resolve("#Cell", *cells.component, cells.file);
    EXPECT_EQ(library.resolve("#Pair", *cell.component, cell.file).component->name, "pair") << ref;
  }
}

// An unknown "#Name" names the definition and the file.
TEST(ComponentLibrary, UnknownHashNameIsAnInputError) {
  Component top;
  ComponentLibrary library;
  expectInputError([&] { library.resolve("#Missing", top, "/m/top.bgm"); },
                   {"/m/top.bgm", "no definition \"Missing\""});
}

// ---------------------------------------------------------------------------------------
// Relative paths
// ---------------------------------------------------------------------------------------

// A plain reference is a path relative to the referring file's directory.
TEST(ComponentLibrary, RelativePathIsResolvedFromTheReferringFile) {
  TempDir dir;
  writeText(dir.file("models/sub/cell.bgm"), componentText("cell"));
  writeText(dir.file("shared/other.bgm"), componentText("other"));
  Component top;
  ComponentLibrary library({dir.file("nolib")});
  auto cell = library.resolve("sub/cell.bgm", top, dir.file("models/top.bgm"));
  EXPECT_EQ(cell.component->name, "cell");
  EXPECT_EQ(fs::path(cell.file), fs::weakly_canonical(dir.file("models/sub/cell.bgm")));
  auto other = library.resolve("../shared/other.bgm", top, dir.file("models/top.bgm"));
  EXPECT_EQ(other.component->name, "other");
  EXPECT_EQ(fs::path(other.file), fs::weakly_canonical(dir.file("shared/other.bgm")));
}

// A missing relative file names the path looked for.
TEST(ComponentLibrary, MissingRelativeFileIsNamed) {
  TempDir dir;
  Component top;
  ComponentLibrary library;
  expectInputError([&] { library.resolve("sub/none.bgm", top, dir.file("top.bgm")); },
                   {dir.file("sub/none.bgm"), "not found"});
  // A directory is not a component file.
  fs::create_directories(dir.file("sub/adir.bgm"));
  expectInputError([&] { library.resolve("sub/adir.bgm", top, dir.file("top.bgm")); },
                   {dir.file("sub/adir.bgm"), "not found"});
}

// A broken referenced file gives the loader's error naming that file.
TEST(ComponentLibrary, BrokenReferencedFileNamesThatFile) {
  TempDir dir;
  writeText(dir.file("broken.bgm"),
            "{\n  \"format\": \"ergon-bgm\",\n  \"version\": 1,\n  \"elements\": 3\n}\n");
  Component top;
  ComponentLibrary library;
  expectInputError([&] { library.resolve("broken.bgm", top, dir.file("top.bgm")); },
                   {dir.file("broken.bgm"), "\"elements\" must be an array"});
}

// ---------------------------------------------------------------------------------------
// "library:" references
// ---------------------------------------------------------------------------------------

// Explicit library directories are searched in order: the first that has the file wins.
TEST(ComponentLibrary, LibraryReferenceSearchesExplicitDirsInOrder) {
  TempDir dir;
  writeText(dir.file("lib2/mech/cell.bgm"), componentText("from-lib2"));
  writeText(dir.file("lib2/mech/only2.bgm"), componentText("only-in-lib2"));
  writeText(dir.file("lib3/mech/cell.bgm"), componentText("from-lib3"));
  Component top;
  ComponentLibrary library({dir.file("lib1"), dir.file("lib2"), dir.file("lib3")});
  EXPECT_EQ(library.resolve("library:mech/cell.bgm", top, dir.file("m/top.bgm")).component->name,
            "from-lib2");
  EXPECT_EQ(library.resolve("library:mech/only2.bgm", top, dir.file("m/top.bgm")).component->name,
            "only-in-lib2");
  EXPECT_EQ(library.libraryDirsFor(dir.file("m/top.bgm")),
            (std::vector<std::string>{dir.file("lib1"), dir.file("lib2"), dir.file("lib3")}));
}

// A library reference that no directory has lists the directories searched.
TEST(ComponentLibrary, MissingLibraryComponentListsSearchedDirs) {
  TempDir dir;
  Component top;
  ComponentLibrary library({dir.file("libA"), dir.file("libB")});
  expectInputError(
      [&] { library.resolve("library:mech/none.bgm", top, dir.file("top.bgm")); },
      {"library:mech/none.bgm", "not found in the library", dir.file("libA"), dir.file("libB")});
}

// Explicit directories take precedence over ERGON_LIBRARY_PATH.
TEST(ComponentLibrary, ExplicitDirsIgnoreTheEnvironment) {
  TempDir dir;
  writeText(dir.file("envlib/x.bgm"), componentText("env"));
  EnvGuard env("ERGON_LIBRARY_PATH", dir.file("envlib"));
  Component top;
  ComponentLibrary library({dir.file("explicit")});
  expectInputError([&] { library.resolve("library:x.bgm", top, dir.file("top.bgm")); },
                   {"not found in the library", dir.file("explicit")});
}

// Without explicit directories, ERGON_LIBRARY_PATH (colon-separated, in order) is used.
TEST(ComponentLibrary, LibraryReferenceThroughErgonLibraryPath) {
  TempDir dir;
  writeText(dir.file("envB/mech/cell.bgm"), componentText("from-envB"));
  writeText(dir.file("envC/mech/cell.bgm"), componentText("from-envC"));
  EnvGuard env("ERGON_LIBRARY_PATH",
               dir.file("envA") + "::" + dir.file("envB") + ":" + dir.file("envC") + ":");
  Component top;
  ComponentLibrary library;
  auto dirs = library.libraryDirsFor(dir.file("m/top.bgm"));
  ASSERT_GE(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], dir.file("envA"));  // empty entries are skipped
  EXPECT_EQ(dirs[1], dir.file("envB"));
  EXPECT_EQ(dirs[2], dir.file("envC"));
  auto r = library.resolve("library:mech/cell.bgm", top, dir.file("m/top.bgm"));
  EXPECT_EQ(r.component->name, "from-envB");
  EXPECT_EQ(fs::path(r.file), fs::weakly_canonical(dir.file("envB/mech/cell.bgm")));
}

// The environment guard the tests use restores ERGON_LIBRARY_PATH as it found it.
TEST(ComponentLibrary, EnvironmentGuardRestoresTheVariable) {
  const char* before = std::getenv("ERGON_LIBRARY_PATH");
  std::optional<std::string> saved = before ? std::optional<std::string>(before) : std::nullopt;
  {
    EnvGuard env("ERGON_LIBRARY_PATH", std::string("/x:/y"));
    EXPECT_STREQ(std::getenv("ERGON_LIBRARY_PATH"), "/x:/y");
  }
  const char* after = std::getenv("ERGON_LIBRARY_PATH");
  EXPECT_EQ(after ? std::optional<std::string>(after) : std::nullopt, saved);
}

// Without explicit dirs or environment, "library" and "models/library" directories above
// the referring file are found, nearest first.
TEST(ComponentLibrary, LibraryDirectoriesAboveTheReferringFileAreFound) {
  TempDir dir;
  EnvGuard env("ERGON_LIBRARY_PATH", std::nullopt);
  writeText(dir.file("proj/models/library/mech/cell.bgm"), componentText("near"));
  writeText(dir.file("library/mech/cell.bgm"), componentText("far"));
  writeText(dir.file("library/mech/faronly.bgm"), componentText("far-only"));
  fs::create_directories(dir.file("proj/models/examples"));
  const std::string referring = dir.file("proj/models/examples/top.bgm");
  Component top;
  ComponentLibrary library;
  auto dirs = library.libraryDirsFor(referring);
  auto pos = [&](const std::string& d) {
    return std::find(dirs.begin(), dirs.end(), d) - dirs.begin();
  };
  ASSERT_LT(pos(dir.file("proj/models/library")), static_cast<long>(dirs.size()));
  ASSERT_LT(pos(dir.file("library")), static_cast<long>(dirs.size()));
  EXPECT_LT(pos(dir.file("proj/models/library")), pos(dir.file("library")));
  EXPECT_EQ(library.resolve("library:mech/cell.bgm", top, referring).component->name, "near");
  EXPECT_EQ(library.resolve("library:mech/faronly.bgm", top, referring).component->name,
            "far-only");
}

// The project's own example resolves its library component by the default search.
TEST(ComponentLibrary, ProjectExampleFindsTheProjectLibrary) {
  EnvGuard env("ERGON_LIBRARY_PATH", std::nullopt);
  const std::string referring = std::string(ERGON_MODELS_DIR) + "/examples/hierarchical-chain.bgm";
  Component top = loadComponentFile(referring);
  ComponentLibrary library;
  auto r = library.resolve("library:mechanics1d/mass-spring-cell.bgm", top, referring);
  EXPECT_EQ(r.component->name, "mass-spring-cell");
  EXPECT_EQ(fs::path(r.file), fs::weakly_canonical(std::string(ERGON_MODELS_DIR) +
                                                   "/library/mechanics1d/mass-spring-cell.bgm"));
}

// ---------------------------------------------------------------------------------------
// Caching
// ---------------------------------------------------------------------------------------

// The same file resolved twice (even spelled differently) is loaded once.
TEST(ComponentLibrary, SameFileGivesTheSameSharedPointer) {
  TempDir dir;
  writeText(dir.file("lib/mech/cell.bgm"), componentText("cell"));
  Component top;
  ComponentLibrary library({dir.file("lib")});
  const std::string referring = dir.file("top.bgm");
  auto a = library.resolve("library:mech/cell.bgm", top, referring);
  auto b = library.resolve("library:mech/cell.bgm", top, referring);
  EXPECT_EQ(a.component.get(), b.component.get());
  EXPECT_EQ(a.component, b.component);
  EXPECT_EQ(a.file, b.file);
  // A relative spelling of the same file shares the cached document too.
  auto c = library.resolve("lib/mech/../mech/cell.bgm", top, referring);
  EXPECT_EQ(c.component.get(), a.component.get());
  EXPECT_EQ(c.file, a.file);
}

// The cache holds the first load: a file changed on disk is not reread by the same library,
// while a new library reads the new content.
TEST(ComponentLibrary, CacheKeepsTheFirstLoadPerLibrary) {
  TempDir dir;
  writeText(dir.file("cell.bgm"), componentText("v1"));
  Component top;
  ComponentLibrary library;
  auto first = library.resolve("cell.bgm", top, dir.file("top.bgm"));
  writeText(dir.file("cell.bgm"), componentText("v2"));
  EXPECT_EQ(library.resolve("cell.bgm", top, dir.file("top.bgm")).component->name, "v1");
  ComponentLibrary fresh;
  auto second = fresh.resolve("cell.bgm", top, dir.file("top.bgm"));
  EXPECT_EQ(second.component->name, "v2");
  EXPECT_NE(second.component.get(), first.component.get());
}

// Different files give different documents.
TEST(ComponentLibrary, DifferentFilesGiveDifferentDocuments) {
  TempDir dir;
  writeText(dir.file("a.bgm"), componentText("a"));
  writeText(dir.file("b.bgm"), componentText("b"));
  Component top;
  ComponentLibrary library;
  auto a = library.resolve("a.bgm", top, dir.file("top.bgm"));
  auto b = library.resolve("b.bgm", top, dir.file("top.bgm"));
  EXPECT_NE(a.component.get(), b.component.get());
  EXPECT_EQ(a.component->name, "a");
  EXPECT_EQ(b.component->name, "b");
}

}  // namespace
}  // namespace ergon::model
