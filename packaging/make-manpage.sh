#!/usr/bin/env bash
# Writes the man page PROGRAM.1.gz for loft or loft-cli with Debian's help2man, from the
# program's own --help and --version (so the page cannot drift from the program), plus
# packaging/man/PROGRAM.h2m (exit status, examples, files). For loft-cli every subcommand's
# --help is added as a section of its own, so the page lists every subcommand and flag.
#   packaging/make-manpage.sh PROGRAM_PATH OUTPUT.1.gz
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
program=$1
out=$2
name=$(basename "$program")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export QT_QPA_PLATFORM=offscreen

# roff: a backslash is \e, a line starting with . or ' is escaped.
roff() { sed -e 's/\\/\\e/g' -e "s/^\([.']\)/\\\\\&\1/"; }

cp "$here/man/$name.h2m" "$work/include.h2m"
if [ "$name" = loft-cli ]; then
  {
    echo "[COMMANDS]"
    "$program" --help | awk '/^Commands:/ { on = 1; next } on && /^  [a-z]/ { print $1 }' | while read -r cmd; do
      echo ".SS $cmd"
      echo ".nf"
      "$program" "$cmd" --help | roff
      echo ".fi"
    done
  } >>"$work/include.h2m"
fi
summary=$(sed -n 's/^# summary: //p' "$here/man/$name.h2m")
help2man --no-info --no-discard-stderr --section=1 --name="$summary" \
  --include="$work/include.h2m" --output="$work/$name.1" "$program"
gzip -9n <"$work/$name.1" >"$out"
