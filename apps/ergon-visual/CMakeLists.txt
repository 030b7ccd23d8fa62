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

# What the program and its rendering module share (no VTK).
# The parts' meshes are read (part_meshes.h) by the program, on a worker while the module loads.
add_library(ergon_visual_common OBJECT command_line.cpp coupling.cpp pose_text.cpp
  power_meter.cpp results_file.cpp part_meshes.cpp coarse_mesh.cpp)
target_link_libraries(ergon_visual_common PUBLIC Ergon::scene Ergon::ipc Threads::Threads
  PRIVATE Ergon::warnings)
set_target_properties(ergon_visual_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The libraries linked into the module must be position independent too.
set_property(TARGET ergon_base ergon_geometry ergon_scene ergon_ipc PROPERTY POSITION_INDEPENDENT_CODE ON)

# The rendering half (render_module.h): everything that needs VTK, loaded on first use.
add_library(ergon-visual-render MODULE
  render_module_entry.cpp
  robot_view.cpp
  window_start.cpp
  key_style.cpp
  interactive_session.cpp
  replay_session.cpp)
target_link_libraries(ergon-visual-render PRIVATE ergon_visual_common ${VTK_LIBRARIES} Ergon::warnings)
target_link_options(ergon-visual-render PRIVATE -Wl,--no-undefined)
set_target_properties(ergon-visual-render PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
vtk_module_autoinit(TARGETS ergon-visual-render MODULES ${VTK_LIBRARIES})

# The program: script, meshes, the pipes and the kinematics; no VTK.
add_executable(ergon-visual
  main.cpp
  offscreen_session.cpp
  render_module_loader.cpp)
target_link_libraries(ergon-visual PRIVATE ergon_visual_common ${CMAKE_DL_LIBS} Ergon::warnings)
add_dependencies(ergon-visual ergon-visual-render)
