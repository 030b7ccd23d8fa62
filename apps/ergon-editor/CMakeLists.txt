# ergon-editor: the Qt5 bond-graph editor. Its code lives in Qt libraries of its own, one per
# part of src/ (canvas, plot, run, window), so that QtTest drives each without the program.
find_package(Qt5 5.15 QUIET COMPONENTS Widgets Svg PrintSupport Test)
find_package(QCustomPlot QUIET)
if(NOT Qt5_FOUND OR NOT QCustomPlot_FOUND)
  message(STATUS "Qt5 or QCustomPlot not found: ergon-editor is not built")
  return()
endif()

# ergon_editor_part(PART DEPS ...): static library ergon_editor_PART (alias
# Ergon::editor_PART) from src/PART/*.cpp; skipped while the part has no sources.
function(ergon_editor_part part)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/src/${part}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/${part}/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/src/${part}/*.qrc)
  set(compiled ${sources})
  list(FILTER compiled INCLUDE REGEX "\\.cpp$")
  if(NOT compiled)
    return()
  endif()
  add_library(ergon_editor_${part} STATIC ${sources})
  add_library(Ergon::editor_${part} ALIAS ergon_editor_${part})
  set_target_properties(ergon_editor_${part} PROPERTIES AUTOMOC ON AUTORCC ON)
  target_include_directories(ergon_editor_${part} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(ergon_editor_${part} PUBLIC ${ARG_DEPS} PRIVATE Ergon::warnings)
  # Q_SIGNALS, Q_SLOTS and Q_EMIT instead of Qt's keyword macros: `signals` would rewrite the
  # document's Component::signals (and edit::Selection::signals).
  target_compile_definitions(ergon_editor_${part} PUBLIC QT_NO_KEYWORDS)
  target_compile_definitions(ergon_editor_${part} PRIVATE
    ERGON_SOURCE_MODELS_DIR="${ERGON_SOURCE_MODELS_DIR}"
    ERGON_BUILD_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
endfunction()

ergon_editor_part(canvas DEPS Ergon::edit Ergon::dae Qt5::Widgets Qt5::Svg)
ergon_editor_part(plot DEPS Ergon::sim Ergon::model Qt5::Widgets Qt5::Svg QCustomPlot::QCustomPlot)
ergon_editor_part(run DEPS Ergon::sim Ergon::dae Qt5::Widgets)
if(TARGET ergon_editor_canvas AND TARGET ergon_editor_plot AND TARGET ergon_editor_run)
  ergon_editor_part(window DEPS Ergon::editor_canvas Ergon::editor_plot Ergon::editor_run Ergon::sweep
    Ergon::urdf Qt5::Widgets)
endif()

if(TARGET ergon_editor_window AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_executable(ergon-editor main.cpp)
  target_link_libraries(ergon-editor PRIVATE Ergon::editor_window Ergon::warnings)
  # Opening a sweep.h5 loads the HDF5 module (libs/sweep/src/hdf5_module.h).
  add_dependencies(ergon-editor ergon-sweep-hdf5)
endif()
