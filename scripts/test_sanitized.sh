#!/usr/bin/env bash
# Builds the quick tests and the command-line program with AddressSanitizer
# and UndefinedBehaviorSanitizer (-O1, in build-sanitize/) and runs them:
# any report aborts the program, which fails its test. The slow detection
# suites (test_symmetries, test_orbits: most of the 9 minutes of the whole
# suite without sanitizers, several times that with them) are left out;
# test_detection runs the pipeline's stages on small inputs, the fuzz
# replay the readers and the pipeline on mutated small files, and the
# command-line tests run the whole pipeline on the built-in scene, on a
# CGAL point set and on bad input.
set -euo pipefail
cd "$(dirname "$0")/.."
# -O1 and line tables only: the reports need no more, and test_detection
# then compiles in under 4 minutes instead of 8 (-O2 -g)
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DSYMMETRY_DETECTION_SANITIZE=address,undefined -DSYMMETRY_DETECTION_BUILD_BENCHMARKS=OFF >/dev/null
# one target that depends on the four, so that they build in parallel
cmake --build build-sanitize -j2 --target sanitized_checks
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# (the suites not built are listed as *_NOT_BUILT; the consumer project and
# the documentation do not run the package's code)
ctest --test-dir build-sanitize --output-on-failure -j2 -E 'NOT_BUILT|consumer_project|documentation'
