#!/usr/bin/env bash
# Configures and builds Loft (GUI, CLI, tests, benchmark) in ./build. Run packaging/deps.sh first.
#
# A profile-guided build (LOFT_PGO, top-level CMakeLists.txt; issue 16): the first time, loft-cli
# is built instrumented and flies the bundled examples (packaging/pgo-train.sh), then everything
# is built with that profile; about 8 % off a Monte Carlo run, the same results bit for bit. Later
# runs build incrementally with the profile taken (remove build/pgo-profile to take a new one).
# LOFT_PGO=off in the environment builds without a profile.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${LOFT_PGO:-}" = off ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DLOFT_PGO= >/dev/null
  cmake --build build -j"$(nproc)"
  exit 0
fi
if ! { [ -d build/pgo-profile ] && grep -qx 'LOFT_PGO:STRING=use' build/CMakeCache.txt 2>/dev/null; }; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DLOFT_PGO=generate >/dev/null
  cmake --build build -j"$(nproc)" --target loft-cli
  rm -rf build/pgo-profile  # counters add up over runs: train from zero
  packaging/pgo-train.sh build
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DLOFT_PGO=use >/dev/null
cmake --build build -j"$(nproc)"
