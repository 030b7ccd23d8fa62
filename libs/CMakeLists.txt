# Core libraries (no Qt, no VTK), in dependency order.
foreach(lib base expr model edit geometry scene ipc solver dae sim sweep urdf)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()
