# QtTest suites of the editor's run part (apps/ergon-editor/src/run), offscreen.
# The controller test plots its runs too, and uses the shared checks of tests/support
# (header-only, over GoogleTest's headers).
ergon_add_qt_test(editor_run_controller_test SOURCES run_controller_test.cpp
  DEPS Ergon::editor_run Ergon::editor_plot GTest::gtest)
ergon_add_qt_test(editor_run_dialog_test SOURCES run_dialog_test.cpp DEPS Ergon::editor_run)
# The run dialog's power view: its choices as ergon-visual's arguments (offscreen), and one
# coupled run with the power view on a robot whose ipc block sends the drives' efforts and
# rates (an X server for ergon-visual: xvfb-run -a when no display is set).
ergon_add_qt_test(editor_run_power_view_test SOURCES run_power_view_test.cpp
  DEPS Ergon::editor_run)
if(TARGET ergon-visual)
  add_dependencies(editor_run_power_view_test ergon-visual)
  find_program(ERGON_XVFB_RUN xvfb-run)
  if("$ENV{DISPLAY}" STREQUAL "" AND ERGON_XVFB_RUN)
    # Under xvfb-run: the same executable, an X server for the 3D view.
    add_test(NAME editor_run_power_view_xvfb_test
      COMMAND ${ERGON_XVFB_RUN} -a $<TARGET_FILE:editor_run_power_view_test>
        coupledRunWithThePowerView)
    set_tests_properties(editor_run_power_view_xvfb_test PROPERTIES TIMEOUT 300
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ERGON_LIBRARY_PATH=${PROJECT_SOURCE_DIR}/models/library")
  endif()
endif()
