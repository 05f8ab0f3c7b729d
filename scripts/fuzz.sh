#!/usr/bin/env bash
# Fuzzes the command-line program's input path and the library
# (test/Symmetry_detection/fuzz_detect_symmetries.cpp) with libFuzzer,
# AddressSanitizer and UndefinedBehaviorSanitizer (Clang, in build-fuzz/).
#   scripts/fuzz.sh [SECONDS=600] [JOBS=1]
# The corpus grows in build-fuzz/corpus (seeded from
# test/Symmetry_detection/fuzz_corpus); inputs that crash, leak, hang
# (60 s: the instrumented pipeline is 10-40 times slower) or take more than
# 2 GB are written to build-fuzz/findings/, and the campaign goes on.
# Replay one with: build-fuzz/bin/fuzz_detect_symmetries FILE
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
jobs=${2:-1}
# Clang, and its sanitizer and libFuzzer runtimes (only recommended by clang)
bash scripts/setup.sh clang libclang-rt-14-dev
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DSYMMETRY_DETECTION_SANITIZE=address,undefined \
      -DSYMMETRY_DETECTION_FUZZ=ON -DSYMMETRY_DETECTION_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz -j"${BUILD_JOBS:-2}" --target fuzz_detect_symmetries
mkdir -p build-fuzz/corpus build-fuzz/findings
cp -n test/Symmetry_detection/fuzz_corpus/* build-fuzz/corpus/
cd build-fuzz
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# fork mode: the campaign goes on past a finding (each is written out)
./bin/fuzz_detect_symmetries corpus -fork="$jobs" -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 \
  -max_total_time="$seconds" -timeout=60 -rss_limit_mb=2048 -max_len=65536 -artifact_prefix=findings/ \
  -print_final_stats=1
