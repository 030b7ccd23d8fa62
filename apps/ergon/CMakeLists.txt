add_executable(ergon
  main.cpp
  command_line.cpp
  command_run.cpp
  command_equations.cpp
  command_check.cpp
  command_format.cpp
  command_parts.cpp
  ${PROJECT_SOURCE_DIR}/libs/geometry/cli/command_massprops.cpp)
target_include_directories(ergon PRIVATE ${PROJECT_SOURCE_DIR}/libs/geometry/cli)
target_link_libraries(ergon PRIVATE Ergon::sim Ergon::geometry Ergon::warnings)
