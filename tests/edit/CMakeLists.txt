# Tests of libs/edit: the session and every command, headless.
ergon_add_test(edit_tests
  SOURCES
    session_test.cpp
    element_commands_test.cpp
    rename_element_test.cpp
    link_commands_test.cpp
    connection_commands_test.cpp
    remove_items_test.cpp
    component_data_commands_test.cpp
    output_commands_test.cpp
    clipboard_test.cpp
    expression_names_test.cpp
    random_edits_test.cpp
  DEPS Ergon::edit)

# Edited documents that must still build and run the same: making components, building a
# model from nothing. Needs libs/dae and libs/sim.
ergon_add_test(edit_model_tests
  SOURCES
    make_component_test.cpp
    build_from_scratch_test.cpp
  DEPS Ergon::edit Ergon::dae Ergon::sim)
