#!/usr/bin/env bash
# Render speed against conversion (issue #13): a ~1,000-triangle model drawn at 512x512.
#
#   bench/render/run.sh [BUILD_DIR]      (default: build)
#
# (a) render_model: one picture in-process (pose, framing over the sequence, rasterizing,
#     PNG), median of RUNS (default 20).
# (b) farm-bench medians of whole commands: `goldbridge render MODEL.mdl X.png` against
#     `goldbridge convert SOURCE.glb X.mdl` (the conversion that made the model), and
#     `goldbridge render SOURCE.glb X.png` (which converts first, then draws).
# (c) farm-bench: `batch --to glb` over the corpus .mdl files with and without --previews.
# The model is fixtures/blender/character.glb (1340 triangles once converted).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
gb="$build/bin/goldbridge"
corpus="${GOLDBRIDGE_CORPUS:-$root/../shared/corpus}"
work="$(mktemp -d /tmp/gb-render-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
source="$root/fixtures/blender/character.glb"

"$gb" convert "$source" "$work/character.mdl" >/dev/null 2>&1
echo "(a) renderer alone"
"$build/bench/render/render_model" "$work/character.mdl" "$work/a.png" "${RUNS:-20}" 512

echo "(b) render of the .mdl vs the conversion that made it"
farm-bench -n "${RUNS:-10}" --vs "$gb convert $source $work/again.mdl" -- \
  "$gb" render -q "$work/character.mdl" "$work/b.png"
echo "    render of the .glb (converts, then draws)"
farm-bench -n "${RUNS:-10}" -- "$gb" render -q "$source" "$work/c.png"

echo "(c) batch --to glb over corpus/mdl, with and without --previews"
# (The corpus holds files batch refuses, so both exit 1.)
farm-bench -n 5 --timeout 600 --vs "$gb batch -q -j 2 --force --to glb $corpus/mdl $work/without" \
  -- "$gb" batch -q -j 2 --force --to glb --previews "$corpus/mdl" "$work/with"
