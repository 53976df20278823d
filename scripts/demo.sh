#!/usr/bin/env bash
# Installs the Debian packages, builds goldbridge and runs its main job on the bundled Blender
# character (fixtures/blender/character.glb, made by fixtures/blender/make_fixtures.py: a
# skinned, textured humanoid with a walk and an idle): prints what it holds, converts it into a
# game-ready Half-Life model out/demo/character.mdl (rigid rebinding with helper bones, 8-bit
# power-of-two texture, one sequence per animation), prints what that model holds, and writes
# the same conversion as an editable QC project (out/demo/character_qc/) that it compiles again.
# Usage: bash scripts/demo.sh   (from anywhere in the clone); output goes to out/demo/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
build="${GOLDBRIDGE_BUILD_DIR:-build}"
# -g1 (line tables: backtraces name file and line) instead of -g: full debug info doubles the
# compile time of the JSON-heavy files (exporters/gltf/gltf_writer.cpp 13.6 s -> 7.3 s of CPU,
# issue #16); a build to debug in is configured without this.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
cmake --build "$build" --target goldbridge -j "$(nproc)"
gb="$build/bin/goldbridge"
mkdir -p out/demo
"$gb" info fixtures/blender/character.glb
"$gb" convert fixtures/blender/character.glb out/demo/character.mdl
"$gb" info out/demo/character.mdl
"$gb" convert fixtures/blender/character.glb out/demo/character_qc --to qc
"$gb" compile out/demo/character_qc/character.qc -o out/demo/character_from_qc.mdl
echo "wrote out/demo/character.mdl, out/demo/character_qc/ and out/demo/character_from_qc.mdl"
