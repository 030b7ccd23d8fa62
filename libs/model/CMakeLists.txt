# The .bgm reader parses with simdjson (Debian 12: libsimdjson-dev, CMake package config).
# Global, so that whatever links the static ergon_model (in other directories) links it too.
find_package(simdjson 3 REQUIRED CONFIG)
set_target_properties(simdjson::simdjson PROPERTIES IMPORTED_GLOBAL TRUE)

ergon_add_library(model
  SOURCES
    src/element_kind.cpp
    src/document.cpp
    src/bundle.cpp
    src/bundle_connection.cpp
    src/bgm_file.cpp
    src/json_document.cpp
    src/json_syntax_checker.cpp
    src/json_value.cpp
    src/component_library.cpp
  DEPS Ergon::base nlohmann_json::nlohmann_json
  # Private: no public header of the library includes simdjson.
  PRIVATE_DEPS simdjson::simdjson)
