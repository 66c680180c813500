#!/usr/bin/env bash
# CI smoke pass of the fuzz targets: every committed corpus input (seeds and the regression
# cases of past failures) plus a short run of each target. 10 s per target by default
# (LOFT_FUZZ_SMOKE_SECONDS), two targets at a time. Exit status 1 if any contract broke.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
LOFT_FUZZ_JOBS=${LOFT_FUZZ_JOBS:-2} exec "$here/run.sh" "${LOFT_FUZZ_SMOKE_SECONDS:-10}"
