#!/usr/bin/env bash
# Sets up, builds and runs the main job on its built-in default input.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh --target lie_algebra_orbit
./build/bin/lie_algebra_orbit "$@"
