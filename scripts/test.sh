#!/usr/bin/env bash
# Sets up, builds the tests and the examples (scripts/build.sh builds the
# benchmarks too: no test runs them, and CI's time is bounded) and runs every
# test with CTest, the documentation check and the consumer project
# included; then the core's tests and the fuzz replay again, built with
# AddressSanitizer and UndefinedBehaviorSanitizer (scripts/test_sanitized.sh).
# The sanitized build runs on one core while the suite runs: CI's time is
# what both take together.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh clang libclang-rt-14-dev # (the sanitized build: clang only recommends its runtimes)
bash scripts/build.sh --target test_programs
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
