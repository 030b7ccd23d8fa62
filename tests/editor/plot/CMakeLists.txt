# QtTest suites of the editor's plot part (apps/ergon-editor/src/plot), offscreen.
ergon_add_qt_test(editor_plot_widget_test SOURCES plot_widget_test.cpp DEPS Ergon::editor_plot)
ergon_add_qt_test(editor_figure_export_test SOURCES figure_export_test.cpp DEPS Ergon::editor_plot)
