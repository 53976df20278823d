#!/usr/bin/env bash
# Installs the Debian packages, builds goldbridge and runs it on the bundled sample model
# (fixtures/crate: a QC with its SMDs and 8-bit BMP, made by fixtures/make_crate.py): prints
# what it holds, compiles it to out/demo/crate.mdl and converts that to out/demo/crate.glb.
# Usage: bash scripts/demo.sh   (from anywhere in the clone); output goes to out/demo/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
build="${GOLDBRIDGE_BUILD_DIR:-build}"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$build" --target goldbridge -j "$(nproc)"
mkdir -p out/demo
"$build/cli/goldbridge" info fixtures/crate/crate.qc
"$build/cli/goldbridge" compile fixtures/crate/crate.qc -o out/demo/crate.mdl
"$build/cli/goldbridge" info out/demo/crate.mdl
"$build/cli/goldbridge" convert out/demo/crate.mdl out/demo/crate.glb
echo "wrote out/demo/crate.glb"
