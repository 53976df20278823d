#!/usr/bin/env bash
# Conversion and decompile timings against other tools (see README.md for the figures).
#
#   bench/convert/run.sh GOLDBRIDGE [MDLDEC] [MODEL.mdl]
#
#   GOLDBRIDGE  the built goldbridge executable (e.g. build/bin/goldbridge)
#   MDLDEC      Xash3D's mdldec (FWGS/xash3d-fwgs utils/mdldec), built elsewhere; this script
#               never builds it. Also taken from $MDLDEC. Absent: part (b) is skipped.
#               activities.txt must sit beside it (or in $MDLDEC_ACT_PATH).
#   MODEL.mdl   default: the largest GoldSrc model of the shared corpus
#               (mdl/ns/player/soldier/soldier.mdl).
#
# Environment: ASSIMP (default: assimp from PATH; Debian package assimp-utils, which
# scripts/install-deps.sh leaves out: no build step or test uses it), RUNS (default 20), WARMUP (default 3),
# CORPUS (default: ../shared/corpus beside the project), OUT (results folder, default: a new
# temporary folder; hyperfine JSON and Markdown tables are left there), PIPELINE (the
# convert_pipeline bench executable, built with GOLDBRIDGE_BENCH=ON: timed too when given).
#
# (a) `goldbridge convert MODEL X.glb` against `assimp info MODEL` (import + assimp's default
#     post-processing + printing) and `assimp info -r MODEL` (raw import alone).
#     Goal: ours / assimp <= 1.0. `goldbridge --help` is timed too: the start-up part of
#     every goldbridge run (dynamic loading and the libraries' static initialisers). Each
#     conversion writes a new file; the last command times writing over the previous one.
# (b) `goldbridge decompile MODEL DIR` against `mdldec MODEL DIR`, both into an emptied folder.
#     Goal: ours / mdldec <= 0.5.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"

if [[ $# -lt 1 ]]; then
  sed -n '2,24p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  exit 2
fi
goldbridge="$(realpath "$1")"
mdldec="${2:-${MDLDEC:-}}"
corpus="${CORPUS:-$root/../shared/corpus}"
model="$(realpath "${3:-$corpus/mdl/ns/player/soldier/soldier.mdl}")"
assimp="${ASSIMP:-$(command -v assimp || true)}"
pipeline="${PIPELINE:-}"
[[ -z "$pipeline" ]] || pipeline="$(realpath "$pipeline")"
runs="${RUNS:-20}"
warmup="${WARMUP:-3}"
out="${OUT:-$(mktemp -d /tmp/goldbridge-bench-convert.XXXXXX)}"
mkdir -p "$out"

command -v hyperfine >/dev/null || { echo "hyperfine is required" >&2; exit 1; }
[[ -x "$goldbridge" ]] || { echo "not an executable: $goldbridge" >&2; exit 1; }
[[ -f "$model" ]] || { echo "no such model: $model" >&2; exit 1; }

mean() { jq -r ".results[$2].mean" "$1"; }
cpu() { jq -r ".results[$2] | .user + .system" "$1"; } # CPU seconds (user + sys) per run
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", a / b }'; }
ms() { awk -v a="$1" 'BEGIN { printf "%.1f ms", a * 1000 }'; }

echo "model: $model ($(stat -c %s "$model") bytes)"
echo "results: $out"
echo "cpu: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"

# (a) conversion vs assimp's import.
echo
echo "== (a) goldbridge convert vs assimp info   load: $(uptime | sed 's/.*load average: //')"
if [[ -z "$assimp" ]]; then
  echo "assimp not found (Debian assimp-utils): skipping (a)"
else
  # Every conversion writes a new file, as (b) writes into an emptied folder. The last
  # command times replacing the output of the run before, as a user re-running a conversion
  # does (write_file_atomic moves the old file aside first: renaming over it made ext4's
  # auto_da_alloc write the new data out during the rename, ~10 ms for soldier's .glb).
  commands=(-n "goldbridge convert" --prepare "rm -f '$out/model.glb'"
    "'$goldbridge' convert '$model' '$out/model.glb'"
    -n "assimp info" --prepare true "'$assimp' info '$model'"
    -n "assimp info -r" --prepare true "'$assimp' info '$model' -r"
    -n "goldbridge --help" --prepare true "'$goldbridge' --help")
  if [[ -n "$pipeline" ]]; then
    commands+=(-n "convert_pipeline" --prepare "rm -f '$out/pipeline.glb'"
      "'$pipeline' '$model' '$out/pipeline.glb'")
  fi
  commands+=(-n "goldbridge convert (over the last output)" --prepare true
    "'$goldbridge' convert '$model' '$out/model.glb'")
  hyperfine --warmup "$warmup" --runs "$runs" --export-json "$out/convert.json" \
    --export-markdown "$out/convert.md" "${commands[@]}"
  ours="$(mean "$out/convert.json" 0)"
  info="$(mean "$out/convert.json" 1)"
  raw="$(mean "$out/convert.json" 2)"
  echo "wall: goldbridge convert $(ms "$ours"); assimp info $(ms "$info");" \
    "assimp info -r $(ms "$raw")"
  echo "cpu:  goldbridge convert $(ms "$(cpu "$out/convert.json" 0)");" \
    "assimp info $(ms "$(cpu "$out/convert.json" 1)"); assimp info -r $(ms "$(cpu "$out/convert.json" 2)")"
  echo "ratio ours / assimp info    = $(ratio "$ours" "$info") wall," \
    "$(ratio "$(cpu "$out/convert.json" 0)" "$(cpu "$out/convert.json" 1)") cpu  (goal <= 1.0)"
  echo "ratio ours / assimp info -r = $(ratio "$ours" "$raw") wall," \
    "$(ratio "$(cpu "$out/convert.json" 0)" "$(cpu "$out/convert.json" 2)") cpu  (goal <= 1.0)"
  echo "startup alone (goldbridge --help: dynamic loading, static initialisers):" \
    "$(ms "$(mean "$out/convert.json" 3)") wall, $(ms "$(cpu "$out/convert.json" 3)") cpu"
  last=$((${#commands[@]} / 5 - 1)) # five words per command
  echo "goldbridge convert over the last output: $(ms "$(mean "$out/convert.json" "$last")")" \
    "wall, $(ms "$(cpu "$out/convert.json" "$last")") cpu; / assimp info =" \
    "$(ratio "$(mean "$out/convert.json" "$last")" "$info") wall," \
    "$(ratio "$(cpu "$out/convert.json" "$last")" "$(cpu "$out/convert.json" 1)") cpu"
  if [[ -n "$pipeline" ]]; then
    echo "convert_pipeline (the same conversion without the command's start-up):" \
      "$(ms "$(mean "$out/convert.json" 4)") wall, $(ms "$(cpu "$out/convert.json" 4)") cpu;" \
      "/ assimp info = $(ratio "$(mean "$out/convert.json" 4)" "$info") wall," \
      "$(ratio "$(cpu "$out/convert.json" 4)" "$(cpu "$out/convert.json" 1)") cpu"
  fi
fi

# (b) decompile vs mdldec.
echo
echo "== (b) goldbridge decompile vs mdldec   load: $(uptime | sed 's/.*load average: //')"
if [[ -z "$mdldec" || ! -x "$mdldec" ]]; then
  echo "mdldec not given (argument 2 or \$MDLDEC): skipping (b)"
else
  mdldec="$(realpath "$mdldec")"
  if [[ -z "${MDLDEC_ACT_PATH:-}" && -f "$(dirname "$mdldec")/activities.txt" ]]; then
    export MDLDEC_ACT_PATH="$(dirname "$mdldec")/"
  fi
  ours_dir="$out/decompile-goldbridge"
  theirs_dir="$out/decompile-mdldec"
  hyperfine --warmup "$warmup" --runs "$runs" --export-json "$out/decompile.json" \
    --export-markdown "$out/decompile.md" \
    -n "goldbridge decompile" --prepare "rm -rf '$ours_dir' && mkdir -p '$ours_dir'" \
    "'$goldbridge' decompile '$model' '$ours_dir'" \
    -n "mdldec" --prepare "rm -rf '$theirs_dir' && mkdir -p '$theirs_dir'" \
    "'$mdldec' '$model' '$theirs_dir'"
  ours="$(mean "$out/decompile.json" 0)"
  theirs="$(mean "$out/decompile.json" 1)"
  echo "wall: goldbridge decompile $(ms "$ours") ($(ls "$ours_dir" | wc -l) files," \
    "$(du -sk "$ours_dir" | cut -f1) KiB); mdldec $(ms "$theirs") ($(ls "$theirs_dir" | wc -l)" \
    "files, $(du -sk "$theirs_dir" | cut -f1) KiB)"
  echo "cpu:  goldbridge decompile $(ms "$(cpu "$out/decompile.json" 0)");" \
    "mdldec $(ms "$(cpu "$out/decompile.json" 1)")"
  echo "ratio ours / mdldec = $(ratio "$ours" "$theirs") wall," \
    "$(ratio "$(cpu "$out/decompile.json" 0)" "$(cpu "$out/decompile.json" 1)") cpu  (goal <= 0.5)"
fi
echo
echo "load at the end: $(uptime | sed 's/.*load average: //')"
