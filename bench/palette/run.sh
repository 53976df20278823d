#!/usr/bin/env bash
# Palette PSNR and time against pngquant (issue #5; figures in README.md).
#
#   bench/palette/run.sh PALETTE_BENCH [RUNS]
#
#   PALETTE_BENCH  the built bench (e.g. build/bin/palette_bench, configured with
#                  -DGOLDBRIDGE_BENCH=ON)
#   RUNS           timing runs per image, the best is kept (default 3)
#
# Environment: CORPUS (default: ../shared/corpus beside the project), OUT (scratch folder for
# the PNGs handed to pngquant, default: a new temporary folder, removed afterwards).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
if [[ $# -lt 1 ]]; then
  sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  exit 2
fi
bench="$(realpath "$1")"
runs="${2:-3}"
corpus="${CORPUS:-$root/../shared/corpus}"
command -v pngquant >/dev/null || { echo "pngquant is required" >&2; exit 1; }
[[ -x "$bench" ]] || { echo "not an executable: $bench" >&2; exit 1; }
if [[ -n "${OUT:-}" ]]; then
  out="$OUT"
else
  out="$(mktemp -d /tmp/goldbridge-bench-palette.XXXXXX)"
  trap 'rm -rf "$out"' EXIT
fi

echo "date: $(date -u '+%Y-%m-%d %H:%M UTC'); load: $(cut -d' ' -f1-3 /proc/loadavg); cores: $(nproc)"
echo "pngquant $(pngquant --version)"
nice -n 10 "$bench" "$corpus" "$out" "$runs"
