#!/usr/bin/env bash
# Configures (Release) and builds the package in build/ with two jobs.
# Extra arguments are passed to the build step (e.g. --target NAME).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 "$@"
