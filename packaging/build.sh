#!/usr/bin/env bash
# Configures and builds Loft (GUI, CLI, tests, benchmark) in ./build. Run packaging/deps.sh first.
#
# A profile-guided build (LOFT_PGO, top-level CMakeLists.txt; issue 16): loft-cli is built
# instrumented first and flies the bundled examples (packaging/pgo-train.sh), then everything is
# built with that profile; about 8 % off a Monte Carlo run, the same results bit for bit.
# LOFT_PGO=off in the environment builds once, without a profile.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${LOFT_PGO:-}" = off ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DLOFT_PGO= >/dev/null
else
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DLOFT_PGO=generate >/dev/null
  cmake --build build -j"$(nproc)" --target loft-cli
  rm -rf build/pgo-profile  # counters add up over runs: train from zero
  packaging/pgo-train.sh build
  cmake -S . -B build -DLOFT_PGO=use >/dev/null
fi
cmake --build build -j"$(nproc)"
