# Benchmarks: built with the project, run by hand (results in docs/performance.md). The timed
# programs use Google Benchmark; their smoke tests run each benchmark once and assert no timing.
find_package(benchmark REQUIRED)

add_library(ergon_bench_models STATIC chain_model.cpp)
target_link_libraries(ergon_bench_models PUBLIC Ergon::model PRIVATE Ergon::warnings)

# The chain of mass-spring-damper cells through Ergon (build and simulate).
add_executable(chain_benchmark chain_benchmark.cpp)
target_link_libraries(chain_benchmark
  PRIVATE ergon_bench_models Ergon::sim Ergon::base benchmark::benchmark Ergon::warnings)
add_test(NAME bench_chain_smoke COMMAND chain_benchmark --sizes=10,100 --benchmark_min_time=0)

# The same chain written by hand against SUNDIALS IDA + KLU (no Ergon library), and a CSV
# comparison tool; the tests check its Jacobian against differences and compare its CSV
# with `ergon run`'s for N = 10.
add_executable(chain_ida_reference chain_ida_reference.cpp)
target_link_libraries(chain_ida_reference
  PRIVATE SUNDIALS::ida_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixsparse_shared
          SUNDIALS::sunlinsolklu_shared Ergon::warnings)
add_test(NAME bench_chain_reference_jacobian COMMAND chain_ida_reference 7 --check-jacobian)
add_executable(csv_compare csv_compare.cpp)
target_link_libraries(csv_compare PRIVATE Ergon::warnings)
add_test(NAME bench_chain_reference_matches_ergon
         COMMAND ${CMAKE_COMMAND}
                 -DBENCH=$<TARGET_FILE:chain_benchmark> -DERGON=$<TARGET_FILE:ergon>
                 -DREFERENCE=$<TARGET_FILE:chain_ida_reference> -DCOMPARE=$<TARGET_FILE:csv_compare>
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/chain-reference-check -DCELLS=10
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/chain_reference_check.cmake)

# The RRP robot through Ergon, against the tests' Newton-Euler loop.
add_executable(robot_benchmark robot_benchmark.cpp ${PROJECT_SOURCE_DIR}/tests/robot/rnea.cpp)
target_include_directories(robot_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests/robot)
target_link_libraries(robot_benchmark
  PRIVATE Ergon::sim Eigen3::Eigen benchmark::benchmark Ergon::warnings)
target_compile_definitions(robot_benchmark PRIVATE ERGON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_test(NAME bench_robot_smoke COMMAND robot_benchmark --benchmark_min_time=0)

# One run of a sweep against one solve of the same model (docs/performance.md, "Sweeps").
add_executable(sweep_benchmark sweep_benchmark.cpp)
target_link_libraries(sweep_benchmark
  PRIVATE Ergon::sweep benchmark::benchmark Ergon::warnings)
target_compile_definitions(sweep_benchmark PRIVATE ERGON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_test(NAME bench_sweep_smoke
         COMMAND sweep_benchmark ${PROJECT_SOURCE_DIR}/models/examples/mass-spring-damper.bgm
                 k=1:4:3 --benchmark_min_time=0)

# The RRP robot's job done by MuJoCo (libmujoco-dev), when it is installed; the test checks
# it against the tests' Newton-Euler and Eq. 2, and its columns against `ergon run`'s.
find_package(mujoco CONFIG QUIET)
if(mujoco_FOUND)
  add_executable(robot_mujoco_benchmark robot_mujoco_benchmark.cpp)
  target_link_libraries(robot_mujoco_benchmark PRIVATE mujoco::mujoco Ergon::warnings)
  add_executable(robot_mujoco_check
    robot_mujoco_check.cpp ${PROJECT_SOURCE_DIR}/tests/robot/rnea.cpp)
  target_include_directories(robot_mujoco_check PRIVATE ${PROJECT_SOURCE_DIR}/tests/robot)
  target_link_libraries(robot_mujoco_check PRIVATE Eigen3::Eigen Ergon::warnings)
  add_test(NAME bench_robot_mujoco_matches_oracles
           COMMAND ${CMAKE_COMMAND}
                   -DMUJOCO=$<TARGET_FILE:robot_mujoco_benchmark>
                   -DCHECK=$<TARGET_FILE:robot_mujoco_check> -DERGON=$<TARGET_FILE:ergon>
                   -DMODEL=${PROJECT_SOURCE_DIR}/models/robot-rrp/robot.bgm
                   -DDIR=${CMAKE_CURRENT_BINARY_DIR}/robot-mujoco-check
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/robot_mujoco_check.cmake)
  # The forward model (efforts from tables) by MuJoCo's RK4 (robot_mujoco_forward); the test
  # compares its converged joints (h = 1.25e-4 s: within 1e-10 of h/2 over 1.5 s) with those of
  # `ergon run robot-forward.bgm` at the model's settings over the first second (the motion is
  # unstable: differences grow about 1e3-fold from 1 s to 1.5 s; docs/performance.md). Ergon is
  # within 8.0e-7 there as `ergon run` builds (no events), 1.0e-6 with the table breakpoints as
  # time events (--all): 2e-6 holds both.
  add_executable(robot_mujoco_forward robot_mujoco_forward.cpp)
  target_link_libraries(robot_mujoco_forward PRIVATE mujoco::mujoco Ergon::warnings)
  add_test(NAME bench_robot_mujoco_forward_matches_ergon
           COMMAND ${CMAKE_COMMAND}
                   -DMUJOCO=$<TARGET_FILE:robot_mujoco_forward> -DERGON=$<TARGET_FILE:ergon>
                   -DCOMPARE=$<TARGET_FILE:csv_compare>
                   -DMODEL=${PROJECT_SOURCE_DIR}/models/robot-rrp/robot-forward.bgm
                   -DSTEP=1.25e-4 -DT_END=1.0 -DTOL=2e-6
                   -DDIR=${CMAKE_CURRENT_BINARY_DIR}/robot-mujoco-forward-check
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/robot_mujoco_forward_check.cmake)
else()
  message(STATUS "MuJoCo not found (Debian: libmujoco-dev): robot_mujoco_benchmark is not built")
endif()

# Reading a .bgm file: parseComponent of the chain's text, and --parse-only FILE for the peak
# RSS of a process that only parses (docs/performance.md, "Reading a model file").
add_executable(model_read_benchmark model_read_benchmark.cpp)
target_link_libraries(model_read_benchmark
  PRIVATE ergon_bench_models Ergon::model benchmark::benchmark Ergon::warnings)
add_test(NAME bench_model_read_smoke COMMAND model_read_benchmark --sizes=10,100 --benchmark_min_time=0)
