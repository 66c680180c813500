#!/usr/bin/env bash
# Runs every test: installs what is missing, builds, checks that every system file the build read
# comes from a package deps.sh installs (and that this guard can fail), runs ctest (core, cli, ui
# offscreen, validation, slow), builds, installs, runs and removes the Debian package, and runs the
# fuzz targets' smoke pass.
# Exit status: 0 when all of them pass, else 1 (ctest's failures are listed above it).
set -euo pipefail
cd "$(dirname "$0")/.."
packaging/deps.sh
packaging/build.sh

status=0
packaging/check-deps.sh || status=1

# The guard's own check: a deps.sh without libqt6opengl6-dev (the package whose absence stopped a
# new user's configure, issue 9) must fail, naming it.
without=$(mktemp)
sed 's/ libqt6opengl6-dev//' packaging/deps.sh >"$without"
if out=$(packaging/check-deps.sh --deps "$without" 2>&1); then
  echo "test.sh: the install guard passed a deps.sh without libqt6opengl6-dev" >&2; status=1
elif ! grep -q "missing package libqt6opengl6-dev" <<<"$out"; then
  echo "test.sh: the install guard failed without naming libqt6opengl6-dev:" >&2; echo "$out" >&2; status=1
else
  echo "test.sh: the install guard names libqt6opengl6-dev when deps.sh lacks it (as it should)"
fi
rm -f "$without"

(cd build && QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j"$(nproc)") || status=1
packaging/check-deb.sh build || status=1
# The readers under libFuzzer (clang, ASan + UBSan, build-fuzz/): every corpus input, then a
# short run of each target (issue 15).
tests/fuzz/smoke.sh || status=1
exit "$status"
