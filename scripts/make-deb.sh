#!/usr/bin/env bash
# Builds goldbridge_<version>_<arch>.deb from a built tree: `cmake --install` into a staging
# root under /usr, Depends derived by dpkg-shlibdeps from the libraries the program and its
# image module link (the Debian runtime packages: libassimp5, libopenimageio2.4, libpng16-16,
# libimagequant0, ...), then dpkg-deb. No root needed (files are owned by root in the package).
# Usage: bash scripts/make-deb.sh [BUILD_DIR [OUT_DIR]]   (defaults: build, build/deb)
#   The build must be complete (cmake --build BUILD_DIR); prints the path of the .deb.
#   GOLDBRIDGE_DEB_MAINTAINER  the Maintainer field (default: a placeholder address)
# Install: sudo apt install ./goldbridge_0.1.0_amd64.deb
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
out="$(mkdir -p "${2:-$build/deb}" && cd "${2:-$build/deb}" && pwd)"
version="$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")"
arch="$(dpkg --print-architecture)"
work="$out/goldbridge-deb"
stage="$work/root"
rm -rf "$work"
mkdir -p "$stage/DEBIAN"

DESTDIR="$stage" cmake --install "$build" --prefix /usr --strip >/dev/null
# Debian's places: the copyright file beside the docs, the man page compressed.
mv "$stage/usr/share/doc/goldbridge/LICENSE" "$stage/usr/share/doc/goldbridge/copyright"
gzip -9n "$stage/usr/share/man/man1/goldbridge.1"

# dpkg-shlibdeps reads the source package's name from debian/control in its working folder.
mkdir -p "$work/debian"
printf 'Source: goldbridge\n\nPackage: goldbridge\nArchitecture: any\n' >"$work/debian/control"
elves=("$stage/usr/bin/goldbridge" "$stage"/usr/lib/goldbridge/*.so)
depends="$(cd "$work" && dpkg-shlibdeps -O "${elves[@]}" 2>/dev/null | sed -n 's/^shlibs:Depends=//p')"
[ -n "$depends" ] || { echo "make-deb.sh: dpkg-shlibdeps found no dependencies" >&2; exit 1; }

size="$(du -sk "$stage/usr" | cut -f1)"
cat >"$stage/DEBIAN/control" <<CONTROL
Package: goldbridge
Version: $version
Architecture: $arch
Maintainer: ${GOLDBRIDGE_DEB_MAINTAINER:-goldbridge developers <goldbridge@invalid>}
Installed-Size: $size
Depends: $depends
Section: graphics
Priority: optional
Description: convert between glTF/FBX/OBJ and Half-Life 1 models
 goldbridge converts glTF 2.0, FBX and OBJ models into Half-Life 1 (GoldSrc) models and back:
 QC + SMD + BMP sources, compiled .mdl version 10 models (a studiomdl replacement), and
 decompiling .mdl files into sources.
CONTROL
deb="$out/goldbridge_${version}_${arch}.deb"
dpkg-deb --root-owner-group -Zxz -z1 --build "$stage" "$deb" >/dev/null
rm -rf "$work"
echo "$deb"
