# Fuzz targets: the .bgm loader (here) and the expression parser (tests/expr/fuzz_parser.cpp).
# With clang and ERGON_BUILD_FUZZERS=ON: real libFuzzer executables, each run for 20 s by
# ctest. Otherwise (gcc, the default): one plain replay driver per entry point that runs the
# seed corpus plus a deterministic mutation loop.

set(ERGON_FUZZ_BGM_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus_bgm)
set(ERGON_FUZZ_EXPR_CORPUS ${PROJECT_SOURCE_DIR}/tests/expr/fuzz_corpus)
set(ERGON_FUZZ_BGM_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_bgm_loader.cpp)
set(ERGON_FUZZ_EXPR_SOURCE ${PROJECT_SOURCE_DIR}/tests/expr/fuzz_parser.cpp)

# Library directory the loader fuzzer resolves "library:" references in.
set(ERGON_FUZZ_DEFINITIONS ERGON_FUZZ_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/models/library")

if(CMAKE_CXX_COMPILER_ID MATCHES Clang AND ERGON_BUILD_FUZZERS)
  set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)

  # Coverage feedback inside the libraries too (not only the entry points); their consumers
  # then need the ASan/UBSan runtimes at link time. Only in this fuzzing configuration.
  foreach(lib ergon_base ergon_expr ergon_model ergon_solver ergon_dae)
    if(TARGET ${lib})
      target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
      target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
    endif()
  endforeach()

  # The libFuzzer executables.
  add_executable(fuzz_bgm_loader ${ERGON_FUZZ_BGM_SOURCE})
  target_link_libraries(fuzz_bgm_loader PRIVATE Ergon::dae Ergon::model Ergon::warnings)
  target_compile_definitions(fuzz_bgm_loader PRIVATE ${ERGON_FUZZ_DEFINITIONS})
  add_executable(fuzz_expr_parser ${ERGON_FUZZ_EXPR_SOURCE})
  target_link_libraries(fuzz_expr_parser PRIVATE Ergon::expr Ergon::warnings)
  foreach(t fuzz_bgm_loader fuzz_expr_parser)
    target_compile_options(${t} PRIVATE ${fuzz_flags})
    target_link_options(${t} PRIVATE ${fuzz_flags})
    set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  endforeach()

  # ctest: copy the seed corpus into the build dir (libFuzzer adds inputs to it), then fuzz
  # for 20 s; crashing inputs land in tests/fuzz/crashes/ of the build dir.
  set(dict_fuzz_bgm_loader -dict=${CMAKE_CURRENT_SOURCE_DIR}/bgm.dict)
  set(dict_fuzz_expr_parser)
  foreach(pair "fuzz_bgm_loader;${ERGON_FUZZ_BGM_CORPUS}" "fuzz_expr_parser;${ERGON_FUZZ_EXPR_CORPUS}")
    list(GET pair 0 t)
    list(GET pair 1 corpus)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${t})
    set(crashes ${CMAKE_CURRENT_BINARY_DIR}/crashes)
    file(MAKE_DIRECTORY ${crashes})
    add_test(NAME ${t}_corpus COMMAND ${CMAKE_COMMAND} -E copy_directory ${corpus} ${work})
    set_tests_properties(${t}_corpus PROPERTIES FIXTURES_SETUP ${t}_corpus LABELS fuzz)
    add_test(NAME ${t}
      COMMAND $<TARGET_FILE:${t}> -max_total_time=20 -max_len=4096 -timeout=10 -rss_limit_mb=2048
              ${dict_${t}} -artifact_prefix=${crashes}/${t}- ${work}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${t} PROPERTIES FIXTURES_REQUIRED ${t}_corpus TIMEOUT 120 LABELS fuzz)
  endforeach()
else()
  if(ERGON_BUILD_FUZZERS)
    message(STATUS "ERGON_BUILD_FUZZERS needs clang; building the fuzz replay drivers instead")
  endif()

  # Replay drivers: one per entry point, since both define LLVMFuzzerTestOneInput.
  add_executable(fuzz_replay_bgm fuzz_replay_main.cpp ${ERGON_FUZZ_BGM_SOURCE})
  target_link_libraries(fuzz_replay_bgm PRIVATE Ergon::dae Ergon::model Ergon::warnings)
  target_compile_definitions(fuzz_replay_bgm PRIVATE ${ERGON_FUZZ_DEFINITIONS})
  add_executable(fuzz_replay_expr fuzz_replay_main.cpp ${ERGON_FUZZ_EXPR_SOURCE})
  target_link_libraries(fuzz_replay_expr PRIVATE Ergon::expr Ergon::warnings)
  set_target_properties(fuzz_replay_bgm fuzz_replay_expr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

  # ctest: the seeds, then 2000 deterministic variants of each, within a 15 s budget.
  add_test(NAME fuzz_bgm_loader
    COMMAND fuzz_replay_bgm --mutations 2000 --budget 15 ${ERGON_FUZZ_BGM_CORPUS}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME fuzz_expr_parser
    COMMAND fuzz_replay_expr --mutations 2000 --budget 15 ${ERGON_FUZZ_EXPR_CORPUS}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz_bgm_loader fuzz_expr_parser PROPERTIES TIMEOUT 60 LABELS fuzz)
endif()
