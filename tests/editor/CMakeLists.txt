# QtTest suites of the editor (offscreen Qt), one folder per part of apps/ergon-editor/src;
# a part's tests are built when its library is.
# Qt's imported targets are visible from the directory that finds them downwards.
find_package(Qt5 5.15 QUIET COMPONENTS Core Widgets Svg Test)
foreach(part canvas plot run window)
  if(TARGET ergon_editor_${part} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
