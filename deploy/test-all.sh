#!/usr/bin/env bash
# Sets up a fresh Debian bookworm machine and runs every test: install dependencies, build,
# run the libFuzzer targets briefly (clang, ASan+UBSan), then the whole ctest suite (unit,
# property, integration), then the sanitizer jobs: the whole suite again built with
# AddressSanitizer + UndefinedBehaviorSanitizer (g++; LeakSanitizer runs when a process exits
# normally, e.g. a server a test stops with SIGTERM), and the server tests built with
# ThreadSanitizer.
# This is the README's test command and what .ci/run calls.
#   LTLCG_JOBS=N       parallel build jobs (default: number of cores)
#   LTLCG_FUZZ_SECONDS per-target fuzzing time (default 10; 0 skips the fuzz build)
#   LTLCG_SANITIZERS   sanitizer jobs to run: "asan tsan" (default), "asan", "tsan" or "none"
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${LTLCG_JOBS:-$(nproc)}
fuzz_seconds=${LTLCG_FUZZ_SECONDS:-10}
sanitizers=${LTLCG_SANITIZERS:-asan tsan}
started=$SECONDS

# Prints how long the phase that began at $1 (a $SECONDS value) took.
took() { echo "== $2 took $(( (SECONDS - $1) / 60 )) min $(( (SECONDS - $1) % 60 )) s"; }

deploy/install-deps.sh

if [[ "$fuzz_seconds" != 0 ]]; then
  t=$SECONDS
  echo "== fuzz build (clang, libFuzzer + ASan/UBSan), ${fuzz_seconds}s per target"
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ -DLTLCG_BUILD_FUZZERS=ON -DLTLCG_BUILD_TESTS=OFF \
    -DLTLCG_BUILD_BENCHMARKS=OFF -DLTLCG_BUILD_SERVICE=OFF -DLTLCG_FUZZ_SECONDS="$fuzz_seconds"
  cmake --build build-fuzz -j "$jobs"
  ctest --test-dir build-fuzz --output-on-failure -j 2
  took $t "fuzzing"
fi

t=$SECONDS
echo "== main build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j 2
took $t "main build and tests"

# Sanitizer runtime options, inherited by the servers the tests start. Errors end the process
# with a report (UBSan would otherwise only print and go on); reports go to stderr, which
# ctest --output-on-failure shows.
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export ASAN_OPTIONS="detect_leaks=1"
# print_suppressions=0: a matched suppression would otherwise print a table to stderr, which
# tests read.
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
# -O1 with line tables only: what the sanitizers' own docs recommend for usable reports, and
# 2.6x faster to compile than -O2 -g with g++ 12 (simplify.cc: 7.5 s against 20 s), which
# keeps CI within its time on two cores.
sanitizer_flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=g++
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG")

if [[ " $sanitizers " == *" asan "* ]]; then
  t=$SECONDS
  echo "== ASan+UBSan build (g++): every unit and integration test"
  cmake -S . -B build-asan -G Ninja "${sanitizer_flags[@]}" \
    -DLTLCG_SANITIZE=address,undefined -DLTLCG_BUILD_BENCHMARKS=OFF
  cmake --build build-asan -j "$jobs"
  echo "== ASan+UBSan tests"
  ctest --test-dir build-asan --output-on-failure -j 2
  took $t "ASan+UBSan job"
fi

if [[ " $sanitizers " == *" tsan "* ]]; then
  t=$SECONDS
  echo "== TSan build (g++): the server's unit tests and the integration tests that start it"
  cmake -S . -B build-tsan -G Ninja "${sanitizer_flags[@]}" \
    -DLTLCG_SANITIZE=thread -DLTLCG_BUILD_BENCHMARKS=OFF
  # The integration tests that start ltlcg-server (their names say so) and what they start.
  tsan_tests=$(ctest --test-dir build-tsan -N -R '^(server_unit_tests|integration_test_(server|faults|robot)_)' |
    sed -n 's/^ *Test *#[0-9]*: //p')
  cmake --build build-tsan -j "$jobs" --target $tsan_tests ltlcg-server ltlcg-mock-llm ltlcg ltlcg-robot
  echo "== TSan tests: $(echo $tsan_tests)"
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/sanitizers/tsan.supp" \
    ctest --test-dir build-tsan --output-on-failure -j 2 \
    -R '^(server_unit_tests|integration_test_(server|faults|robot)_)'
  took $t "TSan job"
fi
took $started "everything"
