#!/usr/bin/env bash
# Writes goldbridge(1) from the command's own --help texts, so the man page says what the
# program does and never drifts from it. The build runs it (cli/CMakeLists.txt); installed as
# share/man/man1/goldbridge.1. Usage: make-man.sh GOLDBRIDGE OUT.1
set -euo pipefail
gb="$1"
out="$2"
# Usage lines name argv[0]: the man page says "goldbridge", not the build path.
run() { (exec -a goldbridge "$gb" "$@"); }
mkdir -p "$(dirname "$out")"
# roff: a leading '.' or "'" would be a request, a backslash an escape.
escape() { sed -e 's/\\/\\e/g' -e "s/^[.']/\\\\\\&&/"; }
version="$(run --version | head -n 1)"
{
  echo ".TH GOLDBRIDGE 1 \"\" \"${version}\" \"User Commands\""
  echo ".SH NAME"
  echo "goldbridge \\- bridge glTF/OBJ/FBX and the Half-Life (GoldSrc) model pipeline"
  echo ".SH SYNOPSIS"
  echo ".B goldbridge"
  echo "COMMAND [OPTIONS] ..."
  echo ".SH DESCRIPTION"
  echo ".nf"
  run --help | escape
  echo ".fi"
  echo ".SH COMMANDS"
  # Every command the top-level help lists, so a new one is in the page without an edit here.
  for command in $(run --help | sed -n '/^Subcommands:/,$s/^  \([a-z][a-z0-9_-]*\) .*/\1/p'); do
    echo ".SS $command"
    echo ".nf"
    run "$command" --help | escape
    echo ".fi"
  done
  echo ".SH EXIT STATUS"
  echo "0 success, 1 failure (the message names the file and the line or byte offset), 2 bad usage."
  echo ".SH VERSION"
  echo ".nf"
  run --version | escape
  echo ".fi"
  echo ".SH SEE ALSO"
  echo "/usr/share/doc/goldbridge/README.md"
} >"$out.tmp"
mv "$out.tmp" "$out"
