cmake_minimum_required(VERSION 3.25)
project(Ergon VERSION 0.1.0 LANGUAGES C CXX)

# Options, all prefixed ERGON_.
option(ERGON_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# ERGON_SANITIZE: OFF, ON or address (AddressSanitizer and UndefinedBehaviorSanitizer), thread
# (ThreadSanitizer).
set(ERGON_SANITIZE OFF CACHE STRING "Sanitizers: OFF, ON/address (ASan + UBSan) or thread (TSan)")
set_property(CACHE ERGON_SANITIZE PROPERTY STRINGS OFF ON address thread)
option(ERGON_BUILD_TESTS "Build the test suite" ON)
option(ERGON_BUILD_BENCHMARKS "Build the benchmarks in tests/bench" ON)
option(ERGON_BUILD_FUZZERS "Build libFuzzer targets (needs clang); off: fuzz corpora run through a plain driver" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# All binaries land in build/bin, libraries in build/lib.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(ErgonHelpers)

# Third-party packages (Debian 12).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tsl-robin-map REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(Threads REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)  # libhdf5-dev (serial): ergon sweep --hdf5

# Where the model library lives, compiled in as the fallback search path.
set(ERGON_SOURCE_MODELS_DIR ${PROJECT_SOURCE_DIR}/models)

add_subdirectory(libs)
add_subdirectory(apps)

if(ERGON_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# Standing check: the core libraries include neither Qt nor VTK.
ergon_check_core_headers(base expr model edit geometry scene ipc dae solver sim sweep urdf)
