# QtTest suites of the editor's main window (offscreen): editing a model through the window
# and saving it, runs and plots, files that fail to load, autosave and recovery, dialogs.

ergon_add_qt_test(editor_window_editing_test SOURCES window_editing_test.cpp window_test_support.h
  DEPS Ergon::editor_window)
ergon_add_qt_test(editor_window_files_test SOURCES window_files_test.cpp window_test_support.h
  DEPS Ergon::editor_window)
ergon_add_qt_test(editor_window_dialogs_test SOURCES window_dialogs_test.cpp
  DEPS Ergon::editor_window)
ergon_add_qt_test(editor_window_replay_test SOURCES window_replay_test.cpp window_test_support.h
  DEPS Ergon::editor_window)
ergon_add_qt_test(editor_window_component_plot_test SOURCES window_component_plot_test.cpp
  window_test_support.h DEPS Ergon::editor_window)
# Outputs and variables: the context menu, the variables and outputs docks, `ergon run` on
# the saved file (tests/support/ergon_process.h).
ergon_add_qt_test(editor_window_outputs_test SOURCES window_outputs_test.cpp
  window_test_support.h DEPS Ergon::editor_window)
# Inline validation in the properties dock: invalid text is never an undo step.
ergon_add_qt_test(editor_window_validation_test SOURCES window_validation_test.cpp
  window_test_support.h DEPS Ergon::editor_window)
# The Outputs dock's cells checked as they are typed (red, a caret below the table); refused
# text is never an undo step.
ergon_add_qt_test(editor_window_outputs_validation_test SOURCES window_outputs_validation_test.cpp
  window_test_support.h DEPS Ergon::editor_window)
# The canvas's context menu on a bond and on a port: Plot effort / Plot flow / Make output of
# the variables the built model gives them (dae::buildModel as the oracle).
ergon_add_qt_test(editor_window_context_menu_test SOURCES window_context_menu_test.cpp
  window_test_support.h DEPS Ergon::editor_window)
# Only errors and warnings mark the elements they name: the notes of a good robot run do not.
ergon_add_qt_test(editor_window_problem_marks_test SOURCES window_problem_marks_test.cpp
  window_test_support.h DEPS Ergon::editor_window)
# Runs per document: their own counter, plots fed as rows come, cancelled and freed on close.
ergon_add_qt_test(editor_window_runs_test SOURCES window_runs_test.cpp window_test_support.h
  DEPS Ergon::editor_window)
# Closing a tab mid-run frees its memory: a long chain with every variable recorded, the
# resident set and the process's threads before, during and after (tests/bench/chain_model.h).
ergon_add_qt_test(editor_window_close_run_memory_test SOURCES window_close_run_memory_test.cpp
  window_test_support.h DEPS Ergon::editor_window ergon_bench_models)
target_include_directories(editor_window_close_run_memory_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/bench)
# How diagrams are shown: fitted when large, Ctrl+A.
ergon_add_qt_test(editor_window_view_test SOURCES window_view_test.cpp window_test_support.h
  DEPS Ergon::editor_window)
# The canvas through the window: problems marked on elements, find element, align.
ergon_add_qt_test(editor_window_canvas_test SOURCES window_canvas_test.cpp window_test_support.h
  DEPS Ergon::editor_window)
# The sweep view over a sweep ergon sweep writes: table, coloured overlay, metrics, replay.
ergon_add_qt_test(editor_window_sweep_test SOURCES window_sweep_test.cpp window_test_support.h
  DEPS Ergon::editor_window)
add_dependencies(editor_window_sweep_test ergon)
# File > Import URDF…: a URDF written by the test opened as a model, a bad one named by line.
ergon_add_qt_test(editor_window_urdf_import_test SOURCES window_urdf_import_test.cpp
  window_test_support.h DEPS Ergon::editor_window)
# The RRP robot built through the widgets and dialogs from the mechanics3d library and run:
# its tip against Eq. 2, its efforts against the Newton-Euler model of tests/robot (rnea.cpp),
# the saved file against the shipped models/robot-rrp/robot.bgm.
ergon_add_qt_test(editor_window_build_robot_test SOURCES window_build_robot_test.cpp
  window_test_support.h ${PROJECT_SOURCE_DIR}/tests/robot/rnea.cpp
  DEPS Ergon::editor_window Eigen3::Eigen)
# Copy, cut and paste through the Edit menu, shortcuts and context menu, between documents;
# View > Orthogonal lines per document.
ergon_add_qt_test(editor_window_clipboard_test SOURCES window_clipboard_test.cpp
  window_test_support.h DEPS Ergon::editor_window)
# The variables dock's watched values (last sample, time cursor, new runs) and the variables
# of a definition's tab.
ergon_add_qt_test(editor_window_watch_test SOURCES window_watch_test.cpp window_test_support.h
  DEPS Ergon::editor_window)
# The read-only inside of an instance follows the instance's overrides and closes with it.
ergon_add_qt_test(editor_window_inside_test SOURCES window_inside_test.cpp window_test_support.h
  DEPS Ergon::editor_window)
# The 3D view with windows: a viewer quit mid-run or after its run is reaped at once and the
# run goes on. Qt's xcb platform on an X server (xvfb-run when no display is set), keys sent
# to ergon-visual's window as X delivers them (tests/visual/x_keys.h).
find_package(X11 QUIET)
if(TARGET ergon-visual AND X11_FOUND)
  add_executable(editor_window_viewer_test window_viewer_test.cpp window_test_support.h)
  set_target_properties(editor_window_viewer_test PROPERTIES AUTOMOC ON
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  target_link_libraries(editor_window_viewer_test PRIVATE Ergon::editor_window Qt5::Test X11::X11
    Ergon::warnings)
  target_include_directories(editor_window_viewer_test PRIVATE
    ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/visual)
  target_compile_definitions(editor_window_viewer_test PRIVATE
    ERGON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models" ERGON_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  add_dependencies(editor_window_viewer_test ergon-visual)
  find_program(ERGON_XVFB_RUN xvfb-run)
  set(launcher "")
  if("$ENV{DISPLAY}" STREQUAL "" AND ERGON_XVFB_RUN)
    set(launcher ${ERGON_XVFB_RUN} -a -s "-screen 0 1600x1000x24")
  endif()
  add_test(NAME editor_window_viewer_test
    COMMAND ${launcher} $<TARGET_FILE:editor_window_viewer_test>)
  set_tests_properties(editor_window_viewer_test PROPERTIES TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;ERGON_LIBRARY_PATH=${PROJECT_SOURCE_DIR}/models/library")
endif()
# The variables dock's element, role and unit columns against the example file.
ergon_add_qt_test(editor_window_variables_columns_test SOURCES window_variables_columns_test.cpp
  window_test_support.h DEPS Ergon::editor_window)
# Issue 14's loop in one test: model, choose what to see, run, look, change, run again, save,
# reopen, run (the curves against the mass-spring-damper's closed form).
ergon_add_qt_test(editor_window_new_user_loop_test SOURCES window_new_user_loop_test.cpp
  window_test_support.h DEPS Ergon::editor_window)
