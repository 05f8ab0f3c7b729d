#!/usr/bin/env bash
# Sets up, builds and runs the main job, the detect_symmetries program, on its
# built-in default scene (extra arguments are passed to it, e.g. a mesh file).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh --target detect_symmetries
./build/bin/detect_symmetries --json build/detect_symmetries.json "$@"
echo "JSON written to build/detect_symmetries.json"
