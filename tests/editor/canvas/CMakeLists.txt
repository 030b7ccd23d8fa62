# QtTest suites of the bond-graph canvas (offscreen Qt), driven through the tools with
# simulated mouse events; and the canvas benchmark (an executable, not a ctest entry).

ergon_add_qt_test(canvas_tools_test SOURCES canvas_tools_test.cpp DEPS Ergon::editor_canvas)
ergon_add_qt_test(canvas_edit_test SOURCES canvas_edit_test.cpp DEPS Ergon::editor_canvas)
ergon_add_qt_test(canvas_causality_test SOURCES canvas_causality_test.cpp DEPS Ergon::editor_canvas)
ergon_add_qt_test(canvas_export_test SOURCES canvas_export_test.cpp DEPS Ergon::editor_canvas)
ergon_add_qt_test(canvas_bend_points_test SOURCES canvas_bend_points_test.cpp DEPS Ergon::editor_canvas)
ergon_add_qt_test(canvas_ipc_block_test SOURCES canvas_ipc_block_test.cpp DEPS Ergon::editor_canvas)
ergon_add_qt_test(canvas_marks_test SOURCES canvas_marks_test.cpp DEPS Ergon::editor_canvas)
ergon_add_qt_test(canvas_connections_test SOURCES canvas_connections_test.cpp DEPS Ergon::editor_canvas)
ergon_add_qt_test(canvas_routing_test SOURCES canvas_routing_test.cpp DEPS Ergon::editor_canvas)
# Level-of-detail labels: left out below kMinLabelPixels on screen, back when zoomed in.
ergon_add_qt_test(canvas_level_of_detail_test SOURCES canvas_level_of_detail_test.cpp
  DEPS Ergon::editor_canvas)

add_executable(canvas_benchmark canvas_benchmark.cpp)
target_link_libraries(canvas_benchmark PRIVATE Ergon::editor_canvas Qt5::Test Ergon::warnings)
target_include_directories(canvas_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(canvas_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
