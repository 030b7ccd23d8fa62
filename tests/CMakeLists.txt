include(GoogleTest)
# Tests mirror the source tree: tests/<lib>/ for libs/<lib>/, tests/apps/ for the programs.
foreach(dir base expr model dae solver apps examples fuzz bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
