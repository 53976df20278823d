#!/usr/bin/env bash
# The sanitizer job of CI (issue #7): builds the command, the malformed-input suite and the
# libFuzzer targets with clang, AddressSanitizer and UndefinedBehaviorSanitizer; runs the suite
# against the sanitized command, then each fuzz target for a fixed time on seeds from the
# corpus. Any failure, sanitizer report, crash, leak or hang fails the job.
#   GOLDBRIDGE_CORPUS       the shared corpus (default ../shared/corpus; relative = from the root)
#   GOLDBRIDGE_FUZZ_SECONDS time per fuzz target (default 20)
#   GOLDBRIDGE_SANITIZE_BUILD_DIR  build folder (default build-sanitize)
#   GOLDBRIDGE_FUZZ_REPLAY  fuzz targets that only replay their seeds (-runs=0; default none)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="${GOLDBRIDGE_SANITIZE_BUILD_DIR:-build-sanitize}"
corpus="${GOLDBRIDGE_CORPUS:-../shared/corpus}"
seconds="${GOLDBRIDGE_FUZZ_SECONDS:-20}"

# -O1 -g1: what the sanitizers need for useful reports (line tables, frames), at about half
# the compile time of -O2 -g, which keeps the whole of CI well under 30 minutes.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DGOLDBRIDGE_FUZZ=ON -DGOLDBRIDGE_TESTS=ON -DGOLDBRIDGE_BENCH=OFF
cmake --build "$build" -j "$(nproc)" --target goldbridge test_malformed test_malformed_text \
  goldbridge_fuzz_targets

# A sanitizer report ends the process with an error instead of a message nobody reads.
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export GOLDBRIDGE_CORPUS="$corpus"
GOLDBRIDGE_CLI="$root/$build/bin/goldbridge" "$build/bin/test_malformed"
GOLDBRIDGE_CLI="$root/$build/bin/goldbridge" "$build/bin/test_malformed_text"

seeds="$build/fuzz-seeds"
bash fuzz/make_seeds.sh "$corpus" "$seeds" >/dev/null
rm -rf "$build/fuzz-work" "$build/fuzz-findings"
mkdir -p "$build/fuzz-findings"
# Targets named here only replay their seeds (-runs=0: every seed once, no mutation).
replay=" ${GOLDBRIDGE_FUZZ_REPLAY-} "
for target in "$build"/bin/fuzz_*; do
  name="${target##*/fuzz_}"
  mkdir -p "$build/fuzz-work/$name"
  if [[ "$replay" == *" $name "* ]]; then
    mode=(-runs=0)
    echo "fuzz_$name: replaying $(find "$seeds/$name" -type f | wc -l) seeds"
  else
    mode=(-max_total_time="$seconds" "$build/fuzz-work/$name")
    echo "fuzz_$name: $seconds s on $(find "$seeds/$name" -type f | wc -l) seeds"
  fi
  # New units go to fuzz-work (the first folder); -timeout makes a hang a finding. The final
  # stats line is kept, the rest of libFuzzer's progress is not.
  # Leaks inside Debian's libassimp (what it built before a parse error, zlib states of its
  # FBX reader) are suppressed for fuzz_assimp by fuzz/libassimp.supp; ours are still found.
  lsan="${LSAN_OPTIONS:-}"
  [ "$name" != assimp ] || lsan="suppressions=$root/fuzz/libassimp.supp"
  if ! LSAN_OPTIONS="$lsan" \
      "$target" "${mode[@]}" -timeout=60 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$build/fuzz-findings/$name-" "$seeds/$name" \
      >"$build/fuzz-work/$name.log" 2>&1; then
    tail -n 60 "$build/fuzz-work/$name.log"
    echo "fuzz_$name found a crash: $(ls "$build/fuzz-findings")" >&2
    exit 1
  fi
  grep -E '^#[0-9]+.*DONE|stat::number_of_executed_units' "$build/fuzz-work/$name.log" || true
done
