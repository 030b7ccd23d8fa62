add_executable(ergon
  main.cpp
  command_line.cpp
  command_run.cpp
  command_equations.cpp
  command_check.cpp
  command_format.cpp)
target_link_libraries(ergon PRIVATE Ergon::sim Ergon::warnings)
