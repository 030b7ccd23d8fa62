ergon_add_library(model
  SOURCES
    src/element_kind.cpp
    src/document.cpp
    src/bgm_file.cpp
    src/json_tree_builder.cpp
    src/component_library.cpp
  DEPS Ergon::base nlohmann_json::nlohmann_json)
