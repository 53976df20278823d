#!/usr/bin/env bash
# Installs every Debian 12 package goldbridge needs to build and test, and nothing else (each
# one is included or run by the build, a test or a CI script). Idempotent: apt-get skips what
# is already installed, and the package lists are refreshed only when they are missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang clang-format
  libtinygltf-dev libglm-dev libopenimageio-dev libassimp-dev
  libgtest-dev libcli11-dev nlohmann-json3-dev
  libpng-dev zlib1g-dev libimagequant-dev libmeshoptimizer-dev
  dpkg-dev # scripts/make-deb.sh and its test: dpkg-shlibdeps, dpkg-deb
  blender python3-numpy # tests/blender_import: Blender must open every glTF we write
  chromium # tests/render: batch --previews' index.html opened headless
  libclang-rt-14-dev # ASan, UBSan and libFuzzer runtimes (scripts/sanitize.sh): clang only recommends it
)

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if [ "${#missing[@]}" -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  if [ -z "$(ls -A /var/lib/apt/lists 2>/dev/null | grep -v lock)" ] || [ "${GOLDBRIDGE_APT_UPDATE:-1}" = 1 ]; then
    "${sudo_cmd[@]}" apt-get update -qq
  fi
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Node.js runs the Khronos glTF-Validator (scripts/package.json pins it). Debian's nodejs and
# npm serve when the machine has no node of its own.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends nodejs npm
fi
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ ! -d "$root/scripts/node_modules/gltf-validator" ]; then
  (cd "$root/scripts" && npm ci --no-audit --no-fund --loglevel=error)
fi
