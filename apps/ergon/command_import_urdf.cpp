// ergon import-urdf: a URDF robot to a bond-graph model and a visual script (docs/urdf.md).

#include <iostream>
#include <string>

#include "command_line.h"
#include "ergon/urdf/urdf_import.h"

namespace ergon::cli {

int importUrdfCommand(const CommandLine& cl) {
  // The command line's options as the importer takes them.
  urdf::ReadOptions read;
  read.packages.insert(cl.packages.begin(), cl.packages.end());
  urdf::ImportSettings settings;
  settings.tipLink = cl.tip;
  settings.drive = cl.drive == "effort" ? urdf::Drive::Effort : urdf::Drive::Velocity;
  settings.motions.insert(cl.motions.begin(), cl.motions.end());
  if (cl.gravity) settings.gravity = {(*cl.gravity)[0], (*cl.gravity)[1], (*cl.gravity)[2]};

  // Everything is made and checked before the first file is written.
  const urdf::ImportOutput output = urdf::importUrdf(cl.model, read, settings);
  for (const auto& w : output.warnings)
    std::cerr << "ergon: warning: " << w << "\n";
  for (const auto& note : urdf::writeImport(output, cl.out))
    std::cerr << "ergon: note: " << note << "\n";
  if (!cl.quiet)
    std::cerr << "ergon: wrote " << cl.out << "/" << output.modelFile << " and "
              << output.files.size() - 1 << " more file(s)\n";
  return 0;
}

}  // namespace ergon::cli
