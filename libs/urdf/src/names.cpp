#include "ergon/urdf/names.h"

#include <cctype>

namespace ergon::urdf {

std::string identifierOf(const std::string& name) {
  std::string id;
  for (char c : name)
    id += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) id = "_" + id;
  return id;
}

std::string fileNameOf(const std::string& name) {
  std::string out;
  for (char c : name)
    out +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.') ? c : '_';
  if (out.empty() || out.find_first_not_of('.') == std::string::npos) out = "robot";
  return out;
}

}  // namespace ergon::urdf
