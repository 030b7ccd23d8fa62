# QtTest suites of the editor's run part (apps/ergon-editor/src/run), offscreen.
# The controller test plots its runs too, and uses the shared checks of tests/support
# (header-only, over GoogleTest's headers).
ergon_add_qt_test(editor_run_controller_test SOURCES run_controller_test.cpp
  DEPS Ergon::editor_run Ergon::editor_plot GTest::gtest)
ergon_add_qt_test(editor_run_dialog_test SOURCES run_dialog_test.cpp DEPS Ergon::editor_run)
