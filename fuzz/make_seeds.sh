#!/usr/bin/env bash
# Seed folders for the fuzz targets, copied from the shared corpus into OUT (outside the
# project: corpus files are never committed). Usage: bash fuzz/make_seeds.sh CORPUS OUT
#   OUT/smd  *.smd up to 120 KiB (bigger ones only slow every execution down)
#   OUT/bmp  *.bmp        OUT/qc  *.qc *.qci
#   OUT/gltf *.glb, and *.gltf with their external buffers and images embedded as data: URIs
#            (fuzz_gltf reads from memory only)
#   OUT/mdl  every *.mdl alone, plus each model with its companions joined by "IDSPLIT!"
#            (main, nameT.mdl, name01.mdl...: the layout fuzz_mdl.cpp splits)
#   OUT/assimp  *.obj *.fbx up to 1 MiB
set -euo pipefail
corpus="$1"
out="$2"
[ -d "$corpus" ] || { echo "make_seeds.sh: $corpus is not a folder" >&2; exit 1; }
rm -rf "$out"
mkdir -p "$out"/{smd,bmp,qc,gltf,mdl,assimp}

# copy KIND MAX_BYTES PATTERN...: each match under a name made from its corpus path.
copy() {
  local kind="$1" max="$2"
  shift 2
  local args=() p
  for p in "$@"; do args+=(-o -iname "$p"); done
  find "$corpus" -type f -size "-$((max + 1))c" \( "${args[@]:1}" \) -print0 |
    while IFS= read -r -d '' file; do
      cp "$file" "$out/$kind/$(printf '%s' "${file#"$corpus"/}" | tr '/ ' '__')"
    done
}

copy smd 122880 '*.smd'
copy bmp 4194304 '*.bmp'
copy qc 1048576 '*.qc' '*.qci'
copy gltf 4194304 '*.glb'
find "$corpus" -type f -iname '*.gltf' -print0 | while IFS= read -r -d '' file; do
  python3 - "$file" "$out/gltf/$(printf '%s' "${file#"$corpus"/}" | tr '/ ' '__')" <<'PY'
import base64, json, os, sys
source, target = sys.argv[1], sys.argv[2]
doc = json.load(open(source, encoding="utf-8"))
for item in doc.get("buffers", []) + doc.get("images", []):
    uri = item.get("uri", "")
    path = os.path.join(os.path.dirname(source), uri)
    if uri and not uri.startswith("data:") and os.path.isfile(path):
        data = base64.b64encode(open(path, "rb").read()).decode()
        item["uri"] = "data:application/octet-stream;base64," + data
json.dump(doc, open(target, "w", encoding="utf-8"))
PY
done
copy mdl 4194304 '*.mdl'
copy assimp 1048576 '*.obj' '*.fbx'

# Models with companions: texture file (any case of "t") and sequence groups beside them.
find "$corpus" -type f -iname '*.mdl' -print0 | while IFS= read -r -d '' main; do
  stem="${main%.*}"
  textures="$(find "$(dirname "$main")" -maxdepth 1 -iname "$(basename "$stem")t.mdl" | head -n 1)"
  groups=("$stem"0[1-9].mdl)
  [ -e "${groups[0]}" ] || groups=()
  [ -n "$textures" ] || [ "${#groups[@]}" -gt 0 ] || continue
  joined="$out/mdl/set_$(printf '%s' "${main#"$corpus"/}" | tr '/ ' '__')"
  {
    cat "$main"
    printf 'IDSPLIT!'
    [ -z "$textures" ] || cat "$textures"
    for g in "${groups[@]}"; do printf 'IDSPLIT!'; cat "$g"; done
  } >"$joined"
done

for kind in smd bmp qc gltf mdl assimp; do
  echo "seeds $kind: $(find "$out/$kind" -type f | wc -l) files"
done
chmod -R u+w "$out"
