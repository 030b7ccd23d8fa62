# ergon-visual: the 3D viewer of visual scripts (docs/visual-script.md), coupled to a
# simulation over the ergon-ipc pipes (docs/protocol.md). Needs VTK 9.1 (no Qt); without it
# the program is simply not built.
find_package(MPI QUIET)  # Debian's VTK 9.1 CMake package needs MPI found first
find_package(VTK 9.1 QUIET COMPONENTS
  CommonCore CommonDataModel CommonTransforms FiltersCore FiltersSources
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  IOGeometry IOImage InteractionStyle InteractionWidgets)
if(NOT VTK_FOUND)
  message(STATUS "VTK not found: ergon-visual is not built")
  return()
endif()

add_executable(ergon-visual
  main.cpp
  command_line.cpp
  robot_view.cpp
  coupling.cpp
  offscreen_session.cpp
  interactive_session.cpp
  results_file.cpp
  replay_session.cpp)
target_link_libraries(ergon-visual PRIVATE Ergon::scene Ergon::ipc ${VTK_LIBRARIES} Ergon::warnings)
vtk_module_autoinit(TARGETS ergon-visual MODULES ${VTK_LIBRARIES})
