#!/usr/bin/env bash
# Regenerates the pictures in docs/: the bundled 12 MP world's truth model
# exported to glTF, loaded by assimp and drawn offscreen by OSMesa (build/tests/render_glb,
# built when libassimp-dev and OSMesa are installed).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/tests/render_glb ] || { echo "make-doc-images: build/tests/render_glb missing (install libassimp-dev, rebuild)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build/cli/indoorkit -q export samples/worlds/din-E-12mp/truth.indoor.json -f gltf -o "$tmp/din-E.glb"
build/tests/render_glb "$tmp/din-E.glb" docs/export-gltf-din-E.png --size 1400x900
# A route and the evacuation map over the ground storey of the same model.
m=samples/worlds/din-E-12mp/truth.indoor.json
build/cli/indoorkit -q route "$m" --from A-001 --to D-018 --format geojson -o "$tmp/route.geojson"
build/tests/draw_routes "$m" "$tmp/route.geojson" docs/route-din-E.png --level 0 --width 1400
build/cli/indoorkit -q evacuate "$m" -o "$tmp/evac.geojson" >/dev/null
build/tests/draw_routes "$m" "$tmp/evac.geojson" docs/evacuation-din-E.png --level 0 --width 1400
