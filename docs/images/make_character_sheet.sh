#!/usr/bin/env bash
# Writes docs/images/character_sheet.png, the contact sheet the README shows: `goldbridge render
# --sheet` of the bundled Blender fixture (fixtures/blender/character.glb: idle and walk).
# The bytes are the same on every run (the renderer is deterministic).
#
#   docs/images/make_character_sheet.sh [goldbridge binary]   (default: the build tree's)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
gb="${1:-}"
if [ -z "$gb" ]; then
  for candidate in "$root/build/bin/goldbridge"; do
    if [ -x "$candidate" ]; then gb="$candidate"; break; fi
  done
fi
if [ -z "$gb" ]; then
  echo "make_character_sheet.sh: no goldbridge binary found; build it or pass its path" >&2
  exit 1
fi
"$gb" render -q "$root/fixtures/blender/character.glb" \
  --sheet "$root/docs/images/character_sheet.png"
echo "wrote docs/images/character_sheet.png"
