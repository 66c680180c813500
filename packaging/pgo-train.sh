#!/usr/bin/env bash
# The training run of the profile-guided build (LOFT_PGO, top-level CMakeLists.txt): flies the
# bundled examples with an instrumented loft-cli (LOFT_PGO=generate), whose counters go to the
# build's LOFT_PGO_DIR when it exits. What a user runs most weighs most: single flights of every
# example (one staged), their stability, and a Monte Carlo of the high-power example on one thread
# (the profile's counters are not atomic; one thread also keeps the training reproducible).
#
#   packaging/pgo-train.sh [BUILD_DIR]     (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
cli=${1:-build}/app/cli/loft-cli
[ -x "$cli" ] || { echo "pgo-train: no $cli (build the loft-cli target first)" >&2; exit 2; }
for design in resources/examples/*.loft; do
  "$cli" simulate "$design" --json >/dev/null
  "$cli" stability "$design" >/dev/null
done
"$cli" montecarlo resources/examples/l2-dual-deploy.loft --runs 300 --threads 1 --json >/dev/null
"$cli" montecarlo resources/examples/two-stage-hpr.loft --runs 50 --threads 1 --json >/dev/null
