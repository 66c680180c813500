#!/usr/bin/env bash
# The install guard: every system file the build read must come from a Debian package that
# packaging/deps.sh installs, directly or through its Depends (recommends do not count: deps.sh
# installs with --no-install-recommends). A green CI on a machine that happens to have an extra
# package proves nothing about a bare Debian 12; this check does.
#
#   packaging/check-deps.sh [--deps FILE] [BUILD_DIR]      (defaults: packaging/deps.sh, build)
#
# What "read" means, after configure and build of BUILD_DIR:
#   - every file CMake's configure read (CMAKE_MAKEFILE_DEPENDS in CMakeFiles/Makefile.cmake:
#     the package configs, their dependencies' configs, the modules they include);
#   - every header in the compiler's dependency files (*.o.d);
#   - every library named on a link line (link.txt), with -lNAME resolved as the linker does.
# Files under the source or build tree are the project's own and are skipped.
# Exit status: 0 all covered; 1 a file comes from a package deps.sh does not bring in (named),
# or from no package at all; 2 usage (no build, unreadable deps file).
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$(pwd)

deps_file=packaging/deps.sh
build_dir=build
while [ $# -gt 0 ]; do
  case "$1" in
    --deps) deps_file=$2; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) build_dir=$1; shift ;;
  esac
done
[ -r "$deps_file" ] || { echo "check-deps: cannot read $deps_file" >&2; exit 2; }
[ -f "$build_dir/CMakeFiles/Makefile.cmake" ] || {
  echo "check-deps: $build_dir is not a configured build (run packaging/build.sh)" >&2; exit 2; }
build_dir=$(cd "$build_dir" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# 1. The packages deps.sh names: the words of its packages=( ... ) array.
sed -n '/^packages=(/,/)/p' "$deps_file" | sed 's/packages=(//; s/)//; s/#.*//' | tr -s ' \t' '\n' \
  | sed '/^$/d' >"$work/named"
[ -s "$work/named" ] || { echo "check-deps: no packages=( ... ) list in $deps_file" >&2; exit 2; }

# 2. What they bring in: the closure over Depends and Pre-Depends. A virtual package (<name>)
#    counts through whichever provider is installed, since that is the one the build saw.
apt-cache depends --recurse --no-recommends --no-suggests --no-conflicts --no-breaks \
  --no-replaces --no-enhances $(cat "$work/named") 2>/dev/null \
  | awk '/^[^ ]/ { gsub(/[<>]/, ""); print }' | sed 's/:any$//' | sort -u >"$work/allowed"
cat "$work/named" >>"$work/allowed"
sort -u -o "$work/allowed" "$work/allowed"

# 3. The system files the build read.
{
  sed -n '/set(CMAKE_MAKEFILE_DEPENDS/,/)/p' "$build_dir/CMakeFiles/Makefile.cmake" \
    | grep -o '"/[^"]*"' | tr -d '"'
  find "$build_dir" -name '*.o.d' -print0 | xargs -0 -r cat | tr -s ' \\' '\n\n' | { grep '^/' || true; } | sed 's/:$//'
  find "$build_dir" -name link.txt -print0 | xargs -0 -r cat | tr ' ' '\n' | { grep -E '^/[^ ]+\.(so|a)(\.[0-9.]+)?$' || true; }
  find "$build_dir" -name link.txt -print0 | xargs -0 -r cat | tr ' ' '\n' | { grep -E '^-l[A-Za-z0-9_+.-]+$' || true; } \
    | sort -u | while read -r flag; do
        lib=$(${CXX:-c++} -print-file-name="lib${flag#-l}.so")
        [ "$lib" = "lib${flag#-l}.so" ] && lib=$(${CXX:-c++} -print-file-name="lib${flag#-l}.a")
        case "$lib" in /*) echo "$lib" ;; esac
      done
} | grep -v -e "^$source_dir/" -e "^$build_dir/" | sort -u >"$work/read"

# 4. Owner of each file, from dpkg's file lists (one pass, not one dpkg -S per file). Merged /usr:
#    a package may list /lib/x86_64-linux-gnu/libz.so.1 for what the build saw as /usr/lib/...,
#    and a symlink's target may be listed where the link is not; each name is tried.
awk '{ p = FILENAME; sub(/.*\//, "", p); sub(/\.list$/, "", p); sub(/:.*/, "", p); print $0 "\t" p }' \
  /var/lib/dpkg/info/*.list >"$work/owners"
xargs -d '\n' -r realpath -m -- <"$work/read" | paste "$work/read" - \
  | awk -F'\t' 'function alias(p) { return substr(p, 1, 5) == "/usr/" ? substr(p, 5) : "/usr" p }
                { f = $1; r = $2; n = split(f " " r " " alias(f) " " alias(r), names, " ")
                  for (i = 1; i <= n; i++) print f "\t" names[i] }' >"$work/candidates"
awk -F'\t' 'NR == FNR { owner[$1] = $2; next }
            { if (($2 in owner) && !($1 in found)) found[$1] = owner[$2]; seen[$1] = 1 }
            END { for (f in seen) print f "\t" ((f in found) ? found[f] : "-") }' \
  "$work/owners" "$work/candidates" | sort >"$work/owned"

# 5. Verdict.
awk -F'\t' 'NR == FNR { ok[$1] = 1; next }
            $2 == "-" { orphan[++n] = $1; next }
            !($2 in ok) { files[$2] = files[$2] ? files[$2] : $1; count[$2]++ }
            END {
              bad = 0
              for (p in files) { printf "check-deps: missing package %s: the build read %s%s\n", p, files[p],
                                 (count[p] > 1 ? " and " (count[p] - 1) " more of its files" : ""); bad = 1 }
              for (i = 1; i <= n; i++) { printf "check-deps: %s belongs to no Debian package\n", orphan[i]; bad = 1 }
              exit bad
            }' "$work/allowed" "$work/owned" && status=0 || status=$?
total=$(wc -l <"$work/read")
if [ "$status" -eq 0 ]; then
  echo "check-deps: all $total system files the build read come from packages $deps_file installs"
else
  echo "check-deps: add the package(s) above to $deps_file (checked $total system files)" >&2
fi
exit "$status"
