#!/usr/bin/env bash
# Builds the core's tests and the fuzz replay with AddressSanitizer and
# UndefinedBehaviorSanitizer, float-cast-overflow included (GCC leaves it
# out of `undefined`; Clang's has it) (-O1, in build-sanitize/, with Clang
# when it configures a new one: it compiles these programs in about half
# GCC's time) and runs them: any
# report aborts the program, which fails its test. The fuzz replay runs the
# command-line program's input path (read_input.h: every reader, the checks,
# the normal estimation) and every stage of the pipeline (detection, orbits,
# group) on its corpus and on mutations of it; test_lie_algebra is built
# with CGAL's preconditions on, as in a debug build. Left out, for CI's time
# (minutes each to build, several times the suite's 11 minutes to run with
# the sanitizers): the suites of the stages and of the detection
# (test_detection, test_symmetries, test_orbits), the examples, and the
# command-line program itself (its options, JSON and table writers, Ctrl-C),
# whose input path and stages the fuzz replay covers.
#
#   scripts/test_sanitized.sh [build|run]   (default: both; SANITIZE_JOBS=N, default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
step=${1:-all}
if [ "$step" != run ]; then
  if [ ! -f build-sanitize/CMakeCache.txt ] && command -v clang++ >/dev/null; then
    export CXX=clang++
  fi
  # -O1 and line tables only: the reports need no more, and each program
  # compiles in about half the time of -O2 -g
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
        -DSYMMETRY_DETECTION_SANITIZE=address,undefined,float-cast-overflow -DSYMMETRY_DETECTION_BUILD_BENCHMARKS=OFF >/dev/null
  # one target that depends on both, so that they build in parallel
  cmake --build build-sanitize -j"${SANITIZE_JOBS:-2}" --target sanitized_checks
fi
if [ "$step" != build ]; then
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # (the suites not built are listed as *_NOT_BUILT; the consumer project and
  # the documentation do not run the package's code; the command-line
  # program and the examples are not built here)
  ctest --test-dir build-sanitize --output-on-failure -j2 -E 'NOT_BUILT|consumer_project|documentation|command_line|example_'
fi
