// libFuzzer entry point for the .bgm loader: parse arbitrary bytes; when they parse, the
// canonical text must parse again and serialize to the same bytes, and the document must
// either build (flatten, reduce, analyse, compile) or be refused with an ergon::InputError.
// Any other exception, a crash or a round-trip mismatch aborts.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ergon/base/error.h"
#include "ergon/dae/model_build.h"
#include "ergon/model/bgm_file.h"

#ifndef ERGON_FUZZ_LIBRARY_DIR
#define ERGON_FUZZ_LIBRARY_DIR ""
#endif

namespace {

using namespace ergon;

// The file name the inputs pretend to come from (locates relative references).
const char kFakePath[] = "/tmp/fuzz.bgm";

// Aborts with a message: libFuzzer (or fuzz_replay) records the input.
[[noreturn]] void fail(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_bgm_loader: %s\n%s\n", what.c_str(), detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);

  // Parse: refusing the input with InputError is fine.
  model::Component document;
  try {
    document = model::parseComponent(text, kFakePath);
  } catch (const InputError&) {
    return 0;
  }

  // Round trip: the canonical text parses and reproduces itself byte for byte.
  const std::string once = model::serializeComponent(document);
  model::Component again;
  try {
    again = model::parseComponent(once, kFakePath);
  } catch (const InputError& e) {
    fail(std::string("the serialized document does not parse: ") + e.what(), once);
  }
  const std::string twice = model::serializeComponent(again);
  if (once != twice) fail("serialize(parse(serialize(x))) differs from serialize(x)", once + "\n----\n" + twice);

  // Build: a modelling error must be an InputError; anything else propagates and aborts.
  dae::BuildOptions options;
  if (ERGON_FUZZ_LIBRARY_DIR[0] != '\0') options.libraryDirs = {ERGON_FUZZ_LIBRARY_DIR};
  try {
    (void)dae::buildModel(document, kFakePath, options);
  } catch (const InputError&) {
    // Refused model: fine.
  }
  return 0;
}
