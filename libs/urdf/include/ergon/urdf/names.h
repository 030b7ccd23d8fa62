#pragma once
// URDF names as the generated files need them.

#include <string>

namespace ergon::urdf {

/// `name` made an identifier ([A-Za-z_][A-Za-z0-9_]*: other characters become '_', a leading
/// digit gets a '_' before it): element ids, output names, the joints of the ipc block and of
/// the visual script.
std::string identifierOf(const std::string& name);

/// `name` made a file or script name: letters, digits, '_', '-' and '.' (others become '_');
/// never empty, "." or "..".
std::string fileNameOf(const std::string& name);

}  // namespace ergon::urdf
