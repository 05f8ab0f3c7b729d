#!/usr/bin/env bash
# Sets up, builds everything (tests, examples, benchmarks) and runs every
# test with CTest, the documentation check and the consumer project included.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j2
