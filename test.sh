#!/usr/bin/env bash
# Installs what is missing, builds into build/, then runs the whole test suite.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$top/scripts/setup.sh"
cd "$top"
export QT_QPA_PLATFORM=offscreen

# Style of the C++ files changed since .style-baseline: clang-format and clang-tidy.
scripts/check-style.sh build

ctest --test-dir build --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" --timeout 600

# The data-race check: the dae and sim tests (concurrent runs of one built model among them)
# and the sweep's library tests (concurrent builds and runs on threads) under ThreadSanitizer,
# in a build directory of their own with only those tests.
tsan_args=(-S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DERGON_SANITIZE=thread
           -DERGON_BUILD_BENCHMARKS=OFF)
if command -v ccache >/dev/null 2>&1; then
  tsan_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake "${tsan_args[@]}" > build-tsan-configure.log 2>&1 || { cat build-tsan-configure.log; exit 1; }
rm -f build-tsan-configure.log
cmake --build build-tsan -j "$(nproc 2>/dev/null || echo 2)" --target dae_tests sim_tests sweep_tests
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" build-tsan/tests/sim_tests
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" build-tsan/tests/dae_tests
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" build-tsan/tests/sweep_tests

# The fuzz targets under libFuzzer (clang, ASan, UBSan), each run briefly: a second build
# directory with only those targets.
if command -v clang++ >/dev/null 2>&1; then
  fuzz_args=(-S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DERGON_BUILD_FUZZERS=ON
             -DERGON_BUILD_BENCHMARKS=OFF -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++)
  if command -v ccache >/dev/null 2>&1; then
    fuzz_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  cmake "${fuzz_args[@]}" > build-fuzz-configure.log 2>&1 || { cat build-fuzz-configure.log; exit 1; }
  rm -f build-fuzz-configure.log
  cmake --build build-fuzz -j "$(nproc 2>/dev/null || echo 2)" --target fuzz_bgm_loader fuzz_expr_parser fuzz_stl_reader fuzz_visual_script fuzz_ipc_message
  ctest --test-dir build-fuzz --output-on-failure -L fuzz
fi
