# Tests of ergon-visual, run as a program: off-screen snapshots read back as PNG, a coupled run
# against ipc::SimulationEndpoint along the paper's trajectory, faults, input errors. Built only
# with VTK (like the program). Rendering needs an X display on Debian's VTK (no EGL/OSMesa):
# without $DISPLAY at configure time the test runs under xvfb-run; the snapshot cases skip
# themselves when no display is there at run time.
find_package(MPI QUIET)
# The program's modules: the frame benchmark renders RobotView itself.
find_package(VTK 9.1 QUIET COMPONENTS
  CommonCore CommonDataModel CommonTransforms FiltersCore FiltersSources
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  IOGeometry IOImage InteractionStyle InteractionWidgets)
find_package(X11 QUIET)
if(NOT VTK_FOUND OR NOT TARGET ergon-visual OR NOT X11_FOUND)
  message(STATUS "VTK or X11 not found: tests/visual are not built")
  return()
endif()

add_executable(visual_tests
  command_line_test.cpp
  robot_view_test.cpp
  coupling_test.cpp
  replay_test.cpp
  coupled_run_test.cpp
  visualizer_lifetime_test.cpp
  protocol_conformance_test.cpp
  paced_run_test.cpp
  window_keys_test.cpp
  mesh_warning_test.cpp
  pose_text_test.cpp
  urdf_mesh_view_test.cpp
  generated_script_run_test.cpp
  ball_joint_run_test.cpp
  imported_visual_tip_test.cpp
  tree_view_test.cpp
  tree_coupling_test.cpp
  power_meter_test.cpp
  power_run_test.cpp
  replay_slider_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual/command_line.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual/pose_text.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual/power_meter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual/results_file.cpp)
target_include_directories(visual_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual
  ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(visual_tests PRIVATE Ergon::scene Ergon::ipc Ergon::sim Ergon::sweep Ergon::urdf
  Ergon::geometry VTK::CommonCore VTK::CommonDataModel VTK::IOImage
  X11::X11 GTest::gtest GTest::gtest_main Ergon::warnings)
target_compile_definitions(visual_tests PRIVATE
  ERGON_VISUAL_EXE="$<TARGET_FILE:ergon-visual>"
  ERGON_VISUAL_REPO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../.."
  ERGON_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
set_target_properties(visual_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(visual_tests ergon-visual ergon)

# RobotView, the parts' meshes read on a worker and the coarse meshes of a window's first frame,
# key m's millimetre parts at scale 0.001, in process: no display needed (no view is rendered).
ergon_add_test(visual_view_tests
  SOURCES
    coarse_mesh_test.cpp
    part_meshes_test.cpp
    robot_view_detail_test.cpp
    millimetre_rescale_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual/robot_view.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual/part_meshes.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual/coarse_mesh.cpp
  DEPS Ergon::scene Ergon::geometry ${VTK_LIBRARIES} Threads::Threads
  LABELS visual)
target_include_directories(visual_view_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual)
target_compile_definitions(visual_view_tests PRIVATE ERGON_VISUAL_REPO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
vtk_module_autoinit(TARGETS visual_view_tests MODULES ${VTK_LIBRARIES})

# One ctest entry (one X server for all cases), under xvfb-run when no display is set.
find_program(ERGON_XVFB_RUN xvfb-run)
set(launcher "")
if("$ENV{DISPLAY}" STREQUAL "")
  if(ERGON_XVFB_RUN)
    set(launcher ${ERGON_XVFB_RUN} -a -s "-screen 0 1280x1024x24")
  else()
    message(STATUS "Neither DISPLAY nor xvfb-run: the ergon-visual snapshot tests will skip")
  endif()
endif()
add_test(NAME visual_tests COMMAND ${launcher} $<TARGET_FILE:visual_tests>)
set_tests_properties(visual_tests PROPERTIES TIMEOUT 180 LABELS "visual")

# Benchmark (by hand, under xvfb-run): frame times of the robot scene and of a 1M-triangle part.
add_executable(frame_benchmark frame_benchmark.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual/robot_view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual/window_start.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual/part_meshes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual/coarse_mesh.cpp)
target_include_directories(frame_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../apps/ergon-visual)
target_link_libraries(frame_benchmark PRIVATE Ergon::scene Ergon::geometry ${VTK_LIBRARIES} Threads::Threads
  Ergon::warnings)
target_compile_definitions(frame_benchmark PRIVATE ERGON_VISUAL_REPO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
vtk_module_autoinit(TARGETS frame_benchmark MODULES ${VTK_LIBRARIES})

# Benchmark (by hand, under xvfb-run): the robot run coupled to ergon-visual against the uncoupled one.
add_executable(coupled_run_benchmark coupled_run_benchmark.cpp)
target_link_libraries(coupled_run_benchmark PRIVATE Ergon::sim Ergon::warnings)
target_compile_definitions(coupled_run_benchmark PRIVATE ERGON_VISUAL_EXE="$<TARGET_FILE:ergon-visual>"
  ERGON_EXE="$<TARGET_FILE:ergon>"
  ERGON_VISUAL_REPO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_dependencies(coupled_run_benchmark ergon-visual ergon)
