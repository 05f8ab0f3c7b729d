#!/usr/bin/env bash
# Sets up, builds the tests and the examples (scripts/build.sh builds the
# benchmarks too: no test runs them, and CI's time is bounded) and runs every
# test with CTest, the documentation check and the consumer project
# included; then the core's tests and the fuzz replay again, built with
# AddressSanitizer and UndefinedBehaviorSanitizer (scripts/test_sanitized.sh).
# The sanitized build runs on one core while the suite runs: CI's time is
# what both take together.
#
# A new build/ is configured with Clang: it compiles the suite in about 10
# minutes, GCC in 15 to 19, and CI's time is bounded. The consumer project,
# which builds an application against the installed package, is configured
# by CTest with the system's default compiler (GCC on Debian), so both
# compilers compile the package. (An existing build/ keeps its compiler; the
# suite passes with either.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh clang libclang-rt-14-dev # (clang only recommends its sanitizer runtimes)
# (CMake reads CXX only when it configures a new build tree; it is not
# exported, so CTest's consumer project does not see it)
CXX=clang++ bash scripts/build.sh --target test_programs
sanitized_log=build/sanitized_build.log
SANITIZE_JOBS=1 bash scripts/test_sanitized.sh build >"$sanitized_log" 2>&1 &
sanitized_build=$!
status=0
ctest --test-dir build --output-on-failure -j2 || status=$?
if ! wait "$sanitized_build"; then
  cat "$sanitized_log"
  echo "test: the sanitized build failed (log above)" >&2
  exit 1
fi
[ "$status" -eq 0 ] || exit "$status"
bash scripts/test_sanitized.sh run
