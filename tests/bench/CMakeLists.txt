# Benchmarks: built with the project, run by hand (results in docs/performance.md).
add_library(ergon_bench_models STATIC chain_model.cpp)
target_link_libraries(ergon_bench_models PUBLIC Ergon::model PRIVATE Ergon::warnings)

add_executable(chain_benchmark chain_benchmark.cpp)
target_link_libraries(chain_benchmark PRIVATE ergon_bench_models Ergon::sim Ergon::base Ergon::warnings)

# A quick run of the benchmark program as a test, so that it keeps working (no timing asserted).
add_test(NAME bench_chain_smoke COMMAND chain_benchmark 10 100 --repeat 1)

add_executable(robot_benchmark robot_benchmark.cpp ${PROJECT_SOURCE_DIR}/tests/robot/rnea.cpp)
target_include_directories(robot_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests/robot)
target_link_libraries(robot_benchmark PRIVATE Ergon::sim Eigen3::Eigen Ergon::warnings)
target_compile_definitions(robot_benchmark PRIVATE ERGON_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_test(NAME bench_robot_smoke COMMAND robot_benchmark --repeat 1)
