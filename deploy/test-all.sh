#!/usr/bin/env bash
# Sets up a fresh Debian bookworm machine and runs every test: install dependencies, build,
# run the libFuzzer targets briefly (clang, ASan+UBSan), then the whole ctest suite (unit,
# property, integration). This is the README's test command and what .ci/run calls.
#   LTLCG_JOBS=N       parallel build jobs (default: number of cores)
#   LTLCG_FUZZ_SECONDS per-target fuzzing time (default 10; 0 skips the fuzz build)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${LTLCG_JOBS:-$(nproc)}
fuzz_seconds=${LTLCG_FUZZ_SECONDS:-10}

deploy/install-deps.sh

if [[ "$fuzz_seconds" != 0 ]]; then
  echo "== fuzz build (clang, libFuzzer + ASan/UBSan), ${fuzz_seconds}s per target"
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ -DLTLCG_BUILD_FUZZERS=ON -DLTLCG_BUILD_TESTS=OFF \
    -DLTLCG_BUILD_BENCHMARKS=OFF -DLTLCG_BUILD_SERVICE=OFF -DLTLCG_FUZZ_SECONDS="$fuzz_seconds"
  cmake --build build-fuzz -j "$jobs"
  ctest --test-dir build-fuzz --output-on-failure -j 2
fi

echo "== main build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j 2
