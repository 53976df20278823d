#!/usr/bin/env bash
# Installs the Debian packages, builds everything with warnings as errors, and runs the whole
# test suite (CTest). Usage: bash scripts/test.sh   (from anywhere in the clone)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
build="${GOLDBRIDGE_BUILD_DIR:-build}"
# -g1 (line tables: backtraces name file and line) instead of -g: full debug info doubles the
# compile time of the JSON-heavy files (exporters/gltf/gltf_writer.cpp 13.6 s -> 7.3 s of CPU,
# issue #16); a build to debug in is configured without this.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DGOLDBRIDGE_WERROR=ON
cmake --build "$build" -j "$(nproc)"
# Twice as many tests as cores, in random order: tests that share a path or depend on order
# show up here, not in a landing.
ctest --test-dir "$build" --output-on-failure --schedule-random -j "$((2 * $(nproc)))"
