#!/usr/bin/env bash
# Batch throughput: `goldbridge batch` over 50+ corpus models (symlinked copies in a temporary
# folder), at -j1 and -j2 (override with JOBS="1 2 4"), --force so that every run converts
# everything. Prints files/s, the speed-up over -j1, peak resident memory (/usr/bin/time -v)
# and the machine's load, plus a control (two -j1 processes at once) that shows how many cores
# were really free: other work on the machine skews the figures.
#
#   bench/batch/run.sh [goldbridge binary] [copies of corpus/mdl] [--to kind]
#   GOLDBRIDGE_CORPUS=... overrides ../shared/corpus; QC=1 adds one copy of hl-sources;
#   MODERN=1 adds the corpus glTF/FBX/OBJ samples and fixtures/blender (with --to mdl: the
#   whole glTF/FBX/OBJ -> Half-Life pipeline).
set -euo pipefail

root="$(cd "$(dirname "$0")/../.." && pwd)"
gb="${1:-$root/build-batch/bin/goldbridge}"
copies="${2:-3}"
to="${3:-glb}"
corpus="${GOLDBRIDGE_CORPUS:-$root/../shared/corpus}"
jobs_list="${JOBS:-1 2}"
work="$(mktemp -d /tmp/gb-batch-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT

# Copies are folder symlinks: the batch follows them, and companions stay beside their models.
mkdir -p "$work/in"
for i in $(seq -w 1 "$copies"); do ln -s "$corpus/mdl" "$work/in/mdl_$i"; done
if [ "${QC:-0}" = 1 ]; then ln -s "$corpus/hl-sources" "$work/in/hl-sources"; fi
if [ "${MODERN:-0}" = 1 ]; then
  for kind in gltf fbx obj; do ln -s "$corpus/$kind" "$work/in/$kind"; done
  ln -s "$root/fixtures/blender" "$work/in/blender"
fi

echo "load before: $(uptime)"
base=""
for j in $jobs_list; do
  /usr/bin/time -v -o "$work/time_$j" "$gb" batch "$work/in" "$work/out_$j" --to "$to" \
    -j "$j" --force --quiet --report "$work/report_$j.json" 2>/dev/null || true
  python3 - "$work/report_$j.json" "$work/time_$j" "$j" "$base" <<'PY'
import json, re, sys
report = json.load(open(sys.argv[1]))
timing = open(sys.argv[2]).read()
wall = report["seconds"]
peak_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", timing).group(1))
cpu = re.search(r"Percent of CPU this job got: (\d+)%", timing).group(1)
longest = max(f["seconds"] for f in report["files"])
t = report["totals"]
done = t["converted"] + t["failed"]
rate = done / wall if wall > 0 else 0.0
line = (f"-j{sys.argv[3]}: {done} files ({t['converted']} converted, {t['failed']} failed, "
        f"{t['skipped']} skipped) in {wall:.2f} s = {rate:.2f} files/s, peak RSS {peak_kb / 1024:.1f} MiB, "
        f"CPU {cpu}% (longest file {longest:.2f} s)")
if sys.argv[4]:
    line += f", speed-up {float(sys.argv[4]) / wall:.2f}x over -j1"
print(line)
open(sys.argv[1] + ".wall", "w").write(str(wall))
PY
  if [ -z "$base" ]; then base="$(cat "$work/report_$j.json.wall")"; fi
done
# Control: two independent -j1 processes at once. Their wall time over one -j1 run says how
# many cores the machine really had free (about 1.0 with two idle cores, 2.0 with one).
start=$(date +%s.%N)
"$gb" batch "$work/in" "$work/control_a" --to "$to" -j1 --quiet >/dev/null 2>&1 &
"$gb" batch "$work/in" "$work/control_b" --to "$to" -j1 --quiet >/dev/null 2>&1 || true
wait || true
end=$(date +%s.%N)
python3 -c "import sys; t = float(sys.argv[2]) - float(sys.argv[1]); \
print(f'control: two -j1 processes at once took {t:.2f} s = {t / float(sys.argv[3]):.2f}x one -j1 run')" \
  "$start" "$end" "$base"
echo "load after:  $(uptime)"
# Every -j writes the same bytes.
first=""
for j in $jobs_list; do
  if [ -z "$first" ]; then first="$j"; continue; fi
  if diff -r "$work/out_$first" "$work/out_$j" >/dev/null; then
    echo "outputs -j$first and -j$j: identical"
  else
    echo "outputs -j$first and -j$j: DIFFER"
  fi
done
