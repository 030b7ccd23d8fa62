// ergon equations: the generated equations, readably (the listing lives in libs/dae).

#include <iostream>

#include "command_line.h"
#include "ergon/dae/equation_listing.h"

namespace ergon::cli {

int equationsCommand(const CommandLine& cl) {
  dae::BuiltModel model = buildFromCommandLine(cl);
  std::cout << dae::equationListing(model, cl.model);
  return 0;
}

}  // namespace ergon::cli
