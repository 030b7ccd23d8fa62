# Helpers shared by every CMakeLists.txt of the project.

# Interface target carrying the warning flags (and sanitizers when asked for).
add_library(ergon_warnings INTERFACE)
add_library(Ergon::warnings ALIAS ergon_warnings)
target_compile_options(ergon_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual)
if(ERGON_WARNINGS_AS_ERRORS)
  target_compile_options(ergon_warnings INTERFACE -Werror)
endif()
if(ERGON_SANITIZE STREQUAL "thread")
  target_compile_options(ergon_warnings INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(ergon_warnings INTERFACE -fsanitize=thread)
elseif(ERGON_SANITIZE STREQUAL "address" OR ERGON_SANITIZE)
  target_compile_options(ergon_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(ergon_warnings INTERFACE -fsanitize=address,undefined)
endif()

# ergon_add_library(NAME SOURCES ... DEPS ...): static library ergon_NAME with alias
# Ergon::NAME, public headers under libs/NAME/include.
function(ergon_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(ergon_${name} STATIC ${ARG_SOURCES})
  add_library(Ergon::${name} ALIAS ergon_${name})
  target_include_directories(ergon_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(ergon_${name} PUBLIC ${ARG_DEPS} PRIVATE Ergon::warnings ${ARG_PRIVATE_DEPS})
  set_target_properties(ergon_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# ergon_add_test(NAME SOURCES ... DEPS ... [LABELS ...]): a GoogleTest executable
# registered with ctest, one ctest entry per test case.
function(ergon_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main Ergon::warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    ERGON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
    ERGON_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    ERGON_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
endfunction()

# ergon_check_core_headers(libs...): fails the configure step when a core library
# includes Qt or VTK headers; the core must stay free of both.
function(ergon_check_core_headers)
  foreach(lib ${ARGN})
    file(GLOB_RECURSE files ${PROJECT_SOURCE_DIR}/libs/${lib}/*.h ${PROJECT_SOURCE_DIR}/libs/${lib}/*.cpp)
    foreach(f ${files})
      file(STRINGS ${f} bad REGEX "#include *<(Q[A-Z]|QtWidgets|vtk)")
      if(bad)
        message(FATAL_ERROR "Core library ${lib} includes Qt or VTK: ${f}: ${bad}")
      endif()
    endforeach()
  endforeach()
endfunction()

# ergon_add_qt_test(NAME SOURCES ... DEPS ... [TIMEOUT s]): a QtTest executable (QTEST_MAIN)
# registered with ctest as one entry, run with the offscreen Qt platform.
function(ergon_add_qt_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} Qt5::Test Ergon::warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    ERGON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
    ERGON_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    ERGON_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ERGON_LIBRARY_PATH=${PROJECT_SOURCE_DIR}/models/library")
endfunction()
