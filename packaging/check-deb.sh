#!/usr/bin/env bash
# Builds the Debian package from ./build and checks it as a user's machine would meet it:
# validates the desktop entry and the AppStream metainfo, installs the package with apt-get,
# runs the installed programs from /usr/bin on an installed example (version, a flight, a
# 100-run Monte Carlo, an offscreen screenshot), checks that they find their motor library under
# /usr/share/loft and not in the source tree, then removes the package and checks nothing is left.
#   packaging/check-deb.sh [BUILD_DIR]        (default: build, configured and built)
# Needs root (or sudo) for apt-get. Exit status: 0 all checks passed, 1 a check failed.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=$(cd "${1:-build}" && pwd)
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
work=$(mktemp -d)
installed=0
cleanup() {
  [ "$installed" -eq 1 ] && $SUDO apt-get remove -y -qq loft >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "check-deb: FAIL: $*" >&2; exit 1; }
step() { echo "check-deb: $*"; }

if dpkg-query -W -f='${Status}' loft 2>/dev/null | grep -q "install ok installed"; then
  fail "a package named loft is already installed; remove it first (apt-get remove loft)"
fi

step "building the package"
rm -f "$build_dir"/loft_*.deb
(cd "$build_dir" && cpack -G DEB >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log" >&2; fail "cpack -G DEB"; }
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build_dir/CMakeCache.txt")
deb="$build_dir/loft_${version}_amd64.deb"
[ -f "$deb" ] || fail "cpack did not write $(basename "$deb")"

step "checking its contents"
dpkg-deb -c "$deb" | awk '{ print $6 }' | sed 's|^\./|/|' >"$work/contents"
for f in /usr/bin/loft /usr/bin/loft-cli \
         /usr/share/applications/org.loft.Loft.desktop /usr/share/metainfo/org.loft.Loft.metainfo.xml \
         /usr/share/icons/hicolor/scalable/apps/org.loft.Loft.svg /usr/share/mime/packages/org.loft.Loft.xml \
         /usr/share/man/man1/loft.1.gz /usr/share/man/man1/loft-cli.1.gz /usr/share/doc/loft/copyright \
         /usr/share/loft/resources/examples/l2-dual-deploy.loft; do
  grep -qx "$f" "$work/contents" || fail "the package lacks $f"
done
motors=$(grep -c '^/usr/share/loft/resources/motors/.*\.\(eng\|rse\)$' "$work/contents" || true)
[ "$motors" -gt 0 ] || fail "the package holds no motor files"
if grep -q -e '/tests/' -e 'bench_' "$work/contents"; then fail "the package holds test or benchmark files"; fi

step "validating the desktop entry and the metainfo"
mkdir -p "$work/root" && dpkg-deb -x "$deb" "$work/root"
desktop-file-validate "$work/root/usr/share/applications/org.loft.Loft.desktop" || fail "desktop-file-validate"
appstreamcli validate --no-net "$work/root/usr/share/metainfo/org.loft.Loft.metainfo.xml" || fail "appstreamcli validate"
grep -q 'example\.\(org\|com\)' "$work/root/usr/share/metainfo/org.loft.Loft.metainfo.xml" && fail "metainfo has a placeholder URL"
for page in loft loft-cli; do
  man_text=$(zcat "$work/root/usr/share/man/man1/$page.1.gz")
  for section in '^\.SH NAME' '^\.SH SYNOPSIS' '^\.SH "EXIT STATUS"' '^\.SH EXAMPLES'; do
    echo "$man_text" | grep -q "$section" || fail "$page(1) has no ${section#^.SH } section"
  done
done
cli_man=$(zcat "$work/root/usr/share/man/man1/loft-cli.1.gz")
for cmd in $("$build_dir/app/cli/loft-cli" --help | awk '/^Commands:/ { on = 1; next } on && /^  [a-z]/ { print $1 }'); do
  echo "$cli_man" | grep -q "^\.SS $cmd\$" || fail "loft-cli(1) does not describe the subcommand $cmd"
done

step "installing it"
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "$deb" >"$work/apt.log" 2>&1 \
  || { cat "$work/apt.log" >&2; fail "apt-get install $(basename "$deb")"; }
installed=1

step "running the installed programs (from $work, away from the source tree)"
cd "$work"
example=/usr/share/loft/resources/examples/l2-dual-deploy.loft
[ "$(/usr/bin/loft-cli --version)" = "loft-cli $version" ] || fail "loft-cli --version does not say $version"
QT_QPA_PLATFORM=offscreen /usr/bin/loft --version | grep -q "$version" || fail "loft --version does not say $version"
/usr/bin/loft-cli simulate "$example" >flight.txt || fail "loft-cli simulate $example"
grep -qi apogee flight.txt || fail "the flight summary names no apogee"
/usr/bin/loft-cli montecarlo "$example" --runs 100 --json >mc.json || fail "loft-cli montecarlo --runs 100"
grep -q '"runs": *100' mc.json || fail "the Monte Carlo did not report 100 runs"
library=$(env -u LOFT_RESOURCES_DIR /usr/bin/loft-cli motor AeroTech:K550W --json 2>/dev/null \
  | sed -n 's/.*"source_file": *"\([^"]*\)".*/\1/p')
case "$(realpath -m "$library")" in
  /usr/share/loft/resources/motors/*) ;;
  *) fail "the installed loft-cli read its motor library from '$library', not /usr/share/loft" ;;
esac
QT_QPA_PLATFORM=offscreen /usr/bin/loft --screenshot shot.png "$example" --simulate || fail "loft --screenshot"
[ -s shot.png ] || fail "loft --screenshot wrote no image"

step "removing it"
$SUDO apt-get remove -y -qq loft >/dev/null 2>&1 || fail "apt-get remove loft"
installed=0
for f in /usr/bin/loft /usr/bin/loft-cli /usr/share/loft; do
  [ ! -e "$f" ] || fail "$f is still there after removal"
done
step "ok: $(basename "$deb") builds, validates, installs, runs from /usr/bin and removes cleanly"
