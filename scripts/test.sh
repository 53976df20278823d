#!/usr/bin/env bash
# Installs the Debian packages, builds everything with warnings as errors, and runs the whole
# test suite (CTest). Usage: bash scripts/test.sh   (from anywhere in the clone)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
build="${GOLDBRIDGE_BUILD_DIR:-build}"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGOLDBRIDGE_WERROR=ON
cmake --build "$build" -j "$(nproc)"
# Twice as many tests as cores, in random order: tests that share a path or depend on order
# show up here, not in a landing.
ctest --test-dir "$build" --output-on-failure --schedule-random -j "$((2 * $(nproc)))"
