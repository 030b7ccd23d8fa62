ergon_add_library(edit
  SOURCES
    src/session.cpp
    src/commands.cpp
    src/document_checks.cpp
    src/expression_names.cpp
    src/local_definitions.cpp
    src/element_commands.cpp
    src/rename_element.cpp
    src/remove_items.cpp
    src/link_commands.cpp
    src/connection_commands.cpp
    src/component_data_commands.cpp
    src/output_commands.cpp
    src/clipboard.cpp
    src/paste_command.cpp
    src/make_component.cpp
  DEPS Ergon::model)
