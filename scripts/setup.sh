#!/usr/bin/env bash
# Installs, from Debian packages, whatever of the build dependencies is
# missing (Debian 12, as root), and of the packages named as arguments
# (scripts/test.sh and scripts/fuzz.sh add clang and its runtimes). Safe to
# run again: does nothing when all are present.
#   scripts/setup.sh [PACKAGE...]
set -euo pipefail
packages=(cmake g++ make libcgal-dev libeigen3-dev libboost-dev libgtest-dev libbenchmark-dev
          libtbb-dev doxygen libcgal-demo nlohmann-json3-dev "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
