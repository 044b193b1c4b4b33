#!/usr/bin/env bash
# Regenerates the pictures of exports in docs/: the bundled 12 MP world's truth model
# exported to glTF, loaded by assimp and drawn offscreen by OSMesa (build/tests/render_glb,
# built when libassimp-dev and OSMesa are installed).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/tests/render_glb ] || { echo "make-doc-images: build/tests/render_glb missing (install libassimp-dev, rebuild)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build/cli/indoorkit -q export samples/worlds/din-E-12mp/truth.indoor.json -f gltf -o "$tmp/din-E.glb"
build/tests/render_glb "$tmp/din-E.glb" docs/export-gltf-din-E.png --size 1400x900
