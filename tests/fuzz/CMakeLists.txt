# Fuzz targets: the .bgm loader, the STL reader, the visual script parser and the IPC message
# parser (here) and the expression parser (tests/expr/fuzz_parser.cpp).
# With clang and ERGON_BUILD_FUZZERS=ON: real libFuzzer executables, each run for 20 s by
# ctest (label fuzz), and fuzz_benchmark, which runs each for 1e6 inputs (by hand, see
# docs/reliability.md). Otherwise (gcc, the default): one plain replay driver per entry point
# that runs the seed corpus plus a deterministic mutation loop.

# The entry points: name, source, seed corpus, dictionary ("" for none), libraries.
set(ERGON_FUZZ_TARGETS bgm_loader expr_parser stl_reader visual_script ipc_message)
set(fuzz_source_bgm_loader ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_bgm_loader.cpp)
set(fuzz_corpus_bgm_loader ${CMAKE_CURRENT_SOURCE_DIR}/corpus_bgm)
set(fuzz_dict_bgm_loader ${CMAKE_CURRENT_SOURCE_DIR}/bgm.dict)
set(fuzz_deps_bgm_loader Ergon::dae Ergon::model)
set(fuzz_source_expr_parser ${PROJECT_SOURCE_DIR}/tests/expr/fuzz_parser.cpp)
set(fuzz_corpus_expr_parser ${PROJECT_SOURCE_DIR}/tests/expr/fuzz_corpus)
set(fuzz_dict_expr_parser ${PROJECT_SOURCE_DIR}/tests/expr/fuzz_expr.dict)
set(fuzz_deps_expr_parser Ergon::expr)
set(fuzz_source_stl_reader ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_stl_reader.cpp)
set(fuzz_corpus_stl_reader ${CMAKE_CURRENT_SOURCE_DIR}/corpus_stl)
set(fuzz_dict_stl_reader ${CMAKE_CURRENT_SOURCE_DIR}/stl.dict)
set(fuzz_deps_stl_reader Ergon::geometry)
set(fuzz_source_visual_script ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_visual_script.cpp)
set(fuzz_corpus_visual_script ${CMAKE_CURRENT_SOURCE_DIR}/corpus_script)
set(fuzz_dict_visual_script ${CMAKE_CURRENT_SOURCE_DIR}/script.dict)
set(fuzz_deps_visual_script Ergon::scene)
set(fuzz_source_ipc_message ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_ipc_message.cpp)
set(fuzz_corpus_ipc_message ${CMAKE_CURRENT_SOURCE_DIR}/corpus_ipc)
set(fuzz_dict_ipc_message ${CMAKE_CURRENT_SOURCE_DIR}/ipc.dict)
set(fuzz_deps_ipc_message Ergon::ipc)

# Where the loader resolves "library:" references, and where the script pretends to lie (beside
# the robot's, so that its mesh paths reach the repository's STL files).
set(fuzz_definitions_bgm_loader ERGON_FUZZ_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/models/library")
set(fuzz_definitions_visual_script ERGON_FUZZ_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/models/robot-rrp"
  ERGON_FUZZ_MESH_ROOT="${PROJECT_SOURCE_DIR}")

if(CMAKE_CXX_COMPILER_ID MATCHES Clang AND ERGON_BUILD_FUZZERS)
  set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)

  # Coverage feedback inside the libraries too (not only the entry points); their consumers
  # then need the ASan/UBSan runtimes at link time. Only in this fuzzing configuration.
  foreach(lib ergon_base ergon_expr ergon_model ergon_solver ergon_dae ergon_geometry ergon_scene ergon_ipc)
    if(TARGET ${lib})
      target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
      target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
    endif()
  endforeach()

  # The libFuzzer executables, and for each, ctest entries: copy the seed corpus into the
  # build dir (libFuzzer adds inputs to it), then fuzz for 20 s; crashing inputs land in
  # tests/fuzz/crashes/ of the build dir.
  set(crashes ${CMAKE_CURRENT_BINARY_DIR}/crashes)
  file(MAKE_DIRECTORY ${crashes})
  set(benchmark_commands)
  foreach(name ${ERGON_FUZZ_TARGETS})
    set(t fuzz_${name})
    add_executable(${t} ${fuzz_source_${name}})
    target_link_libraries(${t} PRIVATE ${fuzz_deps_${name}} Ergon::warnings)
    target_compile_definitions(${t} PRIVATE ${fuzz_definitions_${name}})
    target_compile_options(${t} PRIVATE ${fuzz_flags})
    target_link_options(${t} PRIVATE ${fuzz_flags})
    set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    set(dict)
    if(fuzz_dict_${name})
      set(dict -dict=${fuzz_dict_${name}})
    endif()
    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${t})
    add_test(NAME ${t}_corpus COMMAND ${CMAKE_COMMAND} -E copy_directory ${fuzz_corpus_${name}} ${work})
    set_tests_properties(${t}_corpus PROPERTIES FIXTURES_SETUP ${t}_corpus LABELS fuzz)
    add_test(NAME ${t}
      COMMAND $<TARGET_FILE:${t}> -max_total_time=20 -max_len=4096 -timeout=10 -rss_limit_mb=2048
              ${dict} -artifact_prefix=${crashes}/${t}- ${work}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${t} PROPERTIES FIXTURES_REQUIRED ${t}_corpus TIMEOUT 120 LABELS fuzz)

    # The benchmark's run of this target: 1e6 inputs from a fresh copy of the seeds.
    set(bench ${CMAKE_CURRENT_BINARY_DIR}/benchmark_${t})
    list(APPEND benchmark_commands
      COMMAND ${CMAKE_COMMAND} -E rm -rf ${bench}
      COMMAND ${CMAKE_COMMAND} -E copy_directory ${fuzz_corpus_${name}} ${bench}
      COMMAND ${CMAKE_COMMAND} -E echo "== ${t}: 1000000 inputs"
      COMMAND $<TARGET_FILE:${t}> -runs=1000000 -max_len=4096 -timeout=10 -rss_limit_mb=2048
              -print_final_stats=1 ${dict} -artifact_prefix=${crashes}/${t}- ${bench})
  endforeach()

  # By hand: `cmake --build build-fuzz --target fuzz_benchmark` runs every target for 1e6
  # inputs, one after the other (an hour or more on two cores); libFuzzer's final statistics
  # (inputs, seconds, peak memory) are the figures of docs/reliability.md.
  set(fuzz_exes)
  foreach(name ${ERGON_FUZZ_TARGETS})
    list(APPEND fuzz_exes fuzz_${name})
  endforeach()
  add_custom_target(fuzz_benchmark ${benchmark_commands}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DEPENDS ${fuzz_exes} USES_TERMINAL VERBATIM)
else()
  if(ERGON_BUILD_FUZZERS)
    message(STATUS "ERGON_BUILD_FUZZERS needs clang; building the fuzz replay drivers instead")
  endif()

  # Replay drivers: one per entry point, since each defines LLVMFuzzerTestOneInput; ctest runs
  # the seeds, then 2000 deterministic variants of each, within a 15 s budget.
  foreach(name ${ERGON_FUZZ_TARGETS})
    set(t fuzz_replay_${name})
    add_executable(${t} fuzz_replay_main.cpp ${fuzz_source_${name}})
    target_link_libraries(${t} PRIVATE ${fuzz_deps_${name}} Ergon::warnings)
    target_compile_definitions(${t} PRIVATE ${fuzz_definitions_${name}})
    set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    add_test(NAME fuzz_${name}
      COMMAND ${t} --mutations 2000 --budget 15 ${fuzz_corpus_${name}}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(fuzz_${name} PROPERTIES TIMEOUT 60 LABELS fuzz)
  endforeach()
endif()
