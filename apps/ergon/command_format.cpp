// ergon format: rewrite a model file in canonical form.

#include <iostream>

#include "command_line.h"
#include "ergon/base/file_io.h"
#include "ergon/model/bgm_file.h"

namespace ergon::cli {

int formatCommand(const CommandLine& cl) {
  // Parse (reporting any error), then compare with the canonical text.
  std::string text = readFile(cl.model);
  std::string canonical = model::serializeComponent(model::parseComponent(text, cl.model));
  if (canonical == text) return 0;
  if (cl.checkOnly) {
    std::cerr << "ergon: " << cl.model << ": not in canonical form (ergon format rewrites it)\n";
    return 1;
  }
  writeFileAtomically(cl.model, canonical);
  return 0;
}

}  // namespace ergon::cli
