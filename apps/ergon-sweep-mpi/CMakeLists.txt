# ergon-sweep-mpi: ergon sweep spread over MPI ranks (Open MPI, Debian's libopenmpi-dev). MPI
# is linked here only; without it the program is not built.
find_package(MPI COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  message(STATUS "MPI not found: ergon-sweep-mpi is not built")
  return()
endif()
add_executable(ergon-sweep-mpi main.cpp)
target_link_libraries(ergon-sweep-mpi PRIVATE ergon_cli MPI::MPI_CXX Ergon::warnings)

# --hdf5 loads the HDF5 module (libs/sweep/src/hdf5_module.h).
add_dependencies(ergon-sweep-mpi ergon-sweep-hdf5)
