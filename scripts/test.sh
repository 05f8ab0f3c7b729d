#!/usr/bin/env bash
# Sets up, builds the tests and the examples (scripts/build.sh builds the
# benchmarks too: no test runs them, and CI's time is bounded) and runs every
# test with CTest, the documentation check and the consumer project
# included; then the quick tests and the command-line program again, built
# with AddressSanitizer and UndefinedBehaviorSanitizer
# (scripts/test_sanitized.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh --target test_programs
ctest --test-dir build --output-on-failure -j2
bash scripts/test_sanitized.sh
